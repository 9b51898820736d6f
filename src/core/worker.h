/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One worker thread that runs a job while the caller runs another (internal). */
#ifndef CSUB_CORE_WORKER_H
#define CSUB_CORE_WORKER_H

/* Opaque: a thread waiting for jobs (one at a time). */
typedef struct csub_worker csub_worker;

/* A job: returns a CSUB_* status. */
typedef int (*csub_worker_fn)(void *arg);

/* Start the thread. CSUB_OK, CSUB_ENOMEM, CSUB_ESOLVER (the thread could not start:
 * *out is NULL, run the jobs in turn instead). */
int csub_worker_create(csub_worker **out);

/* One more owner of w (returned; NULL stays NULL). Owners must not hand over jobs at
 * the same time: they take turns in one thread of control (the element loop and the
 * two-substructure KLU of one run). */
csub_worker *csub_worker_share(csub_worker *w);

/* Drop the caller's ownership and clear the pointer; the last owner stops and joins the
 * thread. Accepts NULL. */
void csub_worker_free(csub_worker **w);

/* Hand fn(arg) to the thread and return at once; the caller must csub_worker_wait
 * before the next start. With w NULL the job runs here, now. */
void csub_worker_start(csub_worker *w, csub_worker_fn fn, void *arg);

/* Wait for the job handed over last and return its status (CSUB_OK if none). */
int csub_worker_wait(csub_worker *w);

#endif
