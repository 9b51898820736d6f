/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One worker thread (pthreads): jobs handed over by sequence number, a spin before
 * blocking on a condition variable; shared by reference count. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

#include "core/worker.h"
#include "corosub/core.h"

/* Why spin: a solve hands the worker two jobs a few microseconds apart, and a residual
 * one more, so a Newton iteration of the full tube waits on the worker three times in
 * about 2 ms. Waking a thread blocked in the kernel took 60–90 µs per hand-over on this
 * project's 2-core virtual machines (measured on the 20×40 tube), 5–10 % of a Newton
 * iteration. The caller polls for WORKER_SPIN rounds (about 20–50 µs) before it blocks.
 * The idle worker polls for up to WORKER_IDLE_NS, longer than the serial gaps between
 * the jobs of one Newton iteration, and only then blocks: it is the only other thread of
 * a run (the element loop and the two-substructure KLU share it, csub_worker_share), so
 * the polling takes no core from the caller; a run that stops handing over jobs costs
 * at most that much polling once. */
#define WORKER_SPIN 20000
#define WORKER_IDLE_NS 2000000L

struct csub_worker {
  pthread_t thread;
  pthread_mutex_t lock;
  pthread_cond_t go, done;
  csub_worker_fn fn; /* NULL with a new sequence number: quit */
  void *arg;
  atomic_long posted, finished; /* sequence numbers of the jobs */
  atomic_int status;            /* of the last finished job */
  atomic_int refs;              /* owners (csub_worker_share) */
};

/* Poll until a job is posted after `seen`, for at most WORKER_IDLE_NS. */
static void idle_poll(csub_worker *w, long seen)
{
  const double t0 = csub_wall_seconds();
  for (unsigned k = 1; atomic_load(&w->posted) == seen; k++)
    if ((k & 255u) == 0 && (csub_wall_seconds() - t0) * 1e9 > WORKER_IDLE_NS) return;
}

static void *worker_main(void *p)
{
  csub_worker *w = p;
  long seen = 0;
  for (;;) {
    idle_poll(w, seen);
    pthread_mutex_lock(&w->lock);
    while (atomic_load(&w->posted) == seen) pthread_cond_wait(&w->go, &w->lock);
    seen = atomic_load(&w->posted);
    csub_worker_fn fn = w->fn;
    void *arg = w->arg;
    pthread_mutex_unlock(&w->lock);
    if (fn == NULL) return NULL;
    atomic_store(&w->status, fn(arg));
    pthread_mutex_lock(&w->lock);
    atomic_store(&w->finished, seen);
    pthread_cond_signal(&w->done);
    pthread_mutex_unlock(&w->lock);
  }
}

int csub_worker_create(csub_worker **out)
{
  *out = NULL;
  csub_worker *w = calloc(1, sizeof *w);
  if (w == NULL) return CSUB_ENOMEM;
  atomic_init(&w->posted, 0);
  atomic_init(&w->finished, 0);
  atomic_init(&w->status, CSUB_OK);
  atomic_init(&w->refs, 1);
  if (pthread_mutex_init(&w->lock, NULL)) goto fail_mutex;
  if (pthread_cond_init(&w->go, NULL)) goto fail_go;
  if (pthread_cond_init(&w->done, NULL)) goto fail_done;
  if (pthread_create(&w->thread, NULL, worker_main, w)) goto fail_thread;
  *out = w;
  return CSUB_OK;
fail_thread:
  pthread_cond_destroy(&w->done);
fail_done:
  pthread_cond_destroy(&w->go);
fail_go:
  pthread_mutex_destroy(&w->lock);
fail_mutex:
  free(w);
  return CSUB_ESOLVER;
}

static void post(csub_worker *w, csub_worker_fn fn, void *arg)
{
  pthread_mutex_lock(&w->lock);
  w->fn = fn;
  w->arg = arg;
  atomic_fetch_add(&w->posted, 1);
  pthread_cond_signal(&w->go);
  pthread_mutex_unlock(&w->lock);
}

csub_worker *csub_worker_share(csub_worker *w)
{
  if (w) atomic_fetch_add(&w->refs, 1);
  return w;
}

void csub_worker_free(csub_worker **wp)
{
  if (wp == NULL || *wp == NULL) return;
  csub_worker *w = *wp;
  *wp = NULL;
  if (atomic_fetch_sub(&w->refs, 1) > 1) return; /* another owner keeps it */
  post(w, NULL, NULL);
  pthread_join(w->thread, NULL);
  pthread_cond_destroy(&w->done);
  pthread_cond_destroy(&w->go);
  pthread_mutex_destroy(&w->lock);
  free(w);
}

/* A job run in the caller's thread (no worker) keeps its status here until the wait. */
static _Thread_local int inline_status;

void csub_worker_start(csub_worker *w, csub_worker_fn fn, void *arg)
{
  if (w == NULL)
    inline_status = fn(arg);
  else
    post(w, fn, arg);
}

int csub_worker_wait(csub_worker *w)
{
  if (w == NULL) {
    int st = inline_status;
    inline_status = CSUB_OK;
    return st;
  }
  long want = atomic_load(&w->posted);
  for (int k = 0; k < WORKER_SPIN && atomic_load(&w->finished) != want; k++) continue;
  if (atomic_load(&w->finished) != want) {
    pthread_mutex_lock(&w->lock);
    while (atomic_load(&w->finished) != want) pthread_cond_wait(&w->done, &w->lock);
    pthread_mutex_unlock(&w->lock);
  }
  return atomic_load(&w->status);
}
