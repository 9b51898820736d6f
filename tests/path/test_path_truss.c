/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Von Mises truss with a series spring: limit points, snap-back, controls, checkpoints. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/path.h"
#include "testlib.h"

/* Two bars (axial stiffness EA, half-span A_SPAN, rise H, length L0 = sqrt(a² + h²))
 * meet at the apex; a spring K_S connects the apex (deflection w, downwards) to the
 * loaded point (deflection v). With the Green strain ε = (w² − 2hw)/(2L0²) the truss
 * energy is U = 2·½ EA L0 ε² and its force is exactly cubic,
 *   P_t(w) = EA/L0³ · w (w − h)(w − 2h),   K_t(w) = EA/L0³ (3w² − 6hw + 2h²)
 * (Crisfield, Non-linear Finite Element Analysis of Solids and Structures, Vol. 1,
 * §1.2 and §9.2; Bažant & Cedolin, Stability of Structures, §2.6). dP_t/dw = 0 gives
 * the limit points w = h(1 ∓ 1/√3) with λ = ± P_lim, P_lim = 2 EA h³ / (3√3 L0³).
 * Equilibrium of the series spring: λ = P_t(w), v = w + λ/k_s; det K = k_s K_t(w);
 * v turns back (snap-back) where K_t(w) = −k_s if k_s < EA h²/L0³. */
static const double EA = 1e6, A_SPAN = 1.0, H = 0.1, K_S = 2000.0;

static double L0c(void) { return pow(A_SPAN * A_SPAN + H * H, 1.5); }
static double Pt(double w) { return EA / L0c() * w * (w - H) * (w - 2 * H); }
static double Kt(double w) { return EA / L0c() * (3 * w * w - 6 * H * w + 2 * H * H); }
static double Plim(void) { return 2 * EA * H * H * H / (3 * sqrt(3.0) * L0c()); }

static int force(void *u, const double *z, double *f)
{
  (void)u;
  f[0] = Pt(z[0]) - K_S * (z[1] - z[0]);
  f[1] = K_S * (z[1] - z[0]);
  return 0;
}

static int tangent(void *u, const double *z, csub_sparse *K)
{
  (void)u;
  K->values[0] = Kt(z[0]) + K_S; /* (0,0) */
  K->values[1] = -K_S;           /* (1,0) */
  K->values[2] = -K_S;           /* (0,1) */
  K->values[3] = K_S;            /* (1,1) */
  return 0;
}

/* per-point checks against the analytic path and stability */
typedef struct track {
  int n, bad_path, bad_det, bad_count, v_turns, last_tv_sign;
  double last_lambda;
  long last_step;
} track;

static int on_point(void *user, const csub_path_point *pt)
{
  track *tr = user;
  const double w = pt->z[0], v = pt->z[1], lam = pt->lambda;
  tr->n++;
  if (fabs(lam - Pt(w)) > 1e-7 * Plim() || fabs(v - w - lam / K_S) > 1e-9) tr->bad_path++;
  const double kt = Kt(w);
  if (fabs(kt) > 1e-3 * EA * H * H / L0c()) {
    if (pt->det_sign != (kt > 0 ? 1 : -1)) tr->bad_det++;
    if (pt->n_unstable != (kt < 0 ? 1 : 0)) tr->bad_count++;
  }
  const int tv = pt->tangent[1] > 0 ? 1 : -1;
  if (tr->last_tv_sign && tv != tr->last_tv_sign) tr->v_turns++;
  tr->last_tv_sign = tv;
  tr->last_lambda = lam;
  tr->last_step = pt->step;
  return 0;
}

static csub_sparse *pattern2(void)
{
  const csub_index cp[3] = {0, 2, 4}, ri[4] = {0, 1, 0, 1};
  csub_sparse *S = NULL;
  csub_sparse_create_csc(NULL, 2, 2, cp, ri, NULL, &S);
  return S;
}

static const double P_LOAD[2] = {0, 1};

static csub_path_problem problem(const csub_sparse *pat)
{
  csub_path_problem pb = {
      .n = 2, .force = force, .tangent = tangent, .pattern = pat, .load = P_LOAD};
  return pb;
}

/* Arc length through both limit points and both snap-back turns of v, on `backend`
 * with `corrector` (MUMPS: K symmetric, its LDLᵀ with the border eliminated, the count
 * from its inertia); returns the numeric factorizations. */
