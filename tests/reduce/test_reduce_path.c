/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Static paths of a cantilever half tube under ±P at the tip section (seed Fig. 7):
 * the full fe model's path (csub_path on csub_fe_*) is the reference. model 1 (natural
 * modes only) must be stiffer than model 2 (condensed: > 3 %); the condensed (Ritz)
 * models never softer than full; the tied model 2 + critical passes through C.
 * The mixed (SPLIT) model 2 + critical must find the full limit load within 3 % with a
 * coarse and a fine step, pass through C and be positive definite at rest.
 * Arguments: "heavy" the paper-like 20 x 40 mesh; last "all" also the plain model 2 in
 * every formulation and the tied model 1; "prelimit" the condensed experiment. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lapacke.h>

#include "corosub/path.h"
#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

static double now_s(void)
{
  struct timespec ts;
  timespec_get(&ts, TIME_UTC);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef struct track {
  int have;
  csub_real lambda;
  csub_index n;
  csub_real *zc;      /* state at the first limit point (if non-NULL) */
  csub_real *zhalf;   /* first state with λ >= half (if non-NULL) */
  csub_real half, lc; /* λ thresholds: half, and λ_C for the crossing */
  csub_real *zcross;  /* first state with λ >= lc (if non-NULL) */
  int have_half, have_cross;
} track;
static int on_point(void *u, const csub_path_point *pt)
{
  track *t = u;
  if (t->zhalf && !t->have_half && pt->lambda >= t->half) {
    memcpy(t->zhalf, pt->z, (size_t)t->n * sizeof *pt->z);
    t->have_half = 1;
  }
  if (t->zcross && !t->have_cross && t->lc > 0 && pt->lambda >= t->lc) {
    memcpy(t->zcross, pt->z, (size_t)t->n * sizeof *pt->z);
    t->have_cross = 1;
  }
  if (pt->type == CSUB_PATH_LIMIT_MAX && !t->have) {
    t->have = 1;
    t->lambda = pt->lambda;
    if (t->zc) memcpy(t->zc, pt->z, (size_t)t->n * sizeof *pt->z);
    return 1;
  }
  return 0;
}

static long path_points = 300; /* max_points of the traces (the fine one needs more) */

/* First limit load of f(z) = λ p; 0 if none below lambda_max. */
static double limit_load(const csub_path_problem *pb, double step0, double lambda_max, track *t)
{
  t->n = pb->n;
  csub_path_options o = {.step0 = step0,
                         .dlambda_max = step0,
                         .max_points = path_points,
                         .lambda_max = lambda_max,
                         .no_bifurcation_detection = 1,
                         .inertia_max_n = -1,
                         .point_cb = on_point,
                         .point_user = t};
  csub_path *P = NULL;
  csub_real *z0 = calloc((size_t)pb->n, sizeof *z0);
  CHECK_OK(csub_path_create(ctx, pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  csub_path_free(&P);
  free(z0);
  return t->have ? t->lambda : 0;
}

/* Reduced path of red under sign·p̄; *cross_err: ‖q(λ_C) − q_C‖/‖q_C‖ of the first reduced
 * point with λ >= λ_C (NAN if none; qc NULL: not computed); *lim_err: ‖q_lim − q_C‖/‖q_C‖
 * of the state at the reduced path's first limit point (NAN if none).
 * Why both: a reduced model that reproduces the full limit point C exactly (C and the
 * critical direction in its span) reaches λ_C only AT its limit point, so whether any of
 * its points has λ >= λ_C is decided by the rounding of the located maximum (measured on
 * the 20 x 40 tube: 336.373345492 vs λ_C = 336.373345494 N, cross_err = NaN). The state at
 * the reduced limit point is the quantity that says "its path passes through C". */
static double reduced_limit_at(const csub_reduced *red, double sign, double step0, double lmax,
                               double lc, const csub_real *qc, double *cross_err, double *lim_err);
static double reduced_limit(const csub_reduced *red, double sign, double step0, double lmax,
                            double lc, const csub_real *qc, double *cross_err)
{
  return reduced_limit_at(red, sign, step0, lmax, lc, qc, cross_err, NULL);
}
static double reduced_limit_at(const csub_reduced *red, double sign, double step0, double lmax,
                               double lc, const csub_real *qc, double *cross_err, double *lim_err)
{
  const int n = csub_reduced_size(red);
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  CHECK_OK(csub_reduced_path_create(ctx, red, &rp, &pb));
  if (!rp) return 0;
  const int m = (int)pb.n, nf = n - m;
  csub_real *load = malloc((size_t)m * sizeof *load), *zx = malloc((size_t)m * sizeof *zx);
  csub_real *zl = malloc((size_t)m * sizeof *zl);
  for (int i = 0; i < m; i++) load[i] = sign * pb.load[i];
  pb.load = load;
  track t = {.zcross = zx, .lc = lc, .zc = zl};
  double l = limit_load(&pb, step0, lmax, &t);
  if (lim_err) {
    *lim_err = NAN;
    if (qc && t.have) {
      double d = 0, s = 0;
      for (int i = 0; i < m; i++)
        d += (zl[i] - qc[nf + i]) * (zl[i] - qc[nf + i]), s += qc[nf + i] * qc[nf + i];
      *lim_err = sqrt(d / s);
    }
  }
  if (cross_err) {
    *cross_err = NAN;
    if (qc && t.have_cross) {
      double d = 0, s = 0;
      for (int i = 0; i < m; i++)
        d += (zx[i] - qc[nf + i]) * (zx[i] - qc[nf + i]), s += qc[nf + i] * qc[nf + i];
      *cross_err = sqrt(d / s);
    }
  }
  csub_reduced_path_free(&rp);
  free(load), free(zx), free(zl);
  return l;
}

/* Diagnostics of a reduced model at the full model's limit state C: projection errors,
 * reduced equilibrium residual and the extreme eigenvalues of the reduced tangent. */
static void at_state_c(const char *name, const csub_reduced *red, csub_fe_model *fe,
                       const csub_real *zc, const csub_real *zh, double lc, csub_real *qc,
                       double *resid, double *sing)
{
  const int n = csub_reduced_size(red);
  double eh = NAN, ec = NAN, em = NAN;
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zh, CSUB_NORM_ENERGY, NULL, &eh));
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zc, CSUB_NORM_ENERGY, NULL, &ec));
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zc, CSUB_NORM_MASS, qc, &em));
  csub_real *f = malloc((size_t)n * sizeof *f), *K = malloc((size_t)n * n * sizeof *K);
  csub_real *w = malloc((size_t)csub_reduced_work_size(red) * sizeof *w);
  csub_real *ev = malloc((size_t)n * sizeof *ev);
  CHECK_OK(csub_reduced_force_tangent(red, qc, f, K, w));
  const csub_real *pr = csub_reduced_load_vector(red);
  double r = 0, sc = 0;
  for (int i = 0; i < n; i++) r += pow(f[i] - lc * pr[i], 2), sc += pow(lc * pr[i], 2);
  *resid = sqrt(r / sc);
  /* eigenvalues of the tangent without the (strain-free, q_frame = 0) frame block */
  const int nf = csub_reduced_n_frame(red), m = n - nf;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) K[i + m * j] = K[(nf + i) + (size_t)n * (nf + j)];
  LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', m, K, m, ev);
  int nneg = 0;
  double amin = INFINITY, amax = 0;
  for (int i = 0; i < m; i++) {
    nneg += ev[i] < 0;
    amin = fmin(amin, fabs(ev[i]));
    amax = fmax(amax, fabs(ev[i]));
  }
  *sing = amin / amax; /* ~0: q_C is a singular equilibrium (a limit point) of the model */
  printf("test_reduce_path: %s at C: projection error (energy) %.3g at 0.5 lambda_C, %.3g at C "
         "(mass %.3g); residual |f(q_C) - lambda_C p|/|lambda_C p| = %.3g; tangent eig min "
         "%.4g, max %.4g, negative %d of %d, min |eig| / max |eig| %.3g\n",
         name, eh, ec, em, *resid, ev[0], ev[m - 1], nneg, m, *sing);
  free(f), free(K), free(w), free(ev);
}

