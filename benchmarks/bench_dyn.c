/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_dyn: the tube maneuver (seed Eq. 25), model 2 vs the full model on IDA/KLU. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "dyn/modal.h"

static int law(void *user, double t, double out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

typedef struct result {
  double setup, wall, tmax, f_cut, f_max;
  int n_stiff;
  csub_dyn_stats st;
  long long n;
  int rc;
} result;

/* One maneuver 0..t_end: the full model (red == NULL) or the reduced one. */
static result run_one(csub_context *ctx, const csub_model *model, const csub_reduced *red,
                      double t_end, double f_cut, double dcj)
{
  result r;
  memset(&r, 0, sizeof r);
  double w0 = csub_wall_seconds();
  csub_study_fe *s = NULL;
  csub_dyn *d = NULL;
  r.rc = csub_study_fe_build(ctx, model, 0, NULL,
                             red ? CSUB_SUPPORT_FREE : CSUB_SUPPORT_JOINTS_FIXED, &s);
  if (r.rc) return r;
  const csub_model_joint *j = &model->joints[0];
  const csub_model_motion *mo = &model->motions[j->motion_index];
  csub_dyn_frame_motion fm = {{0}, {0}, law, (void *)mo};
  memcpy(fm.axis, mo->axis, sizeof fm.axis);
  memcpy(fm.origin, model->nodes[j->node_index].position, sizeof fm.origin);
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = model->solver.rtol; /* the same tolerances for both */
  o.atol = model->solver.atol;
  o.share = 0.5;
  o.dcj_lsetup = dcj;
  for (int i = 0; i < model->n_nodes; i++)
    if (strcmp(model->nodes[i].name, "tip") == 0) o.tip_point = s->node_point[i];
  r.rc = red ? csub_dyn_create_reduced(ctx, red, s->fe, &fm, &o, &d)
             : csub_dyn_create(ctx, s->fe, &fm, &o, &d);
  /* model 2: modal coordinates, the reduced frequencies above f_cut out of the error test */
  if (r.rc == CSUB_OK && red && f_cut >= 0) {
    r.f_cut = f_cut > 0 ? f_cut : csub_dyn_modal_auto_cutoff(red);
    r.rc = csub_dyn_modal_filter(d, r.f_cut, &r.n_stiff, &r.f_max);
  }
  double w1 = csub_wall_seconds();
  if (r.rc == CSUB_OK) r.rc = csub_dyn_init(d, 0, NULL, NULL);
  double tr = 0;
  for (int k = 1; r.rc == CSUB_OK && k <= 300; k++) {
    r.rc = csub_dyn_advance(d, t_end * k / 300, &tr, NULL);
    csub_dyn_quantities q;
    if (r.rc == CSUB_OK && csub_dyn_get_quantities(d, &q) == CSUB_OK && fabs(q.tip[1]) > r.tmax)
      r.tmax = fabs(q.tip[1]);
  }
  r.wall = csub_wall_seconds() - w1;
  r.setup = w1 - w0;
  csub_dyn_get_stats(d, &r.st);
  r.n = (long long)csub_dyn_n_coords(d);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  return r;
}

static void print(const char *name, const result *r, csub_context *ctx)
{
  printf("bench_dyn: %s: status = %s\n", name, r->rc ? csub_context_last_error(ctx) : "ok");
  printf("bench_dyn: %s: unknowns = %lld\n", name, r->n);
  printf("bench_dyn: %s: setup_s = %.3f\n", name, r->setup);
  printf("bench_dyn: %s: wall_s = %.4f\n", name, r->wall);
  printf("bench_dyn: %s: steps = %ld\n", name, r->st.steps);
  printf("bench_dyn: %s: residual_evals = %ld\n", name, r->st.residual_evals);
  printf("bench_dyn: %s: jacobian_evals = %ld\n", name, r->st.jacobian_evals);
  printf("bench_dyn: %s: klu_factor = %ld\n", name, r->st.klu_factor);
  printf("bench_dyn: %s: klu_refactor = %ld\n", name, r->st.klu_refactor);
  printf("bench_dyn: %s: newton_iters = %ld\n", name, r->st.newton_iters);
  printf("bench_dyn: %s: tip_uy_abs_max_m = %.6g\n", name, r->tmax);
  if (r->f_cut > 0 || r->f_max > 0)
    printf("bench_dyn: %s: f_cut_hz = %.1f, f_max_hz = %.1f, filtered = %d\n", name, r->f_cut,
           r->f_max, r->n_stiff);
}

/* usage: bench_dyn [t_end_s (3)] [--set name=value ...] [--cut auto|none|HZ] [--only full|model2]
 *        [--dcj X]
 * (run from the repository root). --cut: model 2's reduced frequencies above HZ are left
 * out of the error test (csub_dyn_modal_filter; auto = 1.5 × the highest natural mode;
 * none = the plain Ψ coordinates) [auto]; --dcj: IDASetDeltaCjLSetup [IDA's 0.25].
 * Runs the full model and model 2 of models/tube.yaml side by side at the same
 * tolerances; --set n_circ=.. --set n_axial=.. gives the cost growth with the mesh. */
/* OpenBLAS' threads on the n ≈ 20 reduced operators cost 20× on a loaded machine */
void openblas_set_num_threads(int n);

int main(int argc, char **argv)
{
  openblas_set_num_threads(1);
  double t_end = argc > 1 ? atof(argv[1]) : 3.0;
  const char *sets[17];
  int n_sets = 0;
  double f_cut = 0; /* 0 = auto, < 0 = none */
  const char *only = "";
  double dcj = 0; /* IDASetDeltaCjLSetup, 0 = IDA's 0.25 */
  for (int i = 2; i + 1 < argc && n_sets < 16; i += 2) {
    if (strcmp(argv[i], "--set") == 0) sets[n_sets++] = argv[i + 1];
    if (strcmp(argv[i], "--only") == 0) only = argv[i + 1];
    if (strcmp(argv[i], "--dcj") == 0) dcj = atof(argv[i + 1]);
    if (strcmp(argv[i], "--cut") == 0)
      f_cut = strcmp(argv[i + 1], "none") == 0   ? -1
              : strcmp(argv[i + 1], "auto") == 0 ? 0
                                                 : atof(argv[i + 1]);
  }
  csub_context *ctx = NULL;
  csub_model *model = NULL, *model2 = NULL;
  if (csub_context_create(&ctx)) return 1;
  int rc = csub_model_load(ctx, "models/tube.yaml", n_sets, sets, &model);
  sets[n_sets] = "reduction=model2";
  if (rc == CSUB_OK) rc = csub_model_load(ctx, "models/tube.yaml", n_sets + 1, sets, &model2);
  csub_reduced *red = NULL;
  double wr = csub_wall_seconds();
  char cache[4200], base[4096];
  int need_red = strcmp(only, "full") != 0;
  if (rc == CSUB_OK && need_red) rc = csub_study_reduced_path(model2, 0, base, sizeof base);
  if (rc == CSUB_OK && need_red) {
    snprintf(cache, sizeof cache, "%s-%.12s", base, model2->hash);
    rc = csub_study_reduce(ctx, model2, 0, cache, 0, &red, NULL, NULL);
  }
  wr = csub_wall_seconds() - wr;
  if (rc) {
    fprintf(stderr, "bench_dyn: error = %s\n", csub_context_last_error(ctx));
    return 1;
  }
  printf("bench_dyn: model = tube.yaml (half, n_circ x n_axial as set), t_end_s = %g\n", t_end);
  printf("bench_dyn: model2_basis_s = %.3f (build or cache load)\n", wr);
  result r2 = {0}, rf = {0};
  if (strcmp(only, "full") != 0) {
    r2 = run_one(ctx, model2, red, t_end, f_cut, dcj);
    print("model2", &r2, ctx);
  }
  if (strcmp(only, "model2") != 0) {
    rf = run_one(ctx, model, NULL, t_end, -1, dcj);
    print("full", &rf, ctx);
  }
  if (r2.wall > 0) printf("bench_dyn: speedup_full_over_model2 = %.1f\n", rf.wall / r2.wall);
  csub_reduced_free(&red);
  csub_model_free(&model);
  csub_model_free(&model2);
  csub_context_free(&ctx);
  return rf.rc || r2.rc ? 1 : 0;
}
