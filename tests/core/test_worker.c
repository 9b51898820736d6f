/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The worker thread (src/core/worker.c): jobs run on another thread and return their
 * status, a shared worker outlives its first owner, a job posted after the idle poll
 * has given up (the blocking path) still runs, and no worker runs jobs in place. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <time.h>

#include "core/worker.h"
#include "corosub/core.h"
#include "testlib.h"

typedef struct job {
  pthread_t ran_on;
  long counter;
  int status;
} job;

static int run_job(void *arg)
{
  job *j = arg;
  j->ran_on = pthread_self();
  j->counter++;
  return j->status;
}

static void sleep_ms(long ms)
{
  struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, NULL);
}

int main(void)
{
  csub_worker *w = NULL;
  CHECK_OK(csub_worker_create(&w));
  CHECK(w != NULL);
  job j = {pthread_self(), 0, CSUB_OK};

  /* back-to-back jobs (the polling path) run on the worker, in order */
  for (int k = 0; k < 1000; k++) {
    csub_worker_start(w, run_job, &j);
    CHECK(csub_worker_wait(w) == CSUB_OK);
  }
  CHECK(j.counter == 1000);
  CHECK(!pthread_equal(j.ran_on, pthread_self()));

  /* the job's status comes back */
  j.status = CSUB_ESINGULAR;
  csub_worker_start(w, run_job, &j);
  CHECK(csub_worker_wait(w) == CSUB_ESINGULAR);
  j.status = CSUB_OK;

  /* after the idle poll (2 ms) the worker blocks; a new job must wake it */
  sleep_ms(20);
  csub_worker_start(w, run_job, &j);
  CHECK(csub_worker_wait(w) == CSUB_OK);
  CHECK(j.counter == 1002);

  /* a second owner keeps the thread when the first lets go */
  csub_worker *w2 = csub_worker_share(w);
  CHECK(w2 == w);
  csub_worker_free(&w);
  CHECK(w == NULL);
  csub_worker_start(w2, run_job, &j);
  CHECK(csub_worker_wait(w2) == CSUB_OK);
  CHECK(j.counter == 1003);
  csub_worker_free(&w2); /* the last owner joins the thread */
  CHECK(w2 == NULL);
  CHECK(csub_worker_share(NULL) == NULL);

  /* no worker: the job runs here, now, and its status waits for csub_worker_wait */
  j.status = CSUB_EINPUT;
  csub_worker_start(NULL, run_job, &j);
  CHECK(pthread_equal(j.ran_on, pthread_self()));
  CHECK(csub_worker_wait(NULL) == CSUB_EINPUT);
  CHECK(csub_worker_wait(NULL) == CSUB_OK);
  return csub_test_summary("test_worker");
}