static long arclength(csub_context *ctx, const csub_sparse *pat, csub_factor_backend backend,
                      csub_path_corrector corrector)
{
  track tr = {0};
  csub_path_options o = {.step0 = 20.0,
                         .max_points = 2000,
                         .monitor_dof = 0,
                         .max_deflection = 2.1 * H,
                         .factorization = backend,
                         .corrector = corrector,
                         .point_cb = on_point,
                         .point_user = &tr};
  csub_path_problem pb = problem(pat);
  pb.symmetric = backend == CSUB_FACTOR_MUMPS;
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  const double z0[2] = {0, 0};
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_DEFLECTION);
  CHECK(r.n_limit == 2);
  CHECK(r.n_bifurcation == 0);
  CHECK(r.limit_points[0].type == CSUB_PATH_LIMIT_MAX);
  CHECK(r.limit_points[1].type == CSUB_PATH_LIMIT_MIN);
  CHECK_CLOSE(r.limit_points[0].lambda, Plim(), 1e-9, 0);
  CHECK_CLOSE(r.limit_points[1].lambda, -Plim(), 1e-9, 0);
  CHECK_CLOSE(r.limit_points[0].monitor, H * (1 - 1 / sqrt(3.0)), 1e-6, 0);
  CHECK_CLOSE(r.limit_points[1].monitor, H * (1 + 1 / sqrt(3.0)), 1e-6, 0);
  CHECK_CLOSE(r.max_load, Plim(), 1e-9, 0);
  CHECK(tr.bad_path == 0 && tr.bad_det == 0 && tr.bad_count == 0);
  CHECK(tr.v_turns == 2); /* snap-back: v goes back and forth again */
  CHECK(r.n_analyze == 1);
  CHECK(r.backend == backend);
  printf("test_path_truss: arclength %s %s: points = %ld, newton = %ld, failed = %ld, "
         "factorizations = %ld, lambda_max = %.12g (analytic %.12g), lambda_min = %.12g\n",
         csub_factor_backend_name(backend),
         corrector == CSUB_PATH_CORRECTOR_MODIFIED ? "modified" : "full", r.n_points,
         r.newton_iters, r.failed_steps, r.factorizations, r.limit_points[0].lambda, Plim(),
         r.limit_points[1].lambda);
  csub_path_free(&P);
  CHECK(P == NULL);
  return r.factorizations;
}

/* Displacement control on w passes the λ limit points (w grows monotonically). */
static void displacement_control_w(csub_context *ctx, const csub_sparse *pat)
{
  track tr = {0};
  csub_path_options o = {.control = CSUB_PATH_DISPLACEMENT,
                         .control_dof = 0,
                         .step0 = 0.004,
                         .ds_max = 0.01,
                         .max_points = 500,
                         .monitor_dof = 0,
                         .max_deflection = 2.5 * H,
                         .point_cb = on_point,
                         .point_user = &tr};
  csub_path_problem pb = problem(pat);
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  const double z0[2] = {0, 0};
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_DEFLECTION);
  CHECK(r.n_limit == 2);
  if (r.n_limit == 2) {
    CHECK_CLOSE(r.limit_points[0].lambda, Plim(), 1e-9, 0);
    CHECK_CLOSE(r.limit_points[1].lambda, -Plim(), 1e-9, 0);
  }
  CHECK(tr.bad_path == 0 && tr.bad_det == 0);
  csub_path_free(&P);
}

/* Displacement control on v fails at the first snap-back turn, load control at the
 * maximum: both end in STEP_FAILED right before the analytic turning point. */
static void failing_controls(csub_context *ctx, const csub_sparse *pat)
{
  const double wt = H - sqrt(H * H - (2 * H * H + K_S * L0c() / EA) / 3);
  const double vt = wt + Pt(wt) / K_S;
  csub_path_problem pb = problem(pat);
  const double z0[2] = {0, 0};
  csub_path *P = NULL;
  csub_path_options o = {.control = CSUB_PATH_DISPLACEMENT,
                         .control_dof = 1,
                         .step0 = 0.01,
                         .ds_max = 0.02,
                         .max_points = 500};
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  double z[2], lam;
  CHECK_OK(csub_path_get_state(P, z, &lam));
  CHECK(r.stop == CSUB_PATH_STEP_FAILED);
  CHECK(z[1] <= vt * (1 + 1e-9));
  CHECK_CLOSE(z[1], vt, 1e-3, 0);
  printf("test_path_truss: v control stops at v = %.9g (snap-back turn %.9g)\n", z[1], vt);
  csub_path_free(&P);

  csub_path_options ol = {.control = CSUB_PATH_LOAD, .step0 = 50.0, .max_points = 500};
  CHECK_OK(csub_path_create(ctx, &pb, &ol, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_STEP_FAILED);
  CHECK(r.lambda <= Plim() * (1 + 1e-9));
  CHECK_CLOSE(r.lambda, Plim(), 1e-3, 0);
  printf("test_path_truss: load control stops at lambda = %.9g (P_lim %.9g)\n", r.lambda, Plim());
  csub_path_free(&P);
}

/* A run restarted from a checkpoint continues exactly as the uninterrupted run. */
static void checkpoint_resume(csub_context *ctx, const csub_sparse *pat)
{
  char file[256];
  const char *tmp = getenv("TMPDIR");
  snprintf(file, sizeof file, "%s/csub_path_ckpt_%ld.bin", tmp ? tmp : "/tmp", (long)getpid());
  csub_path_problem pb = problem(pat);
  const double z0[2] = {0, 0};
  track t1 = {0}, t2 = {0};
  csub_path_options o = {.step0 = 20.0,
                         .max_points = 15,
                         .checkpoint_file = file,
                         .point_cb = on_point,
                         .point_user = &t1};
  csub_path *P = NULL, *Q = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  CHECK_OK(csub_path_run(P, NULL));
  o.checkpoint_file = NULL;
  o.max_points = 30;
  CHECK_OK(csub_path_set_options(P, &o));
  csub_path_result r1, r2;
  CHECK_OK(csub_path_run(P, &r1));
  double z1[2], l1;
  csub_path_get_state(P, z1, &l1);

  o.max_points = 15;
  o.point_user = &t2;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &Q));
  CHECK_OK(csub_path_resume(Q, file));
  CHECK_OK(csub_path_run(Q, &r2));
  double z2[2], l2;
  csub_path_get_state(Q, z2, &l2);
  CHECK_CLOSE(l2, l1, 1e-12, 1e-12);
  CHECK_CLOSE(z2[0], z1[0], 1e-12, 1e-15);
  CHECK(t2.last_step == t1.last_step);
  /* the minimum lies in points 15..30: found by both */
  CHECK(r2.n_limit == 1 && r1.n_limit == 2);
  if (r2.n_limit == 1 && r1.n_limit == 2) {
    CHECK(r2.limit_points[0].step == r1.limit_points[1].step);
    CHECK_CLOSE(r2.limit_points[0].lambda, r1.limit_points[1].lambda, 1e-12, 0);
  }
  CHECK(t1.bad_path == 0 && t2.bad_path == 0);

  /* contracts of the file functions */
  CHECK(csub_path_resume(Q, "no/such/dir/ckpt.bin") == CSUB_EIO);
  FILE *f = fopen(file, "wb");
  fputs("not a checkpoint", f);
  fclose(f);
  CHECK(csub_path_resume(Q, file) == CSUB_EINPUT);
  CHECK_CLOSE(csub_path_get_state(Q, z2, &l2) == CSUB_OK ? l2 : NAN, l1, 1e-12, 1e-12);
  remove(file);
  csub_path_free(&P);
  csub_path_free(&Q);
}

