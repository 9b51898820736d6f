/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_maneuver: the tube maneuver (seed Eq. 25), full model vs model 2, side by side in one run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "corosub/dyn.h"
#include "corosub/mesh.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "dyn/dyn_impl.h"
#include "dyn/modal.h"

/*
 * usage (from the repository root):
 *   bench_maneuver [--t-end S] [--mesh CxA]... [--only full|model2] [--basis run|api]
 *                  [--stress tied|condensed] [--critical K] [--natural N] [--static S]
 *                  [--stiff quasistatic|filter] [--cut auto|none|HZ] [--trace]
 *                  [--probe FILE T0 T1] [--set name=value]... [--compare-solvers]
 *                  [--linear-solver 0|1|2|3]
 * Every --mesh (default 8x12) runs model 2 and the full model of models/tube.yaml at the
 * model file's tolerances, side by side. Model 2's basis: `run` (default) = the one
 * `corosub run` uses (csub_study_reduce and its cache); `api` (implied by --stress,
 * --critical) = csub_reduce_build with --natural (10) natural + --static (4) static modes,
 * --critical critical modes per state C, the --stress form, cached in results/bench-maneuver/.
 * --stiff: the modal coordinates above the cutoff are quasi-static (csub_dyn_modal_condense,
 * default; auto cutoff = 0.9 × the lowest fixed-interface frequency) or only out of the
 * error test (csub_dyn_modal_filter; auto = 1.5 × the highest natural frequency);
 * --trace prints, every 0.05 s, the step size, the coordinates that dominate IDA's weighted
 * local error estimate and the tangent's extreme frequencies; --probe writes the relative
 * velocity field every 1e-4 s between T0 and T1 into FILE-model2.csv / FILE-full.csv;
 * --compare-solvers runs the full model again with linear_solver 3 (COLAMD, the earlier
 * default) and 2 (element stresses condensed) and prints the wall-time ratios;
 * --compare-threads runs it again on one thread (one KLU instead of the two-substructure
 * csub_klu_dd) and prints the ratio; --threads N, --conv-coef X, --dcj X, --max-order N
 * and --atol-v X (atol_velocity) set csub_dyn_options fields (threads of the full model
 * only, the others for both); --compare-atol-v X runs both models again with
 * atol_velocity = X and prints the full model's wall ratio and history change and the
 * speedup at that tolerance;
 * model 2's wall time is the median of 5 runs.
 */

