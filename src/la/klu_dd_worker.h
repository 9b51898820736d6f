/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The two-substructure KLU on a worker thread it shares with its caller (internal). */
#ifndef CSUB_LA_KLU_DD_WORKER_H
#define CSUB_LA_KLU_DD_WORKER_H

#include "corosub/sparse.h"

struct csub_worker;

/* Run dd's second part on w (shared, csub_worker_share) instead of its own thread, which
 * is stopped. w's other owners must not hand over jobs while dd's run: one run, one
 * thread of control. w NULL: both parts in turn. */
void csub_klu_dd_set_worker(csub_klu_dd *dd, struct csub_worker *w);

/* The same for the split S of a csub_klu_schur (csub_klu_schur_split; no-op without). */
void csub_klu_schur_set_worker(csub_klu_schur *s, struct csub_worker *w);

#endif
