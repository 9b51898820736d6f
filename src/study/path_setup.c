/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, set-up: the fe build (or the reduced basis), the load and its reference
 * magnitude, the monitor point and the tube's rings, the λ scale of the steps, and the
 * path room's problem and options. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study/path_run.h"

static int cb_force(void *user, const csub_real *z, csub_real *f)
{
  ps_run *r = user;
  return csub_fe_internal_force(r->s->fe, z, f) ? CSUB_ERECOVERABLE : 0;
}

static int cb_tangent(void *user, const csub_real *z, csub_sparse *K)
{
  ps_run *r = user;
  return csub_fe_tangent_values(r->s->fe, z, K->values) ? CSUB_ERECOVERABLE : 0;
}

/* The tube's ovalization pairs along the monitored direction (outputs.ovalization). */
static int find_rings(ps_run *r)
{
  const csub_model_substructure *sub = &r->model->substructures[r->s->substructure];
  return csub_ovalization_setup(r->model, sub, r->s->mesh, r->mon_comp, &r->oval);
}

/* Monitor point: the first interface whose node has a free dof, else the mesh node with
 * the largest load; deflection component: its largest load component. */
static int find_monitor(ps_run *r)
{
  const csub_model_substructure *sub = &r->model->substructures[r->s->substructure];
  csub_fe_model *fe = r->s->fe;
  r->mon_point = -1;
  /* a reduced model's fe build has every interface free: its frame (interfaces[0]) is
   * held through q_frame = 0, so it is not the monitor */
  for (int i = r->red ? 1 : 0; i < sub->n_interfaces && r->mon_point < 0; i++) {
    csub_index pt = r->s->node_point[sub->interfaces[i].node_index];
    for (int d = 0; d < 6 && pt >= 0; d++)
      if (csub_fe_dof_index(fe, pt, d) >= 0) {
        r->mon_point = pt;
        break;
      }
  }
  if (r->mon_point < 0) { /* the mesh point with the largest load */
    csub_real best = -1;
    for (csub_index pt = 0; pt < csub_fe_n_points(fe); pt++)
      for (int d = 0; d < 3; d++) {
        csub_index k = csub_fe_dof_index(fe, pt, d);
        if (k >= 0 && fabs(r->p[k]) > best) {
          best = fabs(r->p[k]);
          r->mon_point = pt;
        }
      }
  }
  r->mon_dof = -1;
  csub_real best = 0;
  for (int d = 0; d < 3 && r->mon_point >= 0; d++) {
    csub_index k = csub_fe_dof_index(fe, r->mon_point, d);
    if (k >= 0 && fabs(r->p[k]) > best) {
      best = fabs(r->p[k]);
      r->mon_dof = k;
      r->mon_comp = d;
      r->mon_sign = r->p[k] > 0 ? 1 : -1;
    }
  }
  if (r->mon_dof < 0) { /* a load on other points only (e.g. a moment): free dof of the point */
    for (int d = 0; d < 3 && r->mon_point >= 0 && r->mon_dof < 0; d++) {
      csub_index k = csub_fe_dof_index(fe, r->mon_point, d);
      if (k >= 0) {
        r->mon_dof = k;
        r->mon_comp = d;
        r->mon_sign = 1;
      }
    }
  }
  if (r->mon_dof < 0)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "path: no free translation to monitor (the model "
                      "has no free interface node and no loaded free node)");
  return CSUB_OK;
}

/* path_branch (0 primary, 1 secondary) and path_branch_side (+1/-1) from the model's
 * parameters; absent parameters keep the primary branch. */
static int branch_parameters(csub_context *ctx, const csub_model *model, int *branch, int *side)
{
  const csub_model_param *pa = NULL;
  if (csub_model_parameter(model, "path_branch", &pa) == CSUB_OK && pa) {
    if (pa->is_string) {
      if (strcmp(pa->string, "primary") == 0)
        *branch = 0;
      else if (strcmp(pa->string, "secondary") == 0)
        *branch = 1;
      else
        return CSUB_ERROR(ctx, CSUB_EINPUT,
                          "%s: path: parameter path_branch = '%s' (expected "
                          "primary, secondary, 0 or 1)",
                          model->path, pa->string);
    } else if (pa->number == 0 || pa->number == 1) {
      *branch = (int)pa->number;
    } else {
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: path: parameter path_branch = %g (expected 0: "
                        "primary or 1: secondary)",
                        model->path, pa->number);
    }
  }
  pa = NULL;
  if (csub_model_parameter(model, "path_branch_side", &pa) == CSUB_OK && pa) {
    if (pa->is_string || (pa->number != 1 && pa->number != -1))
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: path: parameter path_branch_side must be +1 or "
                        "-1",
                        model->path);
    *side = (int)pa->number;
  }
  csub_context_clear_error(ctx);
  return CSUB_OK;
}

/* The reference magnitude of the load: the load case's resultant force (whole structure)
 * plus its pressures, times its factor [N per unit λ]; 1 for a load without either. */
