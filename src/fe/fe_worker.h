/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fe model's worker thread, for other rooms of the same run to share (internal). */
#ifndef CSUB_FE_WORKER_H
#define CSUB_FE_WORKER_H

#include "corosub/fe.h"

struct csub_worker;

/* The worker of csub_fe_set_threads (NULL without one). Borrowed: take a reference with
 * csub_worker_share (core/worker.h) to keep it. */
struct csub_worker *csub_fe_worker(const csub_fe_model *m);

#endif