int main(int argc, char **argv)
{
  csub_context_create(&ctx);
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  const int heavy = argc > 1 && strcmp(argv[1], "heavy") == 0;
  const int nc = heavy ? 20 : 8, na = heavy ? 40 : 12;
  const double L = heavy ? 2.0 : 0.6;
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, nc, na, 1, L, 1, 1.0, 0, &fe, pts));
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_sparse *pat = NULL;
  csub_real *p = NULL, *pm = malloc((size_t)N * sizeof *pm);
  unsigned char *mask = NULL;
  csub_path_problem pb;
  CHECK_OK(rt_fe_path_problem(ctx, fe, &pb, &pat, &p, &mask));
  for (csub_index i = 0; i < N; i++) pm[i] = -p[i];
  /* Brazier's collapse moment of the whole tube, 0.99 E R t²/sqrt(1-ν²), as the scale */
  const double Pb =
      0.5 * 0.99 * TUBE_E * TUBE_R * TUBE_T * TUBE_T / sqrt(1 - TUBE_NU * TUBE_NU) / L;
  double lf[2];
  csub_real *zc = malloc((size_t)N * sizeof *zc), *zh = malloc((size_t)N * sizeof *zh);
  track tf = {.zc = zc, .zhalf = zh, .half = 1e30};
  /* first pass for λ_C, second (−P, the mirror image) also records the half-load state */
  lf[0] = limit_load(&pb, 0.1 * Pb, 4 * Pb, &tf);
  pb.load = pm;
  track tm = {.zc = zc, .zhalf = zh, .half = 0.5 * lf[0]};
  lf[1] = limit_load(&pb, 0.1 * Pb, 4 * Pb, &tm);
  printf("test_reduce_path: full model (N = %lld): limit loads +P %.5g N, -P %.5g N "
         "(Brazier half-tube scale %.5g N)\n",
         (long long)N, lf[0], lf[1], Pb);
  CHECK(lf[0] > 0 && lf[1] > 0);
  CHECK_CLOSE(lf[1], lf[0], 1e-6, 0); /* mirror symmetry y -> -y of the half tube */

  /* bases: model 1 (14 natural) and model 2 + critical mode of C± (10 natural, ±C, ±D,
   * 2 critical), each built once TIED; the other formulations and the model 2 without its
   * critical columns are derived from the same M-orthonormal columns (as the study does) */
  const int all = argc > 1 && (strcmp(argv[argc - 1], "all") == 0);
  const int prelimit = argc > 1 && (strcmp(argv[argc - 1], "prelimit") == 0);
  csub_reduced *base[2] = {NULL, NULL};
  for (int b = 0; b < 2; b++) {
    csub_reduce_options o = {.natural_modes = b ? 10 : 14,
                             .static_modes = b ? 4 : 0,
                             .critical_modes = b ? 1 : 0,
                             .stress = CSUB_STRESS_TIED};
    csub_reduce_stats st;
    double t0 = now_s();
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o, &base[b], &st));
    if (!base[b]) goto out;
    printf("test_reduce_path: model %d basis (n = %d) built in %.2f s\n", b + 1,
           csub_reduced_size(base[b]), now_s() - t0);
    if (b == 0) continue;
    printf("test_reduce_path: static states: lambda_C = %.5g, %.5g, w_C = %.4g, %.4g m\n",
           st.lambda_c[0], st.lambda_c[1], st.deflection_c[0], st.deflection_c[1]);
    CHECK_CLOSE(st.lambda_c[0], lf[0], 1e-3, 0); /* same path, same limit point */
    CHECK_CLOSE(-st.lambda_c[1], lf[1], 1e-3, 0);
    /* at a limit point the tangent is singular: μ_1 of K(z_C) x = μ M x must be tiny
     * against the unloaded structure's lowest ω² (the first natural mode) */
    const csub_mode_info *nat = NULL;
    for (int i = 0; i < csub_reduced_size(base[b]) && !nat; i++)
      if (csub_reduced_mode(base[b], i)->kind == CSUB_MODE_NATURAL)
        nat = csub_reduced_mode(base[b], i);
    double w1 = 2 * M_PI * nat->value;
    printf("test_reduce_path: critical mode at C: mu_1 = %.4g, %.4g 1/s^2 (omega_1^2 unloaded "
           "%.4g); critical columns kept %d\n",
           st.critical_mu[0], st.critical_mu[1], w1 * w1, st.n_critical);
    CHECK(fabs(st.critical_mu[0]) < 1e-3 * w1 * w1);
    CHECK(fabs(st.critical_mu[1]) < 1e-3 * w1 * w1);
    CHECK(st.n_critical == 2);
  }
  typedef struct config {
    const char *name;
    int model, critical; /* basis 1 or 2; keep the critical columns */
    csub_reduce_stress stress;
  } config;
  static const config cfg[] = {
      {"split model 2 + critical", 2, 1, CSUB_STRESS_SPLIT},
      {"split model 1", 1, 0, CSUB_STRESS_SPLIT},
      {"condensed model 1", 1, 0, CSUB_STRESS_CONDENSED},
      {"tied model 2 + critical", 2, 1, CSUB_STRESS_TIED},
      {"condensed model 2 + critical", 2, 1, CSUB_STRESS_CONDENSED},
      {"split model 2", 2, 0, CSUB_STRESS_SPLIT},
      {"tied model 2", 2, 0, CSUB_STRESS_TIED},
      {"condensed model 2", 2, 0, CSUB_STRESS_CONDENSED},
      {"tied model 1", 1, 0, CSUB_STRESS_TIED},
  };
  const int ncfg = all ? (int)(sizeof cfg / sizeof cfg[0]) : 5;
  double lim[16] = {0};
  for (int f = prelimit ? 4 : 0; f < (prelimit ? 5 : ncfg); f++) {
    const config *c = &cfg[f];
    const csub_reduced *src = base[c->model - 1];
    const int n0 = csub_reduced_size(src);
    const csub_index Nf = csub_reduced_n_full(src);
    csub_real *cols = malloc((size_t)Nf * n0 * sizeof *cols);
    csub_mode_info *info = malloc((size_t)n0 * sizeof *info);
    int n = 0;
    for (int i = 0; i < n0; i++) {
      const csub_mode_info *mi = csub_reduced_mode(src, i);
      if (!c->critical && mi->kind == CSUB_MODE_CRITICAL) continue;
      memcpy(cols + (size_t)Nf * n, csub_reduced_basis(src) + (size_t)Nf * i,
             (size_t)Nf * sizeof *cols);
      info[n++] = *mi;
    }
    csub_reduced *m = NULL;
    double t0 = now_s();
    CHECK_OK(csub_reduced_create(ctx, fe, n, cols, info, csub_reduced_n_frame(src), c->stress, &m));
    free(cols), free(info);
    if (!m) continue;
    const double tb = now_s() - t0;
    /* stability at rest: eigenvalues of Ā on the non-frame coordinates */
    const int nf = csub_reduced_n_frame(m), mm = n - nf;
    csub_real *K0 = malloc((size_t)mm * mm * sizeof *K0), *ev = malloc((size_t)mm * sizeof *ev);
    for (int j = 0; j < mm; j++)
      for (int i = 0; i < mm; i++)
        K0[i + (size_t)mm * j] = csub_reduced_linear(m)[nf + i + (size_t)n * (nf + j)];
    LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', mm, K0, mm, ev);
    int neg0 = 0;
    for (int i = 0; i < mm; i++) neg0 += ev[i] < 0;
    printf("test_reduce_path: %s (n = %d): at rest %d negative eigenvalues, min %.4g, next "
           "%.4g; operators %.2f s\n",
           c->name, n, neg0, ev[0], ev[1], tb);
    if (c->stress != CSUB_STRESS_TIED) CHECK(neg0 == 0); /* Ā = ΦᵀKΦ: stable at rest */
    free(K0), free(ev);
    csub_real *qc = malloc((size_t)n * sizeof *qc);
    double res = 1, cross = NAN, at_lim = NAN, sing = NAN;
    char nm[96];
    snprintf(nm, sizeof nm, "%s (n = %d)", c->name, n);
    at_state_c(nm, m, fe, zc, zh, -lf[1], qc, &res, &sing);
    /* C (of the -P path) is in model 2's span: an exact equilibrium there */
    if (c->model == 2) CHECK(res < 1e-6);
    /* with the critical direction in the span too, a singular one (Galerkin: the reduced
     * tangent is the projection of the singular full tangent at C) */
    if (c->model == 2 && c->critical) CHECK(sing < 1e-9);
    double l = reduced_limit_at(m, -1.0, 0.1 * Pb, 4 * Pb, lf[1], c->model == 2 ? qc : NULL, &cross,
                                &at_lim);
    lim[f] = l;
    double t1 = now_s();
    printf("test_reduce_path: %s (n = %d): limit load full %.5g N, reduced %s%.5g N (%+.2f %%); "
           "reduced state at lambda_C vs q_C %.3g, at its limit point vs q_C %.3g; operators + "
           "path %.2f s\n",
           c->name, n, lf[1], l > 0 ? "" : "none below ", l > 0 ? l : 4 * Pb,
           100 * ((l > 0 ? l : 4 * Pb) / lf[1] - 1), cross, at_lim, t1 - t0);
    if (c->stress == CSUB_STRESS_SPLIT && c->model == 2 && c->critical) {
      /* the mixed model 2: the 3 % criterion with a fine step (0.01 Pb: no fold jumped) */
      path_points = 2000;
      double lfine = reduced_limit(m, -1.0, 0.01 * Pb, 4 * Pb, lf[1], NULL, NULL);
      path_points = 300;
      printf("test_reduce_path: %s: fine steps: limit load %.5g N (%+.2f %%)\n", c->name, lfine,
             100 * (lfine / lf[1] - 1));
      CHECK(l > 0 && lfine > 0);
      CHECK_CLOSE(l, lf[1], 0.03, 0);
      CHECK_CLOSE(lfine, lf[1], 0.03, 0);
      CHECK(at_lim < 1e-3); /* its path passes through the full model's C: its limit is C */
    }
    if (c->stress == CSUB_STRESS_CONDENSED) { /* Rayleigh–Ritz: never softer than full */
      CHECK(l == 0 || l >= lf[1] * (1 - 1e-3));
      if (c->model == 1) CHECK(l == 0 || l > 1.03 * lf[1]); /* model 1 is too stiff */
    }
    if (c->stress == CSUB_STRESS_TIED && c->model == 2) {
      if (c->critical && !heavy) { /* the seed's formulation, enriched: passes through C */
        CHECK(l > 0);
        CHECK_CLOSE(l, lf[1], 0.03, 0);
        CHECK(at_lim < 1e-3);
      } else if (c->critical) {
        /* the paper-like 20 x 40 mesh: the tied model (indefinite at rest) has its own fold
         * on the primary path BELOW C (docs/reduction.md: 492.71 N whole tube, -26.8 %, with
         * steps that do not jump it), so its first limit is either that fold or, when a coarse
         * step jumps it, C itself; never above C, and a limit near λ_C is C's state.
         * The fold is a real one of the tied model but very sharp (measured 2026-12-13: the
         * 4th negative eigenvalue of the tied tangent, −9.7e6 at rest, reaches 0 there at
         * 246.35615 N half tube; the path turns within ~1e-8 of arc length 0.172), so the
         * steps fall to ~1e-9 before it. Before the corrector's constraint row had a
         * round-off floor (path_corrector.c) such steps could not converge (residual norm
         * 4e-18 / h > ftol) and the path stopped just below the fold with no limit at all */
        CHECK(l > 0 && l <= lf[1] * (1 + 1e-6));
        if (fabs(l / lf[1] - 1) < 0.03) CHECK(at_lim < 1e-3);
      } else {
        CHECK(l > 0 && l < lf[1]); /* without the critical mode: too soft */
      }
    }
    if (prelimit) {
      /* experiment: the same basis plus the full path's state at 0.5 λ_C (a pre-limit
       * state): does the condensed model need the pre-buckling path in its span? */
      const csub_index Nm = csub_reduced_n_full(m);
      csub_real *psi = malloc((size_t)Nm * (n + 1) * sizeof *psi);
      memcpy(psi, csub_reduced_basis(m), (size_t)Nm * n * sizeof *psi);
      memcpy(psi + (size_t)Nm * n, zh, (size_t)Nm * sizeof *psi);
      csub_reduced *mx = NULL;
      CHECK_OK(csub_reduced_create(ctx, fe, n + 1, psi, NULL, csub_reduced_n_frame(m),
                                   CSUB_STRESS_CONDENSED, &mx));
      if (mx) {
        double lx = reduced_limit(mx, -1.0, 0.1 * Pb, 4 * Pb, lf[1], NULL, NULL);
        printf("test_reduce_path: condensed model 2 + critical + state at 0.5 lambda_C "
               "(n = %d): limit load %s%.5g N (%+.2f %%)\n",
               n + 1, lx > 0 ? "" : "none below ", lx > 0 ? lx : 4 * Pb,
               100 * ((lx > 0 ? lx : 4 * Pb) / lf[1] - 1));
      }
      csub_reduced_free(&mx);
      free(psi);
    }
    free(qc);
    csub_reduced_free(&m);
  }
  /* model 1 (mixed) is stiffer than model 2 (mixed), as the seed says */
  if (!prelimit) CHECK(lim[1] == 0 || lim[1] > lim[0]);
out:
  csub_reduced_free(&base[0]);
  csub_reduced_free(&base[1]);
  free(zc), free(zh);
  csub_sparse_free(&pat);
  free(p), free(pm), free(mask);
  csub_fe_model_free(&fe);
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_path");
}
