/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`, checkpoint: the run's progress and the monitor beside the IDA state. */
#include <math.h>
#include <string.h>

#include "corosub/dyn.h"
#include "study/run_impl.h"

/* The run's values ride in the dyn checkpoint's caller values (csub_dyn_checkpoint_write).
 * Version 4 (written now): MARK, 4, then the version-3 layout below and the counts of
 * unstable directions with the last det sign. Versions 1-3 (read
 * only) carried no version and are told apart by their length: version 1 the values up to
 * X_WALL, version 2 adds the tangent bookkeeping (quasi-static coordinates left, the
 * crossings, the last λ_1 and det sign, the next det-sign time, the open unstable
 * interval, the last row's time, the dynamic switch, the det signs at step collapses),
 * version 3 the monitor's verdict. MARK is negative: never a row index, the first value of
 * versions 1-3. A later layout appends values and raises the version. */
#define MARK (-1.0)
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
  NX_V2 = X_CROSS + CSUB_STABILITY_MAXCROSS,
  X_LOSS = NX_V2,
  X_LONGEST,
  X_NCROSS_ALL,
  NX_V3,
  X_NUNST = NX_V3, /* version 4: the counts of unstable directions, the last det sign */
  X_NUNST_MAX,
  X_DSIGN_ROW,
  NX_V4,
  HEAD = 2, /* MARK, version */
  NX = HEAD + NX_V4
};

void csub_run_checkpoint_save(const csub_run *r, csub_run_checkpoint *ck)
{
  memset(ck, 0, sizeof *ck);
  ck->version = CSUB_RUN_CHECKPOINT_VERSION;
  ck->p = r->p;
  ck->p.setup_s = r->setup_s;
  ck->mon = r->mon;
  ck->det_next = r->sched.det_next;
  ck->n_collapse_checks = r->sched.n_collapse_checks;
}

void csub_run_checkpoint_apply(csub_run *r, const csub_run_checkpoint *ck)
{
  r->p.k = ck->p.k;
  r->p.t = ck->p.t;
  r->p.tip_max = ck->p.tip_max;
  r->p.tip_mag = ck->p.tip_mag;
  r->p.torque_max = ck->p.torque_max;
  r->p.n_vtu = ck->p.n_vtu;
  r->p.next_vtu = ck->p.next_vtu;
  r->p.setup_s = ck->p.setup_s;
  r->p.wall_s = ck->p.wall_s;
  csub_stability *mon = &r->mon;
  mon->t_prev_row = ck->p.t;
  if (ck->version >= 2) { /* continue the tangent bookkeeping where it stopped */
    /* the dyn checkpoint restored the coordinates' layout (dynamic after the switch) */
    r->p.n_qs = ck->p.n_qs;
    r->p.t_switch = ck->p.t_switch;
    for (int i = 0; i < ck->mon.n_cross; i++) csub_stability_crossing(mon, ck->mon.cross[i]);
    mon->lam = ck->mon.lam;
    mon->det_sign = ck->mon.det_sign;
    mon->t_since = ck->mon.t_since;
    mon->t_prev_row = ck->mon.t_prev_row;
    r->sched.det_next = ck->det_next;
    r->sched.n_collapse_checks = ck->n_collapse_checks;
    if (ck->version >= 3) { /* the verdict so far (version 2: found again from the state) */
      mon->t_loss = ck->mon.t_loss;
      mon->longest = ck->mon.longest;
      mon->n_cross_total = ck->mon.n_cross_total;
    }
    r->p.nu_last = ck->p.nu_last; /* older layouts: −1, counted afresh from the next row */
    r->p.nu_max = ck->p.nu_max;
    r->p.dsign = ck->p.dsign;
  } else { /* no tangent bookkeeping (the dyn checkpoint refuses such a file for a run
              with quasi-static coordinates): a det sign at the next row */
    r->sched.det_next = ck->p.t;
    csub_log(r->ctx, 1,
             "run: warning = checkpoint %s has no tangent fields (an older run): "
             "tangent_crossings start afresh",
             r->ckpt);
  }
}

int csub_run_checkpoint_write(csub_dyn *d, const char *path, const csub_run_checkpoint *ck)
{
  csub_real x[NX] = {0}, *v = x + HEAD;
  const csub_run_progress *p = &ck->p;
  const csub_stability *mon = &ck->mon;
  x[0] = MARK;
  x[1] = CSUB_RUN_CHECKPOINT_VERSION;
  v[X_K] = (csub_real)p->k;
  v[X_T] = p->t;
  v[X_TIPMAX] = p->tip_max;
  v[X_TIPMAG] = p->tip_mag;
  v[X_TORQUE] = p->torque_max;
  v[X_NVTU] = (csub_real)p->n_vtu;
  v[X_NEXTVTU] = p->next_vtu;
  v[X_SETUP] = p->setup_s;
  v[X_WALL] = p->wall_s;
  v[X_NQS] = p->n_qs;
  v[X_NCROSS] = mon->n_cross;
  for (int i = 0; i < mon->n_cross; i++) v[X_CROSS + i] = mon->cross[i];
  v[X_LAM] = mon->lam;
  v[X_DSIGN] = mon->det_sign;
  v[X_DETNEXT] = ck->det_next;
  v[X_UNSTABLE] = mon->t_since;
  v[X_TPREV] = mon->t_prev_row;
  v[X_LOSS] = mon->t_loss;
  v[X_LONGEST] = mon->longest;
  v[X_NCROSS_ALL] = (csub_real)mon->n_cross_total;
  v[X_TSWITCH] = p->t_switch;
  v[X_NCOLLAPSE] = (csub_real)ck->n_collapse_checks;
  v[X_NUNST] = (csub_real)p->nu_last;
  v[X_NUNST_MAX] = (csub_real)p->nu_max;
  v[X_DSIGN_ROW] = p->dsign;
  return csub_dyn_checkpoint_write(d, path, x, NX);
}

int csub_run_checkpoint_read(csub_context *ctx, csub_dyn *d, const char *path,
                             csub_run_checkpoint *ck)
{
  csub_real x[NX] = {0};
  int nx = 0;
  memset(ck, 0, sizeof *ck);
  int rc = csub_dyn_checkpoint_read(d, path, x, NX, &nx);
  if (rc) return rc;
  const csub_real *v = x;
  if (nx >= HEAD && x[0] == MARK) {
    if (x[1] != CSUB_RUN_CHECKPOINT_VERSION)
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: run checkpoint version %g: this corosub reads versions 1 to %d "
                        "(written by a newer corosub?)",
                        path, x[1], CSUB_RUN_CHECKPOINT_VERSION);
    if (nx != NX)
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: run checkpoint version %d with %d values (expected %d)", path,
                        CSUB_RUN_CHECKPOINT_VERSION, nx, (int)NX);
    ck->version = CSUB_RUN_CHECKPOINT_VERSION;
    v = x + HEAD;
  } else if (nx == NX_V3 || nx == NX_V2 || nx == NX_V1) {
    ck->version = nx == NX_V3 ? 3 : nx == NX_V2 ? 2 : 1;
  } else {
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: not a run checkpoint (%d values without a version, expected %d, "
                      "%d or %d)",
                      path, nx, (int)NX_V1, (int)NX_V2, (int)NX_V3);
  }
  csub_run_progress *p = &ck->p;
  csub_stability *mon = &ck->mon;
  p->k = (long)v[X_K];
  p->t = v[X_T];
  p->tip_max = v[X_TIPMAX];
  p->tip_mag = v[X_TIPMAG];
  p->torque_max = v[X_TORQUE];
  p->n_vtu = (long)v[X_NVTU];
  p->next_vtu = v[X_NEXTVTU];
  p->setup_s = v[X_SETUP];
  p->wall_s = v[X_WALL];
  p->t_switch = NAN;
  p->nu_last = p->nu_max = -1;
  mon->lam = mon->t_since = mon->t_loss = NAN;
  if (ck->version >= 2) {
    p->n_qs = (int)v[X_NQS];
    mon->n_cross = (int)fmin(fmax(v[X_NCROSS], 0), CSUB_STABILITY_MAXCROSS);
    for (int i = 0; i < mon->n_cross; i++) mon->cross[i] = v[X_CROSS + i];
    mon->lam = v[X_LAM];
    mon->det_sign = (int)v[X_DSIGN];
    ck->det_next = v[X_DETNEXT];
    mon->t_since = v[X_UNSTABLE];
    mon->t_prev_row = v[X_TPREV];
    p->t_switch = v[X_TSWITCH];
    ck->n_collapse_checks = (long)v[X_NCOLLAPSE];
  }
  if (ck->version >= 3) {
    mon->t_loss = v[X_LOSS];
    mon->longest = v[X_LONGEST];
    mon->n_cross_total = (long)v[X_NCROSS_ALL];
  }
  p->dsign = mon->det_sign;
  if (ck->version >= 4) {
    p->nu_last = (long)v[X_NUNST];
    p->nu_max = (long)v[X_NUNST_MAX];
    p->dsign = (int)v[X_DSIGN_ROW];
  }
  return CSUB_OK;
}