static void contracts(csub_context *ctx, const csub_sparse *pat)
{
  csub_path *P = NULL;
  csub_path_problem pb = problem(pat);
  csub_path_options o = {.step0 = 1.0};
  CHECK(csub_path_create(ctx, NULL, &o, &P) == CSUB_EINVAL);
  const double zero[2] = {0, 0};
  csub_path_problem bad = pb;
  bad.load = zero;
  CHECK(csub_path_create(ctx, &bad, &o, &P) == CSUB_EINPUT && P == NULL);
  bad = pb;
  bad.n = 3;
  CHECK(csub_path_create(ctx, &bad, &o, &P) == CSUB_EINPUT);
  csub_path_options ob = {.step0 = 1.0, .branch_choice = 2};
  CHECK(csub_path_create(ctx, &pb, &ob, &P) == CSUB_EINPUT);
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  csub_path_stop st;
  CHECK(csub_path_step(P, &st) == CSUB_EINVAL);
  CHECK(csub_path_get_state(P, NULL, NULL) == CSUB_EINVAL);
  CHECK(csub_path_switch_branch(P, 1) == CSUB_EINVAL);
  CHECK_OK(csub_path_start(P, zero, 0.0));
  CHECK(csub_path_switch_branch(P, 1) == CSUB_EINVAL); /* no bifurcation located */
  CHECK(csub_path_switch_branch(P, 0) == CSUB_EINVAL);
  CHECK(strcmp(csub_path_point_type_name(CSUB_PATH_LIMIT_MAX), "limit_max") == 0);
  CHECK(strcmp(csub_path_stop_name(CSUB_PATH_LOAD_DROP), "load_drop") == 0);
  csub_path_free(&P);
  csub_path_free(&P);
  csub_path_free(NULL);
}

/* The load-drop stop ends the run once λ fell below the fraction after the maximum. */
static void load_drop(csub_context *ctx, const csub_sparse *pat)
{
  csub_path_problem pb = problem(pat);
  csub_path_options o = {.step0 = 20.0, .max_points = 2000, .load_drop = 0.5};
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  const double z0[2] = {0, 0};
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_LOAD_DROP);
  CHECK(r.n_limit == 1 && r.lambda < 0.5 * Plim());
  csub_path_free(&P);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  csub_sparse *pat = pattern2();
  CHECK(pat != NULL);
  const long n_full = arclength(ctx, pat, CSUB_FACTOR_KLU, CSUB_PATH_CORRECTOR_FULL);
  arclength(ctx, pat, CSUB_FACTOR_MUMPS, CSUB_PATH_CORRECTOR_FULL);
  /* the modified corrector: the same analytic path and critical points, and fewer
   * factorizations (one per point where the last point's K suffices) */
  const long n_mod = arclength(ctx, pat, CSUB_FACTOR_MUMPS, CSUB_PATH_CORRECTOR_MODIFIED);
  CHECK(n_mod < n_full);
  displacement_control_w(ctx, pat);
  failing_controls(ctx, pat);
  checkpoint_resume(ctx, pat);
  contracts(ctx, pat);
  load_drop(ctx, pat);
  csub_sparse_free(&pat);
  csub_context_free(&ctx);
  return csub_test_summary("test_path_truss");
}
