/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`, checkpoint: the run's progress and the monitor beside the IDA state. */
#include <math.h>

#include "corosub/dyn.h"
#include "study/run_impl.h"

/* Values a checkpoint carries for the run besides the IDA state: up to X_WALL the first
 * layout (NX_V1 values, still read); then the tangent bookkeeping a resumed run needs to
 * continue as the uninterrupted one: quasi-static coordinates left (0 after the switch at
 * the first crossing; the dyn checkpoint restores the layout itself), the crossings so far
 * (summary.json lists the whole run's), the last λ_1 and det sign, the next det-sign time
 * of a full model, the start of the current unstable interval, the last row's time, the
 * time of the dynamic switch (NaN: none) and the det-sign rows added at step collapses. */
enum {
  X_K,
  X_T,
  X_TIPMAX,
  X_TIPMAG,
  X_TORQUE,
  X_NVTU,
  X_NEXTVTU,
  X_SETUP,
  X_WALL,
  NX_V1,
  X_NQS = NX_V1,
  X_NCROSS,
  X_LAM,
  X_DSIGN,
  X_DETNEXT,
  X_UNSTABLE,
  X_TPREV,
  X_TSWITCH,
  X_NCOLLAPSE,
  X_CROSS,
  NX_V2 = X_CROSS + 64 /* MAXCROSS */,
  X_LOSS = NX_V2,
  X_LONGEST,
  X_NCROSS_ALL,
  NX /* the monitor's verdict (third layout) */
};

int csub_run_checkpoint_write(csub_run *r)
{
  csub_real x[NX] = {0};
  const csub_run_progress *p = &r->p;
  const csub_stability *mon = &r->mon;
  x[X_K] = (csub_real)p->k;
  x[X_T] = p->t;
  x[X_TIPMAX] = p->tip_max;
  x[X_TIPMAG] = p->tip_mag;
  x[X_TORQUE] = p->torque_max;
  x[X_NVTU] = (csub_real)p->n_vtu;
  x[X_NEXTVTU] = p->next_vtu;
  x[X_SETUP] = p->setup_s;
  x[X_WALL] = p->wall_s;
  x[X_NQS] = p->n_qs;
  x[X_NCROSS] = mon->n_cross;
  for (int i = 0; i < mon->n_cross; i++) x[X_CROSS + i] = mon->cross[i];
  x[X_LAM] = mon->lam;
  x[X_DSIGN] = mon->det_sign;
  x[X_DETNEXT] = r->sched.det_next;
  x[X_UNSTABLE] = mon->t_since;
  x[X_TPREV] = mon->t_prev_row;
  x[X_LOSS] = mon->t_loss;
  x[X_LONGEST] = mon->longest;
  x[X_NCROSS_ALL] = (csub_real)mon->n_cross_total;
  x[X_TSWITCH] = p->t_switch;
  x[X_NCOLLAPSE] = (csub_real)r->sched.n_collapse_checks;
  return csub_dyn_checkpoint_write(r->d, r->ckpt, x, NX);
}

int csub_run_checkpoint_read(csub_run *r)
{
  csub_context *ctx = r->ctx;
  csub_real x[NX] = {0};
  int nx = 0;
  int rc = csub_dyn_checkpoint_read(r->d, r->ckpt, x, NX, &nx);
  if (rc == CSUB_OK && nx != NX && nx != NX_V2 && nx != NX_V1)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "run: checkpoint %s is not a run checkpoint (%d "
                    "values, expected %d)",
                    r->ckpt, nx, (int)NX);
  if (rc) return rc;
  csub_run_progress *p = &r->p;
  csub_stability *mon = &r->mon;
  p->k = (long)x[X_K];
  p->t = x[X_T];
  p->tip_max = x[X_TIPMAX];
  p->tip_mag = x[X_TIPMAG];
  p->torque_max = x[X_TORQUE];
  p->n_vtu = (long)x[X_NVTU];
  p->next_vtu = x[X_NEXTVTU];
  p->setup_s = x[X_SETUP];
  p->wall_s = x[X_WALL];
  mon->t_prev_row = x[X_T];
  if (nx == NX || nx == NX_V2) { /* continue the tangent bookkeeping where it stopped */
    /* the dyn checkpoint restored the coordinates' layout (dynamic after the switch) */
    p->n_qs = (int)x[X_NQS];
    int nc = (int)fmin(fmax(x[X_NCROSS], 0), CSUB_STABILITY_MAXCROSS);
    for (int i = 0; i < nc; i++) csub_stability_crossing(mon, x[X_CROSS + i]);
    mon->lam = x[X_LAM];
    mon->det_sign = (int)x[X_DSIGN];
    r->sched.det_next = x[X_DETNEXT];
    mon->t_since = x[X_UNSTABLE];
    mon->t_prev_row = x[X_TPREV];
    p->t_switch = x[X_TSWITCH];
    r->sched.n_collapse_checks = (long)x[X_NCOLLAPSE];
    if (nx == NX) { /* the verdict so far (second layout: found again from the state) */
      mon->t_loss = x[X_LOSS];
      mon->longest = x[X_LONGEST];
      mon->n_cross_total = (long)x[X_NCROSS_ALL];
    }
  } else { /* first layout: no tangent bookkeeping (the dyn checkpoint refuses such a
              file for a run with quasi-static coordinates); a det sign at the next row */
    r->sched.det_next = x[X_T];
    csub_log(ctx, 1,
             "run: warning = checkpoint %s has no tangent fields (an older run): "
             "tangent_crossings start afresh",
             r->ckpt);
  }
  return CSUB_OK;
}
