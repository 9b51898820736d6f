/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The tangent-stability event: a cantilever along the spin axis loses lateral stability when
 * the spin rate reaches its first bending frequency (centrifugal softening), vs Euler–Bernoulli;
 * the full kind's count of unstable directions (csub_dyn_tangent_unstable) 0 → 1 → 2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "dyn/modal.h"
#include "testlib.h"

/*
 * A cantilever along the spin axis z (root on the axis, tip mass on the axis) stays straight
 * under ψ'' = a: nothing pushes it sideways. Its lateral stiffness in the spinning frame is
 * K − ω² M_t (M_t: the translational mass, centrifugal softening Pᵀ S M S P), so the tangent's
 * lowest eigenvalue crosses zero when ω = a t equals the first bending frequency of the beam
 * WITHOUT rotary inertia: the Euler–Bernoulli cantilever with a tip mass m,
 *   1 + cos x cosh x + μ x (cos x sinh x − sin x cosh x) = 0,  μ = m/(ρA L),
 *   ω = x² √(EI/(ρA L⁴)).
 * Two bending stiffnesses (EI_z = 2 EI_y) give two crossings, t_1 = ω_y/a and t_2 = ω_z/a.
 */
static const double L = 2, EI = 1.4e3, RHOA = 1.2, TIPM = 0.5, ACC = 20; /* SI; a [rad/s²] */

static double eb_omega(double ei)
{
  double mu = TIPM / (RHOA * L), lo = 0.3, hi = 1.8751;
  for (int k = 0; k < 200; k++) { /* the root below the clamped-free 1.8751 */
    double x = 0.5 * (lo + hi);
    double g = 1 + cos(x) * cosh(x) + mu * x * (cos(x) * sinh(x) - sin(x) * cosh(x));
    double glo = 1 + cos(lo) * cosh(lo) + mu * lo * (cos(lo) * sinh(lo) - sin(lo) * cosh(lo));
    if ((g > 0) == (glo > 0))
      lo = x;
    else
      hi = x;
  }
  double x = 0.5 * (lo + hi);
  return x * x * sqrt(ei / (RHOA * L * L * L * L));
}

static int law(void *user, double t, double out[3])
{
  (void)user;
  out[0] = 0.5 * ACC * t * t;
  out[1] = ACC * t;
  out[2] = ACC;
  return 0;
}

/* Euler–Bernoulli mixed beam of n elements along +z from the origin, EI_y = EI, EI_z = 2 EI,
 * root clamped, tip mass; no rotary inertia matters for the test (S acts on translations). */
static csub_fe_model *beam_z(csub_context *ctx, int n, csub_index *tip)
{
  double *X = calloc(3 * (size_t)(n + 1), sizeof *X);
  csub_index *conn = malloc(2 * (size_t)n * sizeof *conn);
  for (int i = 0; i <= n; i++) X[3 * i + 2] = L * i / n;
  for (int e = 0; e < n; e++) {
    conn[2 * e] = e;
    conn[2 * e + 1] = e + 1;
  }
  csub_fe_section s = {0};
  s.young = 70e9;
  s.poisson = 0.3;
  s.area = 2.8e6 / s.young;
  s.density = RHOA / s.area;
  s.iy = EI / s.young;
  s.iz = 2 * EI / s.young;
  s.torsion_j = 2 * EI / s.young;
  s.orientation[0] = 1; /* local y along global x */
  csub_fe_model *m = NULL;
  int rc = csub_fe_model_create_arrays(ctx, n + 1, X, n, 2, conn, "beam_mixed", &s, &m);
  free(X);
  free(conn);
  if (rc) return NULL;
  csub_index root = 0;
  if (csub_fe_clamp(m, &root, 1, CSUB_FE_ALL) || csub_fe_add_point_mass(m, n, TIPM, NULL) ||
      csub_fe_model_finalize(m)) {
    csub_fe_model_free(&m);
    return NULL;
  }
  *tip = n;
  return m;
}