static csub_real load_reference(const csub_model_load_case *lc)
{
  csub_real F[3] = {0, 0, 0}, pres = 0;
  for (int i = 0; i < lc->n_items; i++) {
    for (int k = 0; k < 3; k++) F[k] += lc->items[i].force[k];
    if (lc->items[i].kind == CSUB_LOAD_PRESSURE) pres += fabs(lc->items[i].pressure);
  }
  csub_real ref = fabs(lc->factor) * (sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) + pres);
  return ref > 0 ? ref : 1;
}

/* λ scale of the steps: max_load over the reference load, else max_deflection over the
 * linear tip deflection per unit λ (sign-independent), else 1. */
static int lambda_scale(ps_run *r)
{
  const csub_model *model = r->model;
  csub_fe_model *fe = r->s->fe;
  csub_real *z0 = r->z0;
  r->lambda_ref = 1;
  if (model->solver.path.max_load > 0) {
    r->lambda_ref = model->solver.path.max_load / r->load_ref;
    return CSUB_OK;
  }
  if (!(model->solver.path.max_deflection > 0)) return CSUB_OK;
  int rc = r->reduced ? csub_study_path_reduced_linear(r, z0) : csub_fe_solve_linear(fe, 1.0, z0);
  if (rc) return rc;
  if (fabs(r->p[r->mon_dof]) == 0) {
    /* no force at the monitored point (e.g. a pure moment): monitor its
     * translation with the largest linear response instead */
    csub_real best = 0;
    for (int d = 0; d < 3; d++) {
      csub_index k = csub_fe_dof_index(fe, r->mon_point, d);
      if (k >= 0 && fabs(z0[k]) > best) {
        best = fabs(z0[k]);
        r->mon_dof = k;
        r->mon_comp = d;
        r->mon_sign = z0[k] > 0 ? 1 : -1;
      }
    }
    if ((rc = find_rings(r))) return rc; /* rings along the new direction */
  }
  csub_real wl = fabs(z0[r->mon_dof]);
  memset(z0, 0, (size_t)r->n * sizeof *z0);
  if (wl > 0) r->lambda_ref = model->solver.path.max_deflection / wl;
  return CSUB_OK;
}

/* The path room's problem (the full fe model or the reduced coordinates) and options. */
static int path_problem(ps_run *r, const csub_fe_counts *cnt)
{
  const csub_model *model = r->model;
  const csub_study_path_options *opts = r->opts;
  const csub_real lambda_ref = r->lambda_ref;
  csub_real ai = model->solver.path.arc_initial > 0 ? model->solver.path.arc_initial : 1e-2;
  csub_real amax = model->solver.path.arc_max > 0 ? model->solver.path.arc_max : 1e-1;
  csub_real amin = model->solver.path.arc_min > 0 ? model->solver.path.arc_min : 1e-6;
  r->arc_initial = ai;
  r->arc_min = amin;
  r->pb = (csub_path_problem){.n = r->n,
                              .force = cb_force,
                              .tangent = cb_tangent,
                              .pattern = r->pattern,
                              .load = r->p,
                              .n_stress = cnt->stress,
                              .stress_mask = r->mask,
                              .n_outputs = PS_N_OUT,
                              .output_names = csub_study_path_out_names,
                              .outputs = csub_study_path_outputs,
                              .user = r,
                              .symmetric = 1}; /* dead loads: K is the Hessian of the energy */
  if (r->reduced) { /* the reduced coordinates; outputs from the expanded states */
    r->pb.n = r->m;
    r->pb.force = csub_study_path_reduced_force;
    r->pb.tangent = csub_study_path_reduced_tangent;
    r->pb.pattern = r->inner.pattern;
    r->pb.load = r->inner.load;
    r->pb.n_stress = r->inner.n_stress;
    r->pb.stress_mask = r->inner.stress_mask;
    r->pb.symmetric = 0; /* small and dense: KLU with the dense count (inertia_max_n) */
  }
  r->po = (csub_path_options){
      .step0 = ai * lambda_ref,
      .dlambda_max = amax * lambda_ref,
      .max_points = opts->max_points > 0                ? opts->max_points
                    : model->solver.path.max_points > 0 ? model->solver.path.max_points
                                                        : 200,
      .lambda_max = model->solver.path.max_load > 0 ? lambda_ref * (1 + 1e-9) : 0,
      .monitor_dof = r->reduced ? r->mon_x : r->mon_dof,
      .max_deflection = model->solver.path.max_deflection,
      .load_drop = opts->load_drop < 0   ? 0
                   : opts->load_drop > 0 ? opts->load_drop
                                         : 0.5,
      .eigenvalue = opts->eigenvalue,
      .factorization = model->solver.factorization,
      .corrector = (csub_path_corrector)model->solver.path.corrector,
      .point_cb = csub_study_path_point,
      .point_user = r};
  /* Branch choice: the model parameter `path_branch` (1: at the first simple
   * bifurcation of the primary path, switch onto the secondary branch along the critical
   * eigenvector and follow it; 0: stay on the primary branch) and `path_branch_side`
   * (+1/-1: which side of the null vector). Parameters, so `--set path_branch=1` works
   * for any model that declares them. */
  int branch = 0, side = 1;
  int rc = branch_parameters(r->ctx, model, &branch, &side);
  if (rc) return rc;
  if (branch) {
    r->po.switch_branch = 1;
    r->po.switch_index = 0;
    r->po.branch_choice = side;
  }
  r->branch = branch;
  if (r->dir) {
    snprintf(r->ckpt, sizeof r->ckpt, "%s/path.ckpt", r->dir);
    r->po.checkpoint_file = r->ckpt;
  }
  return CSUB_OK;
}

