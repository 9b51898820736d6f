/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The run's post-critical controller in every row of the accuracy study (docs/accuracy.md
 * "The run's controller"): the same equations and the same switch as `corosub run`
 * (docs/dynamics.md §4d, §4h), for IDA at each tolerance and for generalized-α. */
#include <math.h>

#include "dyn/modal.h"
#include "study/accuracy_impl.h"

void csub_acc_ctl_options(acc_setup *a)
{
  const csub_model *m = a->m;
  csub_dyn_options *o = &a->o;
  csub_study_dyn_options(m, o); /* as run_setup.c; rtol/atol are set per row */
  if (m->solver.threads > 0) o->threads = m->solver.threads;
  csub_study_rayleigh(m, &o->damping_alpha, &o->damping_beta);
  o->tangent_root = a->red != NULL;
  a->beta_model = o->damping_beta;
  /* full: the damping's pattern and the dissipated-energy state from the start (one
   * pattern, one symbolic analysis), β switched at the first unstable count */
  o->damping_beta_switch = a->red == NULL && o->linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU;
}

int csub_acc_ctl_prepare(const acc_setup *a, csub_dyn *d)
{
  if (!a->red) return CSUB_OK;
  int n_stiff = 0, rc = csub_dyn_modal_condense(d, a->f_qs, &n_stiff, NULL);
  if (rc == CSUB_EINPUT) { /* massless coordinates: no modal coordinates, as in run */
    csub_context_clear_error(a->ctx);
    return CSUB_OK;
  }
  if (rc || n_stiff == 0) return rc;
  if ((rc = csub_dyn_modal_error_cut(d, a->f_qs, a->error_energy))) return rc;
  int nd = 0;
  return a->zeta > 0 ? csub_dyn_modal_damp_above(d, a->f_qs, a->zeta, &nd) : CSUB_OK;
}

int csub_acc_ctl_crossing(acc_setup *a, csub_dyn *d, csub_real t, acc_switch *sw)
{
  (void)a;
  if (sw->on) return CSUB_OK; /* later zeros: recorded by run, nothing changes */
  int nd = 0, rc = csub_dyn_modal_dynamic(d, &nd);
  sw->on = 1;
  sw->t = t;
  return rc;
}

/* β of the full model after the switch (run_setup.c csub_run_post_critical_on): the modes
 * above the reduced models' quasi-static cut-off at least critically damped; computed at
 * the first switch of the study (a one-mode basis build), then kept. */
static int full_beta(acc_setup *a)
{
  if (a->f_cut_full > 0 || a->beta_post > 0) return CSUB_OK;
  int rc = csub_study_run_cutoff_hz(a->ctx, a->m, &a->f_cut_full);
  if (rc) return rc;
  a->beta_post = csub_study_post_critical_beta(a->beta_model, a->zeta, a->f_cut_full);
  csub_log(a->ctx, 1, "accuracy: post_critical = beta %.6g s (cut-off %.6g Hz)", a->beta_post,
           a->f_cut_full);
  return CSUB_OK;
}

int csub_acc_ctl_sample(acc_setup *a, csub_dyn *d, csub_real t, acc_switch *sw)
{
  int rc = CSUB_OK;
  if (a->red) {
    /* run holds λ_1's root at its verdict, the dwell after the crossing: the buckled
     * state's λ_1 changes sign every few 0.1 ms and each located zero is a stop */
    if (sw->on && !sw->held && t >= sw->t + a->dwell) {
      csub_real lam = NAN;
      int sg = 0;
      if (csub_dyn_tangent_eig(d, &lam, &sg) != CSUB_OK) csub_context_clear_error(a->ctx);
      rc = csub_dyn_tangent_root_hold(d, lam < 0 ? -1 : 1);
      sw->held = 1;
    }
    return rc;
  }
  if (sw->on || !a->o.damping_beta_switch || !(a->zeta > 0)) return CSUB_OK;
  csub_index nu = -1; /* the inertia of the tangent, as run judges a full model */
  if (csub_dyn_tangent_unstable(d, &nu) != CSUB_OK) {
    csub_context_clear_error(a->ctx);
    return CSUB_OK;
  }
  if (nu <= 0) return CSUB_OK;
  if ((rc = full_beta(a))) return rc;
  rc = csub_dyn_damping_beta_set(d, a->beta_post);
  sw->on = 1;
  sw->t = t;
  return rc;
}

int csub_acc_ctl_ga(acc_setup *a, csub_dyn *d, csub_ga *g, acc_switch *sw, csub_ga_stats *st)
{
  csub_real t;
  const csub_real *y, *yp;
  csub_ga_state(g, &t, &y, &yp);
  if (sw->on || !(t >= a->t_switch_ref * (1 - 1e-12))) return CSUB_OK;
  /* the system at generalized-α's state, then the switch (which restarts it with
   * consistent accelerations and stresses), then generalized-α from there */
  int rc = csub_dyn_restart(d, t, y, yp);
  if (rc == CSUB_OK && a->red) rc = csub_dyn_modal_dynamic(d, NULL);
  if (rc == CSUB_OK && !a->red) rc = full_beta(a);
  if (rc == CSUB_OK && !a->red) rc = csub_dyn_damping_beta_set(d, a->beta_post);
  if (rc) return rc;
  sw->on = 1;
  sw->t = t;
  csub_ga_stats s;
  csub_ga_get_stats(g, &s);
  st->steps += s.steps;
  st->residual_evals += s.residual_evals;
  st->jacobian_evals += s.jacobian_evals;
  st->newton_iters += s.newton_iters;
  if ((rc = csub_dyn_state(d, &y, &yp))) return rc;
  if (a->red) csub_ga_new_pattern(g); /* the dynamic layout's pattern (dyn relayout) */
  return csub_ga_init(g, t, y, yp);
}
