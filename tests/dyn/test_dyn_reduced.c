/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced substructure kind with ALL modes against the full kind: residual,
 * energies, torque, Jacobian (central differences) and the spin-up history. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "dyn/modal.h"
#include "corosub/reduce.h"
#include "dyn_fixtures.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The spin-up law of Simo & Vu-Quoc with T_s = 1 s, ω_s = 3 rad/s (ψ'' ≠ 0). */
static int law(void *user, double t, double out[3])
{
  (void)user;
  const double ws = 3, Ts = 1, c = Ts / (2 * M_PI);
  if (t <= Ts) {
    out[0] = ws / Ts * (t * t / 2 + c * c * (cos(2 * M_PI * t / Ts) - 1));
    out[1] = ws / Ts * (t - c * sin(2 * M_PI * t / Ts));
    out[2] = ws / Ts * (1 - cos(2 * M_PI * t / Ts));
  } else {
    out[0] = ws * (t - Ts / 2);
    out[1] = ws;
    out[2] = 0;
  }
  return 0;
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

static double max_abs(const double *x, csub_index n)
{
  double m = 0;
  for (csub_index i = 0; i < n; i++) m = fmax(m, fabs(x[i]));
  return m;
}

/* Residual of the full and the identity-reduced system at one random state (the
 * identity basis on a clamped fe model makes the two coordinate vectors the same). */
static void compare_residuals(csub_dyn *full, csub_dyn *red, const char *name)
{
  csub_index ny = csub_dyn_n_state(full);
  CHECK(csub_dyn_n_state(red) == ny);
  if (csub_dyn_n_state(red) != ny) return;
  double *y = malloc(ny * sizeof *y), *yp = malloc(ny * sizeof *yp);
  double *F1 = malloc(ny * sizeof *F1), *F2 = malloc(ny * sizeof *F2);
  unsigned seed = 77;
  for (csub_index i = 0; i < ny; i++) {
    y[i] = 1e-3 * urand(&seed);
    yp[i] = 1e-2 * urand(&seed);
  }
  const double t = 0.4; /* ψ' and ψ'' both nonzero */
  CHECK_OK(csub_dyn_residual(full, t, y, yp, F1));
  CHECK_OK(csub_dyn_residual(red, t, y, yp, F2));
  double d = 0;
  for (csub_index i = 0; i < ny; i++) {
    d = fmax(d, fabs(F1[i] - F2[i]));
    if (getenv("DYN_DEBUG") && fabs(F1[i] - F2[i]) > 1e-9 * max_abs(F1, ny))
      printf("  row %lld: full %.9e reduced %.9e\n", (long long)i, F1[i], F2[i]);
  }
  double scale = max_abs(F1, ny);
  printf("test_dyn_reduced: %s: residual max |F_full − F_red| / max|F| = %.3e\n", name, d / scale);
  CHECK(d <= 1e-11 * scale);
  csub_dyn_quantities q1, q2;
  CHECK_OK(csub_dyn_eval_quantities(full, t, y, yp, &q1));
  CHECK_OK(csub_dyn_eval_quantities(red, t, y, yp, &q2));
  CHECK_CLOSE(q2.kinetic, q1.kinetic, 1e-11, 0);
  CHECK_CLOSE(q2.strain, q1.strain, 1e-9, 1e-14);
  CHECK_CLOSE(q2.torque, q1.torque, 1e-10, 1e-12);
  for (int c = 0; c < 3; c++) CHECK_CLOSE(q2.tip[c], q1.tip[c], 1e-12, 1e-15);
  printf("test_dyn_reduced: %s: T = %.9e / %.9e J, torque = %.9e / %.9e N m\n", name, q1.kinetic,
         q2.kinetic, q1.torque, q2.torque);
  free(y);
  free(yp);
  free(F1);
  free(F2);
}

/* Reduced Jacobian against central differences of the reduced residual. */
static void check_jacobian(csub_dyn *d, const char *name)
{
  csub_index ny = csub_dyn_n_state(d);
  double *y = malloc(ny * sizeof *y), *yp = malloc(ny * sizeof *yp);
  double *Fp = malloc(ny * sizeof *Fp), *Fm = malloc(ny * sizeof *Fm),
         *fd = malloc(ny * sizeof *fd);
  double *Jd = calloc((size_t)ny * ny, sizeof *Jd);
  unsigned seed = 5;
  for (csub_index i = 0; i < ny; i++) {
    y[i] = 1e-3 * urand(&seed);
    yp[i] = 1e-2 * urand(&seed);
  }
  const double t = 0.3, cj = 41.0;
  const csub_sparse *J = NULL;
  CHECK_OK(csub_dyn_jacobian(d, t, y, yp, cj, &J));
  if (J) csub_sparse_to_dense(J, Jd, ny);
  double worst = 0;
  for (csub_index j = 0; j < ny - 1; j++) {
    double h = 1e-5, y0 = y[j], p0 = yp[j];
    y[j] = y0 + h;
    csub_dyn_residual(d, t, y, yp, Fp);
    y[j] = y0 - h;
    csub_dyn_residual(d, t, y, yp, Fm);
    y[j] = y0;
    for (csub_index i = 0; i < ny; i++) fd[i] = (Fp[i] - Fm[i]) / (2 * h);
    yp[j] = p0 + h;
    csub_dyn_residual(d, t, y, yp, Fp);
    yp[j] = p0 - h;
    csub_dyn_residual(d, t, y, yp, Fm);
    yp[j] = p0;
    for (csub_index i = 0; i < ny; i++) fd[i] += cj * (Fp[i] - Fm[i]) / (2 * h);
    double cmax = 1e-300, err = 0;
    for (csub_index i = 0; i < ny - 1; i++) cmax = fmax(cmax, fabs(fd[i]));
    for (csub_index i = 0; i < ny - 1; i++) err = fmax(err, fabs(fd[i] - Jd[i + ny * j]));
    worst = fmax(worst, err / cmax);
  }
  printf("test_dyn_reduced: %s: Jacobian vs central differences, max column-relative error "
         "= %.3e\n",
         name, worst);
  CHECK(worst < 1e-5); /* rounding-limited (measured 2e-8 tied, 1e-6 condensed) */
  free(y);
  free(yp);
  free(Fp);
  free(Fm);
  free(fd);
  free(Jd);
}

/* Tip history (every 0.05 s over 0..T) of a system; returns the number of samples. */
static int history(csub_dyn *d, double T, double *out, int max)
{
  int k = 0;
  if (csub_dyn_init(d, 0, NULL, NULL)) return 0;
  for (; k < max; k++) {
    double t = 0.05 * (k + 1), tr;
    if (t > T + 1e-12 || csub_dyn_advance(d, t, &tr, NULL)) break;
    csub_dyn_quantities q;
    csub_dyn_get_quantities(d, &q);
    out[k] = q.tip[1];
  }
  return k;
}

static void compare_histories(csub_dyn *full, csub_dyn *red, const char *name)
{
  enum { NS = 40 };
  double a[NS], b[NS];
  int na = history(full, 2.0, a, NS), nb = history(red, 2.0, b, NS);
  CHECK(na == NS && nb == NS);
  double peak = max_abs(a, na), d = 0;
  for (int k = 0; k < na && k < nb; k++) d = fmax(d, fabs(a[k] - b[k]));
  csub_dyn_stats s1, s2;
  csub_dyn_get_stats(full, &s1);
  csub_dyn_get_stats(red, &s2);
  printf("test_dyn_reduced: %s: spin-up 0-2 s, peak |u_y| = %.6e m, max |full − reduced| = "
         "%.3e m (%.2e of the peak); steps %ld / %ld\n",
         name, peak, d, d / peak, s1.steps, s2.steps);
  CHECK(peak > 1e-4);
  CHECK(d <= 1e-4 * peak); /* rtol 1e-8: the two runs differ only by rounding in Newton */
}

/* OpenBLAS threads on these tiny dense operators cost ~10× on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  beam_data b = {2, 2.8e6, 1e6, 1.4e3, 1.2, 70e9, 0.3, 1};
  csub_index tip;
  const double o[3] = {0.5, -0.2, 0.1}, Rz[9] = {0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1};
  csub_fe_model *fe = fixture_beam(ctx, &b, 4, o, Rz, 0.5, &tip);
  CHECK(fe != NULL);
  if (fe == NULL) return csub_test_summary("test_dyn_reduced");
  csub_index N = csub_fe_n_unknowns(fe);
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0.5, -0.2, 0.1}, law, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  opt.tip_point = tip;
  csub_dyn *full = NULL, *red = NULL;
  CHECK_OK(csub_dyn_create(ctx, fe, &mo, &opt, &full));

  /* 1. TIED with Ψ = identity: the reduced coordinates are z itself (stress columns massless) */
  double *I = calloc((size_t)N * N, sizeof *I);
  for (csub_index i = 0; i < N; i++) I[i + N * i] = 1;
  csub_reduced *rt = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, (int)N, I, NULL, 0, CSUB_STRESS_TIED, &rt));
  CHECK_OK(csub_dyn_create_reduced(ctx, rt, fe, &mo, &opt, &red));
  if (full && red) {
    compare_residuals(full, red, "beam identity (tied)");
    check_jacobian(red, "beam identity (tied)");
    compare_histories(full, red, "beam identity (tied)");
  }
  csub_dyn_free(&red);

  /* 2. CONDENSED with Ψ = identity on the displacement unknowns: stresses condensed
   *    element by element, the full model's energy as a function of u (reduce.h). */
  csub_index nu = 0;
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int dd = 0; dd < 6; dd++)
      if (csub_fe_dof_index(fe, p, dd) >= 0) nu++;
  double *U = calloc((size_t)N * nu, sizeof *U);
  csub_index c = 0;
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int dd = 0; dd < 6; dd++) {
      csub_index i = csub_fe_dof_index(fe, p, dd);
      if (i >= 0) U[i + N * c++] = 1;
    }
  csub_reduced *rc = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, (int)nu, U, NULL, 0, CSUB_STRESS_CONDENSED, &rc));
  CHECK_OK(csub_dyn_create_reduced(ctx, rc, fe, &mo, &opt, &red));
  if (full && red) {
    CHECK(csub_dyn_n_coords(red) == nu);
    check_jacobian(red, "beam displacements (condensed)");
    compare_histories(full, red, "beam displacements (condensed)");
  }
  csub_dyn_free(&red);

  /* 3. The same basis in the modal coordinates of (Ā_lin, M̄) (csub_dyn_modal_filter):
   *    the same subspace, so the history equals the full model's as in 2. Then with the
   *    reduced frequencies above 10 Hz out of the error test: the spin-up is slow (the
   *    beam's first frequency is below 1 Hz), so the answer stays within 1 % of the
   *    peak, in fewer steps. */
  for (int pass = 0; pass < 2; pass++) {
    double f_cut = pass == 0 ? 0 : 10.0, f_max = 0;
    int n_stiff = -1;
    CHECK_OK(csub_dyn_create_reduced(ctx, rc, fe, &mo, &opt, &red));
    CHECK_OK(csub_dyn_modal_filter(red, f_cut, &n_stiff, &f_max));
    CHECK(csub_dyn_modal_filter(red, f_cut, NULL, NULL) == CSUB_EINVAL); /* already modal */
    printf("test_dyn_reduced: modal, f_cut = %g Hz: filtered = %d, f_max = %.4g Hz\n", f_cut,
           n_stiff, f_max);
    CHECK(f_max > 100);
    if (pass == 0) {
      CHECK(n_stiff == 0);
      if (full && red) compare_histories(full, red, "beam displacements (condensed, modal)");
    } else if (full && red) {
      CHECK(n_stiff > 0);
      enum { NS = 40 };
      double a[NS], bb[NS];
      int na = history(full, 2.0, a, NS), nb = history(red, 2.0, bb, NS);
      CHECK(na == NS && nb == NS);
      double peak = max_abs(a, na), dd = 0;
      for (int k = 0; k < na && k < nb; k++) dd = fmax(dd, fabs(a[k] - bb[k]));
      csub_dyn_stats s1, s2;
      csub_dyn_get_stats(full, &s1);
      csub_dyn_get_stats(red, &s2);
      printf("test_dyn_reduced: modal filter 10 Hz: max |full − filtered| = %.2e of the peak; "
             "steps %ld / %ld\n",
             dd / peak, s1.steps, s2.steps);
      CHECK(dd <= 1e-2 * peak);
      CHECK(s2.steps < s1.steps);
    }
    csub_dyn_free(&red);
  }
  /* the filter needs a mass on every coordinate: TIED stresses are massless */
  CHECK_OK(csub_dyn_create_reduced(ctx, rt, fe, &mo, &opt, &red));
  CHECK(csub_dyn_modal_filter(red, 0, NULL, NULL) == CSUB_EINPUT);
  csub_dyn_free(&red);
  CHECK(csub_dyn_modal_filter(full, 0, NULL, NULL) == CSUB_EINVAL);
  CHECK(red == NULL);
  /* bad input: a basis of another model */
  CHECK(csub_dyn_create_reduced(ctx, NULL, fe, &mo, &opt, &red) == CSUB_EINVAL && red == NULL);
  csub_reduced_free(&rt);
  csub_reduced_free(&rc);
  free(I);
  free(U);
  csub_dyn_free(&full);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_reduced");
}