int csub_study_path_setup(ps_run *r, int sign)
{
  csub_context *ctx = r->ctx;
  const csub_model *model = r->model;
  const csub_model_load_case *lc = r->lc;
  r->vtu_every = r->opts->vtu_every == 0 ? 10 : r->opts->vtu_every;
  r->d_factor = model->substructures[r->isub].reduction.d_factor > 0
                    ? model->substructures[r->isub].reduction.d_factor
                    : 1.5;
  r->mon_x = -1;
  /* a reduced basis is built on the fe model with every interface free (its frame held
   * by q_frame = 0), so the expanded states live in that model */
  int rc = csub_study_fe_build(ctx, model, r->isub, lc->name,
                               r->reduced ? CSUB_SUPPORT_FREE : CSUB_SUPPORT_JOINTS_FIXED, &r->s);
  if (rc) return rc;
  csub_fe_model *fe = r->s->fe;
  r->n = csub_fe_n_unknowns(fe);
  r->n_points = csub_fe_n_points(fe);
  if (r->reduced &&
      (rc = csub_study_path_reduced_setup(r, r->isub, lc, &r->bstats, &r->bcached, &r->btime)))
    return rc;
  r->res->n_unknowns = r->reduced ? r->m : r->n;
  r->p = malloc((size_t)r->n * sizeof *r->p);
  r->mask = calloc((size_t)r->n, 1);
  r->u6 = malloc((size_t)r->n_points * 6 * sizeof *r->u6);
  r->u3 = malloc((size_t)csub_mesh_n_nodes(r->s->mesh) * 3 * sizeof *r->u3);
  r->zc = malloc((size_t)r->n * sizeof *r->zc);
  r->zd = malloc((size_t)r->n * sizeof *r->zd);
  r->zlast = malloc((size_t)r->n * sizeof *r->zlast);
  r->z0 = calloc((size_t)r->n, sizeof *r->z0);
  if (!r->p || !r->mask || !r->u6 || !r->u3 || !r->zc || !r->zd || !r->zlast || !r->z0)
    return CSUB_ENOMEM;
  if ((rc = csub_fe_load_vector(fe, r->p))) return rc;
  if (sign != 0 && sign != lc->sign)
    for (csub_index i = 0; i < r->n; i++) r->p[i] = -r->p[i];
  r->applied_sign = sign != 0 ? sign : lc->sign;
  r->load_ref = load_reference(lc);
  r->res->load_ref = r->load_ref;
  csub_index nnz;
  const csub_index *cp, *ri;
  csub_fe_counts cnt;
  if ((rc = csub_fe_counts_get(fe, &cnt)) || (rc = csub_fe_pattern(fe, &nnz, &cp, &ri)) ||
      (rc = csub_sparse_create_csc(ctx, r->n, r->n, cp, ri, NULL, &r->pattern)))
    return rc;
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64; k++) {
      csub_index i = csub_fe_stress_index(fe, e, k);
      if (i < 0) break;
      r->mask[i] = 1;
    }
  if ((rc = find_monitor(r)) || (rc = find_rings(r)) || (rc = lambda_scale(r))) return rc;
  r->res->lambda_ref = r->lambda_ref;
  if (r->reduced) {
    r->mon_x = csub_study_path_reduced_monitor(r);
    if (r->mon_x < 0)
      csub_log(ctx, 1,
               "path: the monitor point is not an interface of the reduced model: no "
               "deflection bound, limit deflections 0");
  }
  if ((rc = path_problem(r, &cnt))) return rc;
  return csub_path_create(ctx, &r->pb, &r->po, &r->P);
}

void csub_study_path_release(ps_run *r)
{
  if (r->table) csub_table_close(&r->table, 0);
  csub_path_free(&r->P);
  csub_sparse_free(&r->pattern);
  csub_study_fe_free(&r->s);
  free(r->p), free(r->mask), free(r->u6), free(r->u3), free(r->zc), free(r->zd), free(r->zlast);
  csub_ovalization_free(&r->oval);
  free(r->z0);
  csub_reduced_path_free(&r->rp);
  csub_reduced_free(&r->red);
  free(r->q), free(r->xlast), free(r->zx);
}