static int law(void *user, double t, double out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

typedef struct bench_opts {
  double t_end;
  int trace, critical, natural, statics, qs, api;
  csub_reduce_stress stress;
  double f_cut;              /* 0 auto, < 0 none */
  double probe_t0, probe_t1; /* > 0: velocity field samples every 1e-4 s into probe_file */
  const char *probe_file;
  int linear_solver; /* csub_dyn_options.linear_solver of the full model */
  int compare_ls;    /* --compare-solvers: the full model with linear_solver 3 (COLAMD) and 2
                        (stresses condensed) as well */
  double conv_coef;  /* --conv-coef: csub_dyn_options.nonlin_conv_coef of both runs (0: default) */
  double dcj;        /* --dcj: csub_dyn_options.dcj_lsetup of both runs (0: IDA's 0.25) */
  int max_order;     /* --max-order: csub_dyn_options.max_order of both runs (0: default) */
  int threads;       /* --threads: csub_dyn_options.threads of the full model (0: default) */
  int compare_threads; /* --compare-threads: the full model again with threads = 1 */
  double atol_v;       /* --atol-v: csub_dyn_options.atol_velocity of both runs (0: the model's) */
  double compare_atol_v; /* --compare-atol-v: both models again with atol_velocity = this */
} bench_opts;

enum { N_OUT = 600 };

typedef struct result {
  double setup, wall, tmax, t_peak;
  double hist[N_OUT + 1]; /* tip u_y at the output times */
  int n_stiff;
  double f_cut;
  csub_dyn_stats st;
  long long n;
  int rc;
} result;

/* The coordinates with the largest |weight × local error| (IDA's estimate of the last step). */
static void trace_errors(csub_dyn *d, double t)
{
  N_Vector ele = N_VClone(d->y), ewt = N_VClone(d->y);
  IDAGetEstLocalErrors(d->ida, ele);
  IDAGetErrWeights(d->ida, ewt);
  const double *e = N_VGetArrayPointer(ele), *w = N_VGetArrayPointer(ewt);
  const double *y = N_VGetArrayPointer(d->y);
  int best[3] = {-1, -1, -1};
  double bv[3] = {0, 0, 0}, sum = 0;
  for (csub_index i = 0; i < d->ny; i++) {
    csub_index c = i < 2 * d->n ? i % d->n : 0;
    double v = i < 2 * d->n && d->alg[c] ? 0 : fabs(e[i] * w[i]); /* IDASetSuppressAlg */
    sum += v * v;
    for (int k = 0; k < 3; k++)
      if (v > bv[k]) {
        for (int l = 2; l > k; l--) {
          bv[l] = bv[l - 1];
          best[l] = best[l - 1];
        }
        bv[k] = v;
        best[k] = (int)i;
        break;
      }
  }
  double h = 0;
  IDAGetLastStep(d->ida, &h);
  printf("trace: t = %.3f, h = %.3e, wrms = %.3e", t, h, sqrt(sum / (double)d->ny));
  for (int k = 0; k < 3 && best[k] >= 0; k++) {
    int i = best[k];
    int part = i < d->n ? 0 : 1;
    int c = part ? i - (int)d->n : i;
    printf(", [%s%d y=%.2e w=%.2e e*w=%.2e]", part ? "v" : "q", c, y[i], w[i], bv[k]);
  }
  if (d->kind == &csub_dyn_sub_reduced &&
      csub_dyn_sub_reduced_tangent_setup(d->ctx, d->sub) == CSUB_OK) {
    double lam[256], m3[3];
    csub_dyn_frame_state fr;
    csub_dyn_frame_at(d, t, &fr, m3);
    if (d->n <= 256 && csub_dyn_sub_reduced_tangent_eig(d->sub, &fr, y, lam) == CSUB_OK)
      printf(", tangent_hz: min %.4g max %.4g", copysign(sqrt(fabs(lam[0])), lam[0]) / 6.2832,
             sqrt(fabs(lam[d->n - 1])) / 6.2832);
  }
  printf("\n");
  N_VDestroy(ele);
  N_VDestroy(ewt);
}

/* One maneuver 0..t_end: the full model (red == NULL) or the reduced one. */
static result run_one(csub_context *ctx, const csub_model *model, const csub_reduced *red,
                      const bench_opts *bo)
{
  static result r; /* large; one at a time */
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
  o.atol_velocity = bo->atol_v > 0 ? bo->atol_v : model->solver.atol_velocity;
  o.share = 0.5;
  if (red ==
      NULL) { /* the codes of --linear-solver: 0 klu, 1 sundials-klu, 2 condensed, 3 colamd */
    o.linear_solver = bo->linear_solver == 1 ? CSUB_DYN_LINSOL_SUNDIALS_KLU : CSUB_DYN_LINSOL_KLU;
    if (bo->linear_solver == 2) o.condense = CSUB_FACTOR_CONDENSE_LOCAL;
    if (bo->linear_solver == 3) o.ordering = CSUB_FACTOR_ORDERING_COLAMD;
  }
  if (bo->conv_coef > 0) o.nonlin_conv_coef = bo->conv_coef;
  if (bo->dcj > 0) o.dcj_lsetup = bo->dcj;
  if (bo->max_order > 0) o.max_order = bo->max_order;
  if (red == NULL && bo->threads > 0) o.threads = bo->threads;

  for (int i = 0; i < model->n_nodes; i++)
    if (strcmp(model->nodes[i].name, "tip") == 0) o.tip_point = s->node_point[i];
  r.rc = red ? csub_dyn_create_reduced(ctx, red, s->fe, &fm, &o, &d)
             : csub_dyn_create(ctx, s->fe, &fm, &o, &d);
  if (r.rc == CSUB_OK && red && bo->f_cut >= 0) {
    r.f_cut = bo->f_cut > 0 ? bo->f_cut
              : bo->qs      ? csub_dyn_modal_auto_quasistatic(red)
                            : csub_dyn_modal_auto_cutoff(red);
    r.rc = bo->qs ? csub_dyn_modal_condense(d, r.f_cut, &r.n_stiff, NULL)
                  : csub_dyn_modal_filter(d, r.f_cut, &r.n_stiff, NULL);
  }
  if (r.rc == CSUB_OK && red && bo->trace &&
      csub_dyn_sub_reduced_tangent_setup(ctx, d->sub) == CSUB_OK) {
    double lam[256] = {0}, q0[256] = {0};
    csub_dyn_frame_state fr;
    memset(&fr, 0, sizeof fr);
    if (d->n <= 256 && csub_dyn_sub_reduced_tangent_eig(d->sub, &fr, q0, lam) == CSUB_OK) {
      printf("trace: reduced pencil at rest [Hz, negative = unstable]:");
      for (csub_index i = 0; i < d->n; i++)
        printf(" %.4g", copysign(sqrt(fabs(lam[i])), lam[i]) / 6.283185307);
      printf("\n");
    }
  }
  double w1 = csub_wall_seconds();
  if (r.rc == CSUB_OK) r.rc = csub_dyn_init(d, 0, NULL, NULL);
  double tr = 0;
  const int n_out = N_OUT;
  for (int k = 1; r.rc == CSUB_OK && k <= n_out; k++) {
    r.rc = csub_dyn_advance(d, bo->t_end * k / n_out, &tr, NULL);
    csub_dyn_quantities q;
    if (r.rc == CSUB_OK && csub_dyn_get_quantities(d, &q) == CSUB_OK) r.hist[k] = q.tip[1];
    if (r.rc == CSUB_OK && fabs(r.hist[k]) > r.tmax) {
      r.tmax = fabs(q.tip[1]);
      r.t_peak = q.t;
    }
    if (bo->trace && r.rc == CSUB_OK && k % (n_out / 60) == 0) trace_errors(d, tr);
  }
  r.wall = csub_wall_seconds() - w1;
  r.setup = w1 - w0;
  if (r.rc == CSUB_OK && bo->probe_file && bo->probe_t1 > bo->probe_t0) {
    /* relative velocity field of the mesh nodes (fe points 0..nodes-1), a diagnostic */
    char fn[512];
    snprintf(fn, sizeof fn, "%s-%s.csv", bo->probe_file, red ? "model2" : "full");
    FILE *f = fopen(fn, "w");
    csub_index np = csub_mesh_n_nodes(s->mesh);
    csub_dyn_init(d, 0, NULL, NULL);
    for (double t = bo->probe_t0; f && t <= bo->probe_t1 + 1e-12; t += 1e-4) {
      if (csub_dyn_advance(d, t, &tr, NULL)) break;
      const double *y;
      csub_dyn_state(d, &y, NULL);
      fprintf(f, "%.5f", t);
      for (csub_index p = 0; p < np; p++) {
        double u[6];
        d->kind->point_value(d->sub, y + d->n, p, u);
        fprintf(f, ",%.6e,%.6e,%.6e", u[0], u[1], u[2]);
      }
      fprintf(f, "\n");
    }
    if (f) fclose(f);
  }
  csub_dyn_get_stats(d, &r.st);
  r.n = (long long)csub_dyn_n_coords(d);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  return r;
}

enum { MODEL2_REPEATS = 5 };

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Model 2 runs in tens of milliseconds, where a page fault or a context switch is a
 * percent: MODEL2_REPEATS runs, the result of the last with the median wall time (*min,
 * *max: the extremes; the full model runs once). */
static result run_model2(csub_context *ctx, const csub_model *model2, const csub_reduced *red,
                         const bench_opts *bo, int *reps, double *min, double *max)
{
  double walls[MODEL2_REPEATS];
  result r = {0};
  *reps = 0;
  for (; *reps < MODEL2_REPEATS; ++*reps) {
    r = run_one(ctx, model2, red, bo);
    walls[*reps] = r.wall;
    if (r.rc) break;
  }
  if (r.rc == CSUB_OK) {
    qsort(walls, (size_t)*reps, sizeof *walls, cmp_double);
    *min = walls[0];
    *max = walls[*reps - 1];
    r.wall = walls[*reps / 2];
  }
  return r;
}

/* max_k |a_k − b_k| over the output rows of two tip histories */
static double history_deviation(const result *a, const result *b)
{
  double dev = 0;
  for (int k = 0; k <= N_OUT; k++) dev = fmax(dev, fabs(a->hist[k] - b->hist[k]));
  return dev;
}

static void print(const char *mesh, const char *name, const result *r, csub_context *ctx)
{
  printf("bench_maneuver: %s %s: status = %s\n", mesh, name,
         r->rc ? csub_context_last_error(ctx) : "ok");
  printf("bench_maneuver: %s %s: unknowns = %lld, setup_s = %.3f, wall_s = %.4f\n", mesh, name,
         r->n, r->setup, r->wall);
  printf("bench_maneuver: %s %s: steps = %ld, residual_evals = %ld, jacobian_evals = %ld, "
         "klu_factor = %ld, klu_refactor = %ld, newton_iters = %ld, newton_fails = %ld, "
         "error_test_fails = %ld\n",
         mesh, name, r->st.steps, r->st.residual_evals, r->st.jacobian_evals, r->st.klu_factor,
         r->st.klu_refactor, r->st.newton_iters, r->st.newton_fails, r->st.error_test_fails);
  if (r->st.klu_separator > 0)
    printf("bench_maneuver: %s %s: klu_separator = %ld (two KLU substructures)\n", mesh, name,
           r->st.klu_separator);
  printf("bench_maneuver: %s %s: tip_uy_abs_max_m = %.6g at t = %.4f s\n", mesh, name, r->tmax,
         r->t_peak);
  if (r->f_cut > 0)
    printf("bench_maneuver: %s %s: f_cut_hz = %.1f, filtered = %d\n", mesh, name, r->f_cut,
           r->n_stiff);
}

/* Model 2 through the C API: 10 natural + 4 static modes (+ critical), the chosen stress form,
 * cached in results/bench-maneuver/ by model hash and options. */
static int build_model2(csub_context *ctx, const csub_model *model, const bench_opts *bo,
                        csub_reduced **red, double *build_s)
{
  const csub_model_substructure *sub = &model->substructures[0];
  char file[512];
  snprintf(file, sizeof file, "results/bench-maneuver/tube-%.12s-%s-n%ds%dc%d.csubred", model->hash,
           bo->stress == CSUB_STRESS_TIED ? "tied" : "condensed", bo->natural, bo->statics,
           bo->critical);
  double w0 = csub_wall_seconds();
  *red = NULL;
  if (bo->api == 0) { /* the basis of `corosub run` (its cache file, csub_study_reduce) */
    char cache[4200], def[4096];
    int rc = csub_study_reduced_path(model, 0, def, sizeof def);
    size_t L = strlen(def);
    if (L > 8 && strcmp(def + L - 8, ".csubred") == 0) def[L - 8] = 0;
    snprintf(cache, sizeof cache, "%s-%.12s.csubred", def, model->hash);
    if (rc == CSUB_OK) rc = csub_study_reduce(ctx, model, 0, cache, 0, red, NULL, NULL);
    *build_s = csub_wall_seconds() - w0;
    return rc;
  }
  char hash[65] = "";
  if (csub_reduced_load(ctx, file, red, hash) == CSUB_OK && strcmp(hash, model->hash) == 0) {
    *build_s = csub_wall_seconds() - w0;
    return CSUB_OK;
  }
  csub_reduced_free(red);
  csub_context_clear_error(ctx);
  csub_study_fe *s = NULL;
  int rc = csub_study_fe_build(ctx, model, 0, sub->reduction.load_case, CSUB_SUPPORT_FREE, &s);
  if (rc) return rc;
  csub_reduce_options o;
  memset(&o, 0, sizeof o);
  o.natural_modes = bo->natural;
  o.static_modes = bo->statics;
  o.d_factor = sub->reduction.d_factor;
  o.stress = bo->stress;
  o.critical_modes = bo->critical;
  csub_index pts[8];
  int ni = sub->n_interfaces < 8 ? sub->n_interfaces : 8;
  for (int i = 0; i < ni; i++) pts[i] = s->node_point[sub->interfaces[i].node_index];
  rc = csub_reduce_build(ctx, s->fe, ni, pts, &o, red, NULL);
  csub_study_fe_free(&s);
  if (rc == CSUB_OK && csub_mkdir_p(ctx, "results/bench-maneuver") == CSUB_OK)
    csub_reduced_write(ctx, *red, file, model->hash, sub->name);
  *build_s = csub_wall_seconds() - w0;
  return rc;
}

/* OpenBLAS' threads on the n ≈ 20 reduced operators cost 20× on a loaded machine */
void openblas_set_num_threads(int n);

int main(int argc, char **argv)
{
  openblas_set_num_threads(1);
  setvbuf(stdout, NULL, _IOLBF, 0); /* progress lines while the long full runs go on */
  bench_opts bo = {3.0, 0, 1, 10, 4, 1, 0, CSUB_STRESS_CONDENSED, 0, 0, 0, NULL, 0, 0,
                   0,   0, 0, 0,  0, 0, 0};
  const char *meshes[8], *sets[16], *only = "";
  int n_mesh = 0, n_sets = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--trace") == 0) {
      bo.trace = 1;
      continue;
    }
    if (strcmp(a, "--compare-solvers") == 0) {
      bo.compare_ls = 1;
      continue;
    }
    if (strcmp(a, "--compare-threads") == 0) {
      bo.compare_threads = 1;
      continue;
    }
    if (v == NULL) break;
    i++;
    if (strcmp(a, "--t-end") == 0)
      bo.t_end = atof(v);
    else if (strcmp(a, "--mesh") == 0 && n_mesh < 8)
      meshes[n_mesh++] = v;
    else if (strcmp(a, "--set") == 0 && n_sets < 12)
      sets[n_sets++] = v;
    else if (strcmp(a, "--only") == 0)
      only = v;
    else if (strcmp(a, "--linear-solver") == 0)
      bo.linear_solver = atoi(v);
    else if (strcmp(a, "--conv-coef") == 0)
      bo.conv_coef = atof(v);
    else if (strcmp(a, "--dcj") == 0)
      bo.dcj = atof(v);
    else if (strcmp(a, "--max-order") == 0)
      bo.max_order = atoi(v);
    else if (strcmp(a, "--threads") == 0)
      bo.threads = atoi(v);
    else if (strcmp(a, "--atol-v") == 0)
      bo.atol_v = atof(v);
    else if (strcmp(a, "--compare-atol-v") == 0)
      bo.compare_atol_v = atof(v);
    else if (strcmp(a, "--critical") == 0)
      bo.critical = atoi(v), bo.api = 1;
    else if (strcmp(a, "--basis") == 0)
      bo.api = strcmp(v, "run") != 0;
    else if (strcmp(a, "--stiff") == 0)
      bo.qs = strcmp(v, "filter") != 0;
    else if (strcmp(a, "--probe") == 0 && i + 2 < argc) {
      bo.probe_file = v;
      bo.probe_t0 = atof(argv[++i]);
      bo.probe_t1 = atof(argv[++i]);
    } else if (strcmp(a, "--natural") == 0)
      bo.natural = atoi(v);
    else if (strcmp(a, "--static") == 0)
      bo.statics = atoi(v);
    else if (strcmp(a, "--stress") == 0)
      bo.stress = strcmp(v, "tied") == 0 ? CSUB_STRESS_TIED : CSUB_STRESS_CONDENSED, bo.api = 1;
    else if (strcmp(a, "--cut") == 0)
      bo.f_cut = strcmp(v, "none") == 0 ? -1 : strcmp(v, "auto") == 0 ? 0 : atof(v);
  }
  if (n_mesh == 0) meshes[n_mesh++] = "8x12";
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  printf("bench_maneuver: model = models/tube.yaml (half), t_end_s = %g, basis = %s, "
         "stiff = %s\n",
         bo.t_end, bo.api ? "api" : "run", bo.qs ? "quasistatic" : "filter");
  int fails = 0;
  for (int m = 0; m < n_mesh; m++) {
    int nc = 0, na = 0;
    if (sscanf(meshes[m], "%dx%d", &nc, &na) != 2) continue;
    char s1[32], s2[32];
    snprintf(s1, sizeof s1, "n_circ=%d", nc);
    snprintf(s2, sizeof s2, "n_axial=%d", na);
    const char *all[16];
    int k = 0;
    for (int i = 0; i < n_sets; i++) all[k++] = sets[i];
    all[k++] = s1;
    all[k++] = s2;
    csub_model *model = NULL, *model2 = NULL;
    int rc = csub_model_load(ctx, "models/tube.yaml", k, all, &model);
    all[k] = "reduction=model2";
    if (rc == CSUB_OK) rc = csub_model_load(ctx, "models/tube.yaml", k + 1, all, &model2);
    result r2 = {0}, rf = {0}, r2v = {0};
    bench_opts bv = bo; /* --compare-atol-v: both models again with this velocity tolerance */
    bv.atol_v = bo.compare_atol_v;
    if (rc == CSUB_OK && strcmp(only, "full") != 0) {
      csub_reduced *red = NULL;
      double bs = 0;
      rc = build_model2(ctx, model2, &bo, &red, &bs);
      printf("bench_maneuver: %s model2: basis_s = %.3f (build or cache)\n", meshes[m], bs);
      int reps = 0;
      double wmin = 0, wmax = 0;
      if (rc == CSUB_OK) {
        r2 = run_model2(ctx, model2, red, &bo, &reps, &wmin, &wmax);
        if (r2.rc == CSUB_OK)
          printf("bench_maneuver: %s model2: wall_s of %d runs: min %.4f, median %.4f, max %.4f\n",
                 meshes[m], reps, wmin, r2.wall, wmax);
        print(meshes[m], "model2", &r2, ctx);
      }
      if (rc == CSUB_OK && bo.compare_atol_v > 0) {
        r2v = run_model2(ctx, model2, red, &bv, &reps, &wmin, &wmax);
        print(meshes[m], "model2-atol-v", &r2v, ctx);
        fails += r2v.rc != CSUB_OK;
      }
      csub_reduced_free(&red);
    }
    if (rc == CSUB_OK && strcmp(only, "model2") != 0) {
      rf = run_one(ctx, model, NULL, &bo);
      print(meshes[m], "full", &rf, ctx);
    }
    if (rc == CSUB_OK && bo.compare_ls && strcmp(only, "model2") != 0) {
      /* the same full model with the other orderings / condensation of csub_dyn_options */
      static const int other[2] = {3, 2};
      static const char *const name[2] = {"full-colamd", "full-condensed"};
      double wall_0 = rf.wall, peak_0 = rf.tmax;
      for (int s = 0; s < 2; s++) {
        bench_opts bu = bo;
        bu.linear_solver = other[s];
        result ru = run_one(ctx, model, NULL, &bu);
        print(meshes[m], name[s], &ru, ctx);
        if (ru.rc == CSUB_OK && rf.rc == CSUB_OK)
          printf("bench_maneuver: %s: wall_%s_over_default = %.2f (peak %+.2e rel)\n", meshes[m],
                 name[s], ru.wall / wall_0, (ru.tmax - peak_0) / peak_0);
        fails += ru.rc != CSUB_OK;
      }
    }
    if (rc == CSUB_OK && bo.compare_threads && strcmp(only, "model2") != 0) {
      /* the same full model on one thread: one KLU instead of two substructures */
      bench_opts bu = bo;
      bu.threads = 1;
      result ru = run_one(ctx, model, NULL, &bu);
      print(meshes[m], "full-1thread", &ru, ctx);
      if (ru.rc == CSUB_OK && rf.rc == CSUB_OK)
        printf("bench_maneuver: %s: wall_1thread_over_default = %.2f (peak %+.2e rel)\n", meshes[m],
               ru.wall / rf.wall, (ru.tmax - rf.tmax) / rf.tmax);
      fails += ru.rc != CSUB_OK;
    }
    if (rc == CSUB_OK && bo.compare_atol_v > 0 && strcmp(only, "model2") != 0) {
      /* the full model with velocities held to atol_velocity: how much of its cost and of
       * its answer the uniform atol's velocity resolution is (docs/dynamics.md) */
      result rv = run_one(ctx, model, NULL, &bv);
      print(meshes[m], "full-atol-v", &rv, ctx);
      if (rv.rc == CSUB_OK && rf.rc == CSUB_OK) {
        printf("bench_maneuver: %s: atol_velocity = %g: full wall_over_default = %.3f, "
               "history_deviation_from_default = %.2e (max |u - u_default| / peak)\n",
               meshes[m], bo.compare_atol_v, rv.wall / rf.wall,
               history_deviation(&rv, &rf) / rf.tmax);
        if (r2v.rc == CSUB_OK && r2v.wall > 0)
          printf("bench_maneuver: %s: atol_velocity = %g: speedup_full_over_model2 = %.1f "
                 "(steps %.2f), model2_history_deviation = %.4f\n",
                 meshes[m], bo.compare_atol_v, rv.wall / r2v.wall,
                 (double)rv.st.steps / (double)r2v.st.steps,
                 history_deviation(&r2v, &rv) / rv.tmax);
      }
      fails += rv.rc != CSUB_OK;
    }
    if (rc) printf("bench_maneuver: %s: error = %s\n", meshes[m], csub_context_last_error(ctx));
    if (r2.wall > 0 && rf.wall > 0) {
      printf("bench_maneuver: %s: model2_history_deviation = %.4f (max |u2 - u_full| / peak)\n",
             meshes[m], history_deviation(&r2, &rf) / rf.tmax);
      printf("bench_maneuver: %s: speedup_full_over_model2 = %.1f (steps %.2f)\n", meshes[m],
             rf.wall / r2.wall, (double)rf.st.steps / (double)r2.st.steps);
      printf("bench_maneuver: %s: model2_peak_deviation = %+.2f %%\n", meshes[m],
             100 * (r2.tmax - rf.tmax) / rf.tmax);
    }
    fails += rc != CSUB_OK || rf.rc || r2.rc;
    csub_model_free(&model);
    csub_model_free(&model2);
  }
  csub_context_free(&ctx);
  return fails ? 1 : 0;
}
