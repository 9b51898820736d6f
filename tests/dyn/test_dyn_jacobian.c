/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The iteration matrix dF/dy + c_j dF/dy' against central differences of the residual,
 * for a beam and a shell tube on a frame turning about a skew axis with Ω, Ω̇ ≠ 0,
 * undamped and with Rayleigh damping (α M + Kelvin–Voigt β K_lin), full and reduced. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "dyn_fixtures.h"
#include "testlib.h"

static int law(void *user, double t, double out[3])
{
  (void)user; /* ψ = 0.3 t² + 0.5 sin 2t */
  out[0] = 0.3 * t * t + 0.5 * sin(2 * t);
  out[1] = 0.6 * t + cos(2 * t);
  out[2] = 0.6 - 2 * sin(2 * t);
  return 0;
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

static void check_model(csub_context *ctx, csub_fe_model *fe, const char *name, double uscale,
                        double sscale, double alpha, double beta, const csub_reduced *red)
{
  csub_dyn_frame_motion mo = {{0.3, -0.4, 0.866}, {0, 0, 0}, law, NULL};
  csub_dyn *d = NULL;
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.damping_alpha = alpha;
  opt.damping_beta = beta;
  if (red)
    CHECK_OK(csub_dyn_create_reduced(ctx, red, fe, &mo, &opt, &d));
  else
    CHECK_OK(csub_dyn_create(ctx, fe, &mo, &opt, &d));
  if (d == NULL) return;
  csub_index n = csub_dyn_n_coords(d), ny = csub_dyn_n_state(d);
  CHECK(ny == 2 * n + 1 + (alpha > 0 || beta > 0)); /* + the dissipated energy */
  csub_index nw = 2 * n; /* w_hub and D: their couplings are left out (dyn.h) */
  double *y = malloc(ny * sizeof *y), *yp = malloc(ny * sizeof *yp);
  double *Fp = malloc(ny * sizeof *Fp), *Fm = malloc(ny * sizeof *Fm);
  double *Jd = calloc((size_t)ny * ny, sizeof *Jd);
  unsigned seed = 12345;
  unsigned char *is_stress = calloc(ny, 1);
  for (csub_index i = 0; i < ny; i++) {
    y[i] = uscale * urand(&seed);
    yp[i] = uscale * 10 * urand(&seed);
  }
  /* stress unknowns get their own (force-like) scale */
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 8; k++) {
      csub_index s = csub_fe_stress_index(fe, e, k);
      if (s >= 0 && s < n && red == NULL) {
        y[s] = sscale * urand(&seed);
        is_stress[s] = 1;
      }
    }
  const double t = 0.7, cj = 37.0;
  const csub_sparse *J = NULL;
  CHECK_OK(csub_dyn_jacobian(d, t, y, yp, cj, &J));
  csub_sparse_to_dense(J, Jd, ny);
  double worst = 0;
  for (csub_index j = 0; j < nw; j++) {
    /* F is linear in v and y' (any step is exact but for rounding): a large step there */
    double h = j >= n ? 1e-2 : 1e-4 * (is_stress[j] ? sscale : uscale);
    double col[4096];
    double *fd = ny <= 4096 ? col : NULL;
    if (!fd) break;
    double y0 = y[j], p0 = yp[j];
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
    for (csub_index i = 0; i < nw; i++) cmax = fmax(cmax, fabs(fd[i]));
    for (csub_index i = 0; i < nw; i++) {
      double e = fabs(fd[i] - Jd[i + ny * j]);
      if (e / cmax > 1e-6 && getenv("DYN_DEBUG"))
        printf("  row %lld col %lld: fd %.6e J %.6e\n", (long long)i, (long long)j, fd[i],
               Jd[i + ny * j]);
      err = fmax(err, e);
    }
    worst = fmax(worst, err / cmax);
  }
  for (csub_index i = nw; i < ny; i++) CHECK_CLOSE(Jd[i + ny * i], cj, 1e-15, 0);
  printf("test_dyn_jacobian: %s: n = %lld, nnz(J) = %lld, max column-relative error = %.3e\n", name,
         (long long)n, (long long)J->nnz, worst);
  CHECK(worst < 1e-6);
  free(y);
  free(yp);
  free(Fp);
  free(Fm);
  free(Jd);
  free(is_stress);
  csub_dyn_free(&d);
  CHECK(d == NULL);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  beam_data b = {10, 2.8e7, 1e7, 1.4e4, 1.2, 70e9, 0.3, 1};
  csub_index tip;
  const double o[3] = {0.5, -0.2, 0.1};
  csub_fe_model *beam = fixture_beam(ctx, &b, 4, o, NULL, 3.0, &tip);
  CHECK(beam != NULL);
  if (beam) check_model(ctx, beam, "beam", 1e-2, 1e3, 0, 0, NULL);
  if (beam) check_model(ctx, beam, "beam damped", 1e-2, 1e3, 0.7, 2e-3, NULL);
  if (beam) { /* reduced kind, Ψ = identity on the displacements (CONDENSED), damped */
    csub_index N = csub_fe_n_unknowns(beam), nu = 0;
    double *U = calloc((size_t)N * N, sizeof *U);
    for (csub_index p = 0; p < csub_fe_n_points(beam); p++)
      for (int dd = 0; dd < 6; dd++) {
        csub_index i = csub_fe_dof_index(beam, p, dd);
        if (i >= 0) U[i + N * nu++] = 1;
      }
    csub_reduced *rc = NULL;
    CHECK_OK(csub_reduced_create(ctx, beam, (int)nu, U, NULL, 0, CSUB_STRESS_CONDENSED, &rc));
    if (rc) check_model(ctx, beam, "beam reduced damped", 1e-2, 1e3, 0.7, 2e-3, rc);
    csub_reduced_free(&rc);
    free(U);
  }
  csub_fe_model_free(&beam);
  csub_mesh *mesh = NULL;
  csub_fe_model *tube = fixture_tube(ctx, 6, 3, 2.0, &mesh, &tip);
  CHECK(tube != NULL);
  if (tube) check_model(ctx, tube, "tube", 1e-4, 1e3, 0, 0, NULL);
  if (tube) check_model(ctx, tube, "tube damped", 1e-4, 1e3, 0.3, 1e-4, NULL);
  csub_fe_model_free(&tube);
  csub_mesh_free(&mesh);
  csub_dyn_free(NULL);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_jacobian");
}
