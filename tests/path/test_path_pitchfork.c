/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigid-bar column on springs: symmetric bifurcation, stability counts, branch switching,
 * in displacement form and in a mixed (stress-unknown) form. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/path.h"
#include "testlib.h"

/* A rigid bar of length L, pinned at its foot with a rotational spring k, carries at its
 * top an axial spring k_a loaded by a vertical force λ (deflection u of the load point).
 * Unknowns θ (bar rotation) and u; e = u − L(1 − cos θ) is the spring's shortening.
 *   U = ½ k θ² + ½ k_a e²,   R = ∇U − λ (0, 1)
 * Equilibrium: k_a e = λ and k θ = λ L sin θ: the trivial path θ = 0 and the secondary
 * path λ = k θ / (L sin θ), crossing at P_cr = k/L (Bažant & Cedolin, Stability of
 * Structures, §4.1; Thompson & Hunt, A General Theory of Elastic Stability, §2). On the
 * trivial path det K = k_a (k − λ L): stable below P_cr, one unstable direction above;
 * the secondary path is stable (det K = k_a k (1 − θ cot θ) > 0: supercritical).
 * The mixed form adds the spring force N as an unknown (Hellinger–Reissner):
 *   U = ½ k θ² + N e − N² / (2 k_a),   z = (θ, u, N),
 * whose tangent is a saddle-point matrix with one negative eigenvalue from N. */
static const double KR = 100.0, LB = 2.0, KA = 1e4;
static double Pcr(void) { return KR / LB; }

typedef struct model {
  int mixed;
} model;

static int force(void *user, const double *z, double *f)
{
  const model *m = user;
  const double th = z[0], e = z[1] - LB * (1 - cos(th));
  if (!m->mixed) {
    f[0] = KR * th - KA * e * LB * sin(th);
    f[1] = KA * e;
  } else {
    const double N = z[2];
    f[0] = KR * th - N * LB * sin(th);
    f[1] = N;
    f[2] = e - N / KA;
  }
  return 0;
}

/* dense column-major into the full pattern */
static int tangent(void *user, const double *z, csub_sparse *K)
{
  const model *m = user;
  const double th = z[0], e = z[1] - LB * (1 - cos(th)), s = sin(th), c = cos(th);
  if (!m->mixed) {
    const double k[4] = {KR + KA * LB * LB * s * s - KA * e * LB * c, -KA * LB * s, -KA * LB * s,
                         KA};
    for (int q = 0; q < 4; q++) K->values[q] = k[q];
  } else {
    const double N = z[2];
    const double k[9] = {KR - N * LB * c, 0, -LB * s, 0, 0, 1, -LB * s, 1, -1 / KA};
    for (int q = 0; q < 9; q++) K->values[q] = k[q];
  }
  return 0;
}

static csub_sparse *full_pattern(int n)
{
  csub_index cp[4], ri[9];
  for (int j = 0; j <= n; j++) cp[j] = (csub_index)j * n;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) ri[j * n + i] = i;
  csub_sparse *S = NULL;
  csub_sparse_create_csc(NULL, n, n, cp, ri, NULL, &S);
  return S;
}

typedef struct track {
  int n_stress; /* det K carries (−1)^n_stress from the stress unknowns' negative eigenvalues */
  int n_primary_stable, n_primary_unstable, n_secondary, bad;
  int choice;
  double max_theta, err_secondary, err_eig;
} track;

static int on_point(void *user, const csub_path_point *pt)
{
  track *tr = user;
  const double th = pt->z[0], lam = pt->lambda;
  if (pt->branch == 0) {
    if (fabs(th) > 1e-12) tr->bad++;
    if (pt->type == CSUB_PATH_BIFURCATION) return 0;
    const int unstable = lam > Pcr();
    if (pt->n_unstable != unstable || pt->det_sign != ((unstable + tr->n_stress) % 2 ? -1 : 1)) {
      tr->bad++;
      if (getenv("CSUB_TEST_VERBOSE"))
        fprintf(stderr, "bad primary lam %g nu %lld det %d\n", lam, (long long)pt->n_unstable,
                pt->det_sign);
    }
    if (unstable)
      tr->n_primary_unstable++;
    else
      tr->n_primary_stable++;
    if (isfinite(pt->eig_min))
      tr->err_eig = fmax(tr->err_eig, fabs(pt->eig_min - (KR - lam * LB)) / KR);
  } else {
    tr->n_secondary++;
    if (th * tr->choice <= 0 || pt->n_unstable != 0 || pt->det_sign != (tr->n_stress ? -1 : 1))
      tr->bad++;
    tr->err_secondary = fmax(tr->err_secondary, fabs(lam - KR * th / (LB * sin(th))) / Pcr());
    tr->max_theta = fmax(tr->max_theta, fabs(th));
  }
  return 0;
}

static void run(csub_context *ctx, int mixed, int do_switch, int choice)
{
  model m = {mixed};
  const int n = mixed ? 3 : 2;
  csub_sparse *pat = full_pattern(n);
  const double p[3] = {0, 1, 0};
  const unsigned char mask[3] = {0, 0, 1};
  csub_path_problem pb = {.n = n,
                          .force = force,
                          .tangent = tangent,
                          .pattern = pat,
                          .load = p,
                          .n_stress = mixed ? 1 : 0,
                          .stress_mask = mixed ? mask : NULL,
                          .user = &m};
  track tr = {.choice = choice, .n_stress = mixed};
  csub_path_options o = {.step0 = 7.0,
                         .dlambda_max = 10.0,
                         .ds_max = 0.1,
                         .max_points = 300,
                         .lambda_max = do_switch ? 1e3 : 2.5 * Pcr(),
                         .monitor_dof = 0,
                         .max_deflection = 1.5,
                         .eigenvalue = 1,
                         .switch_branch = do_switch,
                         .branch_choice = choice,
                         .point_cb = on_point,
                         .point_user = &tr};
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  const double z0[3] = {0, 0, 0};
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.n_bifurcation == 1);
  CHECK(r.n_limit == 0);
  CHECK_CLOSE(r.bifurcation_points[0].lambda, Pcr(), 1e-9, 0);
  CHECK(tr.bad == 0);
  CHECK(tr.n_primary_stable > 0);
  CHECK(tr.err_eig < 1e-9);
  if (do_switch) {
    CHECK(r.stop == CSUB_PATH_DEFLECTION);
    CHECK(tr.n_secondary > 5);
    CHECK(tr.max_theta >= 1.5);
    CHECK(tr.err_secondary < 1e-8);
  } else {
    CHECK(r.stop == CSUB_PATH_LAMBDA_BOUND);
    CHECK(tr.n_primary_unstable > 0 && tr.n_secondary == 0);
  }
  printf("test_path_pitchfork: mixed = %d, switch = %d, choice = %+d, lambda_bif = %.15g "
         "(k/L = %.15g), points = %ld, newton = %ld, secondary err = %.2e\n",
         mixed, do_switch, choice, r.bifurcation_points[0].lambda, Pcr(), r.n_points,
         r.newton_iters, tr.err_secondary);
  csub_path_free(&P);
  csub_sparse_free(&pat);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  for (int mixed = 0; mixed < 2; mixed++) {
    run(ctx, mixed, 0, 1);
    run(ctx, mixed, 1, 1);
    run(ctx, mixed, 1, -1);
  }
  csub_context_free(&ctx);
  return csub_test_summary("test_path_pitchfork");
}