/* OpenBLAS threads on these tiny dense operators cost ~10× on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_index tip = 0;
  csub_fe_model *fe = beam_z(ctx, 8, &tip);
  CHECK(fe != NULL);
  if (fe == NULL) return csub_test_summary("test_dyn_tangent");
  double w1 = eb_omega(EI), w2 = eb_omega(2 * EI), t1 = w1 / ACC, t2 = w2 / ACC;
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0, 0, 0}, law, NULL};
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = 1e-6;
  o.atol = 1e-10;

  /* reduced kind (Ψ = identity on the displacements, CONDENSED): the located root */
  csub_index N = csub_fe_n_unknowns(fe), nu = 0;
  double *U = calloc((size_t)N * N, sizeof *U);
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int d = 0; d < 6; d++) {
      csub_index i = csub_fe_dof_index(fe, p, d);
      if (i >= 0) U[i + N * nu++] = 1;
    }
  csub_reduced *red = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, (int)nu, U, NULL, 0, CSUB_STRESS_CONDENSED, &red));
  free(U);
  o.tangent_root = 1;
  csub_dyn *d = NULL;
  if (red) CHECK_OK(csub_dyn_create_reduced(ctx, red, fe, &mo, &o, &d));
  /* modal coordinates; those above 60 Hz quasi-static: the torsion (~100 Hz), which the
   * sudden ψ'' = a at t = 0 would set ringing, follows its static twist */
  if (d) CHECK_OK(csub_dyn_modal_condense(d, 60, NULL, NULL));
  if (d) {
    CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
    double tr = 0, lam0 = 0, lam = 0;
    int ev = -1, n_cross = 0;
    CHECK_OK(csub_dyn_tangent_eig(d, &lam0, NULL));
    double tc = -1;
    int count_ok = 1, n_rows = 0;
    for (double tout = 0.1; tout <= 1.6 + 1e-9; tout += 0.1) {
      CHECK_OK(csub_dyn_advance(d, tout, &tr, &ev));
      /* the reduced count of unstable directions: 0 before t_1, 1 after, 2 after t_2
       * (rows within 1 % of a crossing not judged) */
      csub_index nun = -1;
      CHECK_OK(csub_dyn_tangent_unstable(d, &nun));
      int want = tr < 0.99 * t1                     ? 0
                 : tr > 1.01 * t1 && tr < 0.99 * t2 ? 1
                 : tr > 1.01 * t2                   ? 2
                                                    : -1;
      if (want >= 0 && nun != want) count_ok = 0;
      n_rows += want >= 0;
      if (getenv("DYN_DEBUG")) {
        csub_dyn_stats st;
        csub_dyn_get_stats(d, &st);
        printf("  t = %g, steps = %ld, h = %g\n", tr, st.steps, st.last_step);
      }
      while (ev == CSUB_DYN_TANGENT_CROSSING) {
        if (n_cross++ == 0) {
          tc = tr;
          CHECK_OK(csub_dyn_tangent_eig(d, &lam, NULL));
        }
        CHECK_OK(csub_dyn_advance(d, tout, &tr, &ev));
      }
    }
    double lam_end = 0;
    CHECK_OK(csub_dyn_tangent_eig(d, &lam_end, NULL));
    printf("test_dyn_tangent: reduced: lambda_1(0) = %.6g 1/s^2 (w_EB^2 = %.6g), crossing at "
           "t = %.6f s vs Euler-Bernoulli w_1/a = %.6f s (%+.3f %%), lambda_1 there = %.2e, "
           "crossings = %d, lambda_1(1.6 s) = %.4g\n",
           lam0, w1 * w1, tc, t1, 100 * (tc - t1) / t1, lam, n_cross, lam_end);
    CHECK(n_cross == 1);                 /* λ_1 changes sign once (λ_2 crosses later) */
    CHECK_CLOSE(lam0, w1 * w1, 5e-3, 0); /* at rest: the Euler–Bernoulli frequency² */
    CHECK_CLOSE(tc, t1, 3e-3, 0);        /* the same to the discretization */
    CHECK(fabs(lam) <= 1e-5 * w1 * w1);  /* and located where λ_1 vanishes */
    CHECK(lam_end < 0);
    CHECK(count_ok && n_rows >= 14); /* 0 → 1 at the Euler–Bernoulli t_1 */
  }
  csub_dyn_free(&d);

  /* full kind: the sign of det of the tangent at output rows flips at t_1 and back at t_2;
   * again on 340 elements (2 380 unknowns, 2 040 in the condensed tangent), whose condensed tangent is factored as two KLU
   * substructures on two threads (csub_klu_schur_split) */
  o.tangent_root = 0;
  o.rtol = 1e-4; /* the beam stays straight; only the sign of det at q ≈ 0 matters here */
  o.atol = 1e-6;
  csub_fe_model *fe_fine = beam_z(ctx, 340, &tip);
  CHECK(fe_fine != NULL);
  for (int pass = 0; pass < 2; pass++) {
    if (pass) o.rtol = 1e-3, o.atol = 1e-5; /* q ≈ 0 still; the fine beam's stiff axial modes */
    CHECK_OK(csub_dyn_create(ctx, pass ? fe_fine : fe, &mo, &o, &d));
    if (d) {
      CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
      double tr = 0, first_neg = -1, first_pos_after = -1, lam = 0;
      double first_one = -1, first_two = -1; /* the count of unstable directions: 0 → 1 → 2 */
      int count_parity_ok = 1;
      for (int k = 1; k <= 100; k++) {
        double tout = 0.02 * k;
        CHECK_OK(csub_dyn_advance(d, tout, &tr, NULL));
        int sg = 0;
        CHECK_OK(csub_dyn_tangent_eig(d, &lam, &sg));
        if (sg < 0 && first_neg < 0) first_neg = tr;
        if (sg > 0 && first_neg > 0 && first_pos_after < 0) first_pos_after = tr;
        csub_index nu = -1;
        CHECK_OK(csub_dyn_tangent_unstable(d, &nu));
        if (nu >= 1 && first_one < 0) first_one = tr;
        if (nu >= 2 && first_two < 0) first_two = tr;
        if (nu < 0 || nu > 2 || (nu % 2 ? -1 : 1) != sg) count_parity_ok = 0;
      }
      printf("test_dyn_tangent: full, %d elements: n_unstable 1 from t = %.2f s, 2 from t = "
             "%.2f s (det sign +1 again)\n",
             pass ? 340 : 8, first_one, first_two);
      /* the count rises at both crossings (the second one restores the det sign) */
      CHECK(first_one == first_neg && first_two == first_pos_after);
      CHECK(count_parity_ok); /* (−1)^n_unstable = the det sign at every row */
      csub_dyn_stats st;
      csub_dyn_get_stats(d, &st);
      printf("test_dyn_tangent: full, %d elements: det sign -1 from t = %.2f s (t_1 = %.4f s), "
             "+1 again from t = %.2f s (t_2 = %.4f s); lowest_eig = %g (not computed for full "
             "systems); det-sign separator %ld\n",
             pass ? 340 : 8, first_neg, t1, first_pos_after, t2, lam, st.tangent_separator);
      /* the first output row after each crossing, to the discretization (3e-3) */
      CHECK(first_neg > t1 * (1 - 3e-3) && first_neg <= t1 * (1 + 3e-3) + 0.02);
      CHECK(first_pos_after > t2 * (1 - 3e-3) && first_pos_after <= t2 * (1 + 3e-3) + 0.02);
      CHECK(isnan(lam));
      CHECK(pass ? st.tangent_separator == 6 : st.tangent_separator == 0); /* one node: 6 */
    }
    csub_dyn_free(&d);
  }
  csub_fe_model_free(&fe_fine);
  /* contract: a full system has no tangent root function */
  o.tangent_root = 1;
  CHECK(csub_dyn_create(ctx, fe, &mo, &o, &d) == CSUB_EINVAL && d == NULL);
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_tangent");
}
