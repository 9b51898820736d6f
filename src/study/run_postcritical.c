/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The cut-off of a full model's post-critical damping (docs/dynamics.md §4h): the same
 * frequency as a reduced model's quasi-static cut-off, 0.9 × the lowest natural frequency
 * of the substructure with its interfaces held (seed Sec. 3: the fixed-interface modes
 * above it respond quasi-statically to the maneuver). */
#include <math.h>

#include "corosub/reduce.h"
#include "corosub/study.h"
#include "dyn/modal.h"
#include "reduce/placed.h"
#include "study/study_impl.h"

csub_real csub_study_post_critical_beta(csub_real beta_model, csub_real zeta, csub_real f_cut_hz)
{
  return f_cut_hz > 0 ? fmax(beta_model, 2 * zeta / (2 * M_PI * f_cut_hz)) : beta_model;
}

int csub_study_run_cutoff_hz(csub_context *ctx, const csub_model *model, csub_real *f_cut_hz)
{
  *f_cut_hz = 0;
  const csub_model_substructure *sub = &model->substructures[0];
  if (model->solver.quasi_static_above_hz > 0) { /* the model's own cut-off */
    *f_cut_hz = model->solver.quasi_static_above_hz;
    return CSUB_OK;
  }
  if (model->solver.quasi_static_above_hz < 0 || sub->n_interfaces < 1) return CSUB_OK; /* none */
  csub_study_fe *s = NULL;
  int rc = csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_FREE, &s);
  if (rc) return rc;
  csub_index pts[64];
  int ni = sub->n_interfaces < 64 ? sub->n_interfaces : 64;
  for (int i = 0; i < ni; i++) pts[i] = s->node_point[sub->interfaces[i].node_index];
  /* one natural mode; the tied stresses (cubic operators) are the cheapest reduced model
   * and leave the mode's frequency unchanged */
  csub_reduce_options o = {0};
  o.natural_modes = 1;
  o.stress = CSUB_STRESS_TIED;
  const csub_real *body = sub->mesh.placed ? sub->mesh.place_rotation : NULL;
  csub_reduced *red = NULL;
  rc = red_build_placed(ctx, s->fe, ni, pts, &o, body, &red, NULL);
  if (rc == CSUB_OK) *f_cut_hz = csub_dyn_modal_auto_quasistatic(red);
  csub_reduced_free(&red);
  csub_study_fe_free(&s);
  return rc;
}
