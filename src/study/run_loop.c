/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`, the stepping loop: IDA from row to row, the monitor fed, checkpoints. */
#include <math.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "dyn/modal.h"
#include "study/run_impl.h"

/* A located zero of λ_1: recorded; the quasi-static equations turn singular there
 * (docs/dynamics.md §4d), so the quasi-static coordinates go dynamic. */
static int on_crossing(csub_run *r, csub_real tr)
{
  csub_stability_crossing(&r->mon, tr);
  csub_log(r->ctx, 1, "run: event = tangent lowest eigenvalue crosses zero at t = %.6g s", tr);
  if (r->p.n_qs <= 0) return CSUB_OK;
  int nd = 0;
  int rc = csub_dyn_modal_dynamic(r->d, &nd);
  csub_log(r->ctx, 1, "run: quasi_static = 0 (%d coordinates dynamic from t = %.6g s)", nd, tr);
  r->p.n_qs = 0;
  r->p.t_switch = tr;
  return rc;
}

/* The tangent at the output state: λ_1 (reduced; NaN full), the det sign and the number of
 * unstable directions (csub_dyn_tangent_unstable: the negative λ of the reduced pencil, or
 * the negative eigenvalues of a full model's symmetric tangent by the inertia of a MUMPS
 * LDLᵀ; −1 when it failed). Returns the monitor's sign: −1 unstable, +1 stable, 0 unknown.
 * A full model is judged by the count, which the det sign's parity cannot replace (two
 * negative eigenvalues give det sign +1); by the det sign only when the count failed. */
static int tangent_at(csub_run *r, csub_real *lam, int *dsign, long *n_unstable)
{
  if (csub_dyn_tangent_eig(r->d, lam, dsign) != CSUB_OK) csub_context_clear_error(r->ctx);
  csub_index nu = -1;
  if (csub_dyn_tangent_unstable(r->d, &nu) != CSUB_OK) {
    csub_context_clear_error(r->ctx);
    nu = -1;
  }
  *n_unstable = (long)nu;
  if (r->reduced || nu < 0) return *dsign;
  return nu > 0 ? -1 : 1;
}

/* Advance to the grid time t: in one call, or in chunks while a full model's step has
 * collapsed, with the det sign at every chunk end (stability.h); *early = 1 when a sign
 * change there ends the interval before t. *t_now follows the integrator. */
static int advance_row(csub_run *r, csub_real t, csub_real *t_now, csub_real *tr, int *early)
{
  csub_context *ctx = r->ctx;
  int rc;
  for (;;) {
    csub_dyn_stats sc;
    csub_dyn_get_stats(r->d, &sc);
    csub_real tgo = csub_stability_chunk_end(&r->sched, *t_now, sc.last_step, t);
    rc = csub_dyn_advance(r->d, tgo, tr, &r->event);
    while (rc == CSUB_OK && r->event == CSUB_DYN_TANGENT_CROSSING) { /* record, go on */
      if ((rc = on_crossing(r, *tr))) break;
      rc = csub_dyn_advance(r->d, tgo, tr, &r->event);
    }
    if (rc) return rc;
    *t_now = *tr;
    if (tgo >= t || r->event != CSUB_DYN_REACHED) return CSUB_OK;
    /* a chunk end inside the row interval: the tangent here */
    csub_real lm = NAN;
    int sg = 0;
    long nu = -1;
    int ms = tangent_at(r, &lm, &sg, &nu);
    if (ms == 0) continue;
    r->sched.n_collapse_checks++;
    if (ms > 0) csub_stability_stable_seen(&r->mon, *tr);
    if (ms != r->mon.det_sign) {
      csub_log(ctx, 1,
               "run: event = tangent %s (det sign %+d, %ld unstable directions) at "
               "t = %.9g s (step %.3g s, collapsed below %g x the median %.3g s)",
               ms < 0 ? "unstable" : "stable", sg, nu, *tr, sc.last_step, CSUB_STABILITY_COLLAPSE,
               r->sched.hmed);
      r->mon.lam = lm;
      r->mon.det_sign = ms;
      r->p.dsign = sg;
      r->p.nu_last = nu;
      *early = 1;
      return CSUB_OK;
    }
  }
}

/* The tangent at the row (when the schedule says so), fed to the monitor; at the verdict
 * λ_1's zeros are no longer located (the ringing buckle's tangent changes sign at kHz
 * rates); the rows still record λ_1. */
static int monitor_row(csub_run *r, const csub_dyn_quantities *q, const csub_dyn_stats *st,
                       int early, csub_real *lam_row, int *dsign_row)
{
  csub_context *ctx = r->ctx;
  int collapsed_row = csub_stability_collapsed(&r->sched, st->last_step);
  /* until the post-critical damping is on, the tangent at every row where the step has
   * fallen below SLOWED × the median: measured on the 20 × 40 tube at 1.5, the steps fall
   * from 2e-4 to 1e-6 s over the 1.545–1.55 s rows, above the collapse threshold and
   * between the t_end/200 grid rows, so the instability (and the switch) came late */
  const csub_real SLOWED = 0.1;
  if (r->post_full && isnan(r->p.t_switch) && r->sched.hmed > 0 &&
      st->last_step < SLOWED * r->sched.hmed)
    collapsed_row = 1;
  *lam_row = r->mon.lam;
  *dsign_row = r->p.dsign;
  int msign = r->mon.det_sign; /* the monitor's sign: full models by the count */
  if (!early && csub_stability_det_due(&r->sched, q->t, collapsed_row)) {
    long nu = -1;
    int ms = tangent_at(r, lam_row, dsign_row, &nu);
    if (ms != 0) msign = ms;
    r->p.dsign = *dsign_row;
    r->p.nu_last = nu;
    csub_stability_det_done(&r->sched, q->t, collapsed_row);
  }
  if (r->p.nu_last > r->p.nu_max) r->p.nu_max = r->p.nu_last;
  if (!early) csub_stability_row_step(&r->sched, st->last_step);
  /* full models: the tangent unstable for the first time: the post-critical damping on */
  if (r->post_full && isnan(r->p.t_switch) && msign < 0) {
    int rc = csub_run_post_critical_on(r);
    if (rc) return rc;
    r->p.t_switch = q->t;
    csub_log(ctx, 1,
             "run: post_critical = beta %.6g s from t = %.9g s (cut-off %.6g Hz, %ld unstable "
             "directions)",
             r->beta_post, q->t, r->f_cut_full, r->p.nu_last);
  }
  /* full models: the monitor judges by the count (msign), the row records the det sign */
  if (csub_stability_row(&r->mon, q->t, *lam_row, r->reduced ? *dsign_row : msign)) {
    /* the verdict's moment */
    csub_log(ctx, 1,
             "run: event = loss of stability: the tangent unstable since t = %.6g s "
             "for the dwell %g s (at t = %.6g s)",
             r->mon.t_loss, r->mon.dwell, q->t);
    if (r->reduced) return csub_dyn_tangent_root_hold(r->d, *lam_row < 0 ? -1 : 1);
  }
  return CSUB_OK;
}

/* The progress line every tenth of t_end (or 10 s of wall time, or at an event), with a
 * warning once when IDA is caught at small steps, failing its error test on every other
 * one: on full shell models the trap of docs/dynamics.md "Velocity tolerance". */
typedef struct progress_log {
  csub_real next_t;
  double wall_last, wall_start;
  csub_real t0;
  long steps, fails;
  int warned;
} progress_log;

static void log_progress(csub_run *r, progress_log *pl, const csub_dyn_quantities *q,
                         const csub_dyn_stats *st)
{
  csub_context *ctx = r->ctx;
  char eta[96];
  csub_log(
      ctx, 1, "run: t = %.6g s, steps = %ld, h = %.3g s, order = %d, tip_m = %.6g%s", q->t,
      st->steps, st->last_step, st->last_order, csub_run_tip_measure(&r->rs, q->tip),
      csub_study_progress(eta, sizeof eta, pl->wall_start, (q->t - pl->t0) / (r->t_end - pl->t0)));
  long ds = st->steps - pl->steps, df = st->error_test_fails - pl->fails;
  if (!pl->warned && ds >= 200 && df > ds / 4) {
    csub_log(ctx, 1,
             "run: warning = %ld of the last %ld steps failed the error test (h = "
             "%.3g s, order %d); fast vibrations held to atol in the velocities? "
             "solver.atol_velocity sets their own tolerance (docs/dynamics.md, "
             "\"Velocity tolerance\")",
             df, ds, st->last_step, st->last_order);
    pl->warned = 1;
  }
  pl->steps = st->steps;
  pl->fails = st->error_test_fails;
  pl->next_t = q->t + 0.1 * r->t_end;
  pl->wall_last = csub_wall_seconds();
}

/* The row's values, the peaks and the criteria's bounds, the VTU frame when due. */
static int write_row(csub_run *r, const csub_dyn_quantities *q, const csub_dyn_stats *st,
                     csub_real lam_row, int dsign_row, long k_done)
{
  const csub_real share = r->rs.share;
  csub_real *row = r->row;
  csub_run_progress *p = &r->p;
  csub_real r0[CSUB_RUN_NBASE] = {q->t,
                                  q->tip[0],
                                  q->tip[1],
                                  q->tip[2],
                                  q->psi,
                                  q->rate,
                                  q->accel,
                                  q->torque,
                                  q->kinetic / share,
                                  q->strain / share,
                                  q->work / share,
                                  st->last_step,
                                  st->last_order,
                                  (csub_real)st->newton_iters,
                                  lam_row,
                                  dsign_row,
                                  q->dissipated / share,
                                  (csub_real)r->p.nu_last};
  int rc;
  r->strain_max = fmax(r->strain_max, q->strain / share);
  memcpy(row, r0, sizeof r0);
  const csub_real *y;
  csub_dyn_state(r->d, &y, NULL);
  if (r->reduced) /* Ψ's coordinates of the state (modal coordinates: q = V η) */
    csub_dyn_basis_coords(r->d, y, r->qf + r->nf);
  for (int e = 0; e < r->n_eta; e++) row[CSUB_RUN_NBASE + e] = r->qf[r->nf + r->eta_coord[e]];
  if ((rc = csub_table_row(r->table, row))) return rc;
  r->t_reached = q->t;
  p->k = k_done;
  p->t = q->t;
  p->tip_max = fmax(p->tip_max, csub_run_tip_measure(&r->rs, q->tip));
  p->tip_mag =
      fmax(p->tip_mag, sqrt(q->tip[0] * q->tip[0] + q->tip[1] * q->tip[1] + q->tip[2] * q->tip[2]));
  p->torque_max = fmax(p->torque_max, fabs(q->torque));
  if (isnan(r->t_over) &&
      ((r->ro.stability == CSUB_RUN_STABILITY_TIP &&
        p->tip_mag >= r->ro.stability_bound / 0.25 * r->o.tip_bound) ||
       (r->ro.stability == CSUB_RUN_STABILITY_ENERGY && r->strain_max >= r->ro.stability_bound)))
    r->t_over = q->t;
  if (r->pvd && q->t >= p->next_vtu - 1e-12 * r->t_end) {
    const csub_real *z = y;
    if (r->reduced) { /* expanded to the full field: z = Ψ [0; q], q set above */
      if ((rc = csub_reduced_expand(r->red, r->qf, r->zfull))) return rc;
      z = r->zfull;
    }
    if ((rc = csub_run_output_vtu(r, z, q->psi, q->t))) return rc;
    p->n_vtu += 1;
    p->next_vtu += r->vtu_dt;
  }
  return CSUB_OK;
}

int csub_run_loop(csub_run *r)
{
  csub_context *ctx = r->ctx;
  const csub_run_options *ro = &r->ro;
  const csub_model *model = r->model;
  csub_real t_end = r->t_end;
  csub_real dt =
      model->outputs.history_interval > 0 ? model->outputs.history_interval : t_end / 1000;
  long n_out = (long)ceil(t_end / dt - 1e-9);
  long k_start = ro->resume ? r->p.k + 1 : 0;
  int rc = CSUB_OK;
  r->t_reached = 0;
  r->event = CSUB_DYN_REACHED;
  r->stopped = 0;
  double wall_ckpt = csub_wall_seconds(), wall_int0 = csub_wall_seconds();
  progress_log pl = {.next_t = 0.1 * t_end, .wall_last = csub_wall_seconds()};
  long rows_since_ckpt = 0;
  csub_real t_now = ro->resume ? r->p.t : 0;
  pl.wall_start = csub_wall_seconds(); /* progress: by simulated time from here */
  pl.t0 = t_now;
  for (long k = k_start; k <= n_out; k++) {
    csub_real t = k == n_out ? t_end : (csub_real)k * dt, tr = 0;
    int early = 0; /* this row comes before the grid time: the det sign changed */
    if (k > 0) {
      if ((rc = advance_row(r, t, &t_now, &tr, &early))) break;
      t = tr;
    }
    csub_dyn_quantities q;
    if ((rc = csub_dyn_get_quantities(r->d, &q))) break;
    csub_dyn_stats st;
    csub_dyn_get_stats(r->d, &st);
    csub_real lam_row;
    int dsign_row;
    if ((rc = monitor_row(r, &q, &st, early, &lam_row, &dsign_row))) break;
    if ((rc = write_row(r, &q, &st, lam_row, dsign_row, early ? k - 1 : k))) break;
    if (q.t >= pl.next_t || csub_wall_seconds() - pl.wall_last > 10 || r->event != CSUB_DYN_REACHED)
      log_progress(r, &pl, &q, &st);
    if (r->event != CSUB_DYN_REACHED) break;
    if (ro->stop_on_instability && ro->stability == CSUB_RUN_STABILITY_TANGENT &&
        csub_stability_lost(&r->mon) && k < n_out) {
      r->stopped_unstable = 1;
      csub_log(ctx, 1,
               "run: stopped = unstable tangent since t = %.6g s (dwell %g s), at t = %.6g s",
               r->mon.t_loss, r->mon.dwell, q.t);
      break;
    }
    rows_since_ckpt++;
    int stop_now = (ro->stop_time > 0 && q.t >= ro->stop_time * (1 - 1e-12) && k < n_out) ||
                   (ro->interrupt && *ro->interrupt);
    int due = (ro->checkpoint_rows > 0 && rows_since_ckpt >= ro->checkpoint_rows) ||
              (ro->checkpoint_wall > 0 && csub_wall_seconds() - wall_ckpt > ro->checkpoint_wall);
    if (stop_now || (due && k < n_out)) {
      r->p.setup_s = r->setup_s;
      r->p.wall_s += csub_wall_seconds() - wall_int0;
      wall_int0 = csub_wall_seconds();
      csub_run_checkpoint ck;
      csub_run_checkpoint_save(r, &ck);
      if ((rc = csub_run_checkpoint_write(r->d, r->ckpt, &ck))) break;
      csub_log(ctx, 2, "run: checkpoint = %s, t = %.9g s", r->ckpt, q.t);
      wall_ckpt = csub_wall_seconds();
      rows_since_ckpt = 0;
    }
    if (stop_now) {
      r->stopped = 1;
      csub_log(ctx, 1, "run: stopped = t %.9g s, checkpoint %s (continue with --resume)", q.t,
               r->ckpt);
      break;
    }
    if (early) k--; /* the grid row k is still to come */
  }
  r->integration_s = r->p.wall_s + (csub_wall_seconds() - wall_int0);
  return rc;
}
