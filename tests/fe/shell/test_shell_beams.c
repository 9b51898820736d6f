/* SPDX-License-Identifier: GPL-3.0-or-later */
/* shell_mixed against beam and plate theory: in-plane and out-of-plane cantilevers,
 * thickness sweep (no shear locking), simply supported and clamped square plates. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shell_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct problem {
  tmesh m;
  int n;
  double *A, *x, *f;
  int *fixed;
} problem;

static int problem_grid(problem *p, int nx, int ny, double a, double b,
                        const csub_element_section *s)
{
  memset(p, 0, sizeof *p);
  int rc = tmesh_grid(&p->m, nx, ny, a, b);
  if (rc) return rc;
  p->n = tmesh_ndof(&p->m);
  p->A = malloc(sizeof(double) * p->n * p->n);
  p->x = calloc(p->n, sizeof(double));
  p->f = calloc(p->n, sizeof(double));
  p->fixed = calloc(p->n, sizeof(int));
  if (!p->A || !p->x || !p->f || !p->fixed) return CSUB_ENOMEM;
  return tmesh_assemble(&p->m, s, 0, NULL, p->A);
}

static void problem_free(problem *p)
{
  free(p->A);
  free(p->x);
  free(p->f);
  free(p->fixed);
  tmesh_free(&p->m);
}

static int node(int nx, int i, int j) { return j * (nx + 1) + i; }

/* Cantilever in its own plane (4x1 mesh, L/h = 4), tip shear P shared by the two tip
 * nodes. Timoshenko beam: delta = P L³/(3 E I) + P L/(kappa G A), kappa = 5/6. */
static void inplane_cantilever(void)
{
  const csub_element_section s = {.young = 1e7, .poisson = 0.25, .density = 1, .thickness = 0.01};
  const double L = 1.0, h = 0.25, P = 1.0;
  problem p;
  CHECK_OK(problem_grid(&p, 4, 1, L, h, &s));
  for (int a = 0; a < p.m.nn; a++) {
    p.fixed[6 * a + 2] = p.fixed[6 * a + 3] = p.fixed[6 * a + 4] = 1; /* out of plane */
    if (p.m.X[3 * a] == 0.0)
      for (int d = 0; d < 6; d++) p.fixed[6 * a + d] = 1;
  }
  p.f[6 * node(4, 4, 0) + 1] = p.f[6 * node(4, 4, 1) + 1] = 0.5 * P;
  CHECK_OK(dense_solve_constrained(p.n, p.A, p.f, p.fixed, p.x));
  const double I = s.thickness * h * h * h / 12.0, G = s.young / (2.0 * (1.0 + s.poisson));
  const double ref =
      P * L * L * L / (3.0 * s.young * I) + P * L / (5.0 / 6.0 * G * s.thickness * h);
  const double tip = 0.5 * (p.x[6 * node(4, 4, 0) + 1] + p.x[6 * node(4, 4, 1) + 1]);
  fprintf(stderr,
          "in-plane cantilever 4x1: tip %.6g, Timoshenko %.6g, ratio %.4f (bending only %.4f)\n",
          tip, ref, tip / ref, tip / (P * L * L * L / (3.0 * s.young * I)));
  CHECK_CLOSE(tip, ref, 0.03, 0.0);
  problem_free(&p);
}

/* Pure in-plane bending (nu = 0, end couple by opposite axial tip forces): the
 * Pian–Sumihara field contains the exact linear stress, so the 4x1 mesh must give
 * the beam-theory tip deflection M L²/(2 E I) to round-off (a Q4 displacement
 * element gives about 0.6 of it on this mesh: shear locking). */
static void inplane_pure_bending(double drill, double tol)
{
  const csub_element_section s = {
      .young = 1e7, .poisson = 0.0, .density = 1, .thickness = 0.01, .drill_factor = drill};
  const double L = 1.0, h = 0.25, F = 1.0;
  problem p;
  CHECK_OK(problem_grid(&p, 4, 1, L, h, &s));
  for (int a = 0; a < p.m.nn; a++) {
    p.fixed[6 * a + 2] = p.fixed[6 * a + 3] = p.fixed[6 * a + 4] = 1;
    if (p.m.X[3 * a] == 0.0)
      for (int d = 0; d < 6; d++) p.fixed[6 * a + d] = 1;
  }
  p.f[6 * node(4, 4, 0)] = F; /* bottom fibre pulled, top pushed: M = F h about +z */
  p.f[6 * node(4, 4, 1)] = -F;
  CHECK_OK(dense_solve_constrained(p.n, p.A, p.f, p.fixed, p.x));
  const double I = s.thickness * h * h * h / 12.0, M = F * h;
  const double tip = 0.5 * (p.x[6 * node(4, 4, 0) + 1] + p.x[6 * node(4, 4, 1) + 1]);
  fprintf(stderr, "in-plane pure bending 4x1 (drill %g): tip %.8g, beam %.8g\n", drill, tip,
          M * L * L / (2.0 * s.young * I));
  CHECK_CLOSE(tip, M * L * L / (2.0 * s.young * I), tol, 0.0);
  problem_free(&p);
}

/* Out-of-plane cantilever strip (nx x 1, nu = 0): tip w = P L³/(3 E I), I = b t³/12.
 * Returns the ratio to beam theory. */
static double strip_ratio(int nx, double t)
{
  const csub_element_section s = {.young = 2e11, .poisson = 0.0, .density = 1, .thickness = t};
  const double L = 1.0, b = 0.1, P = 1.0;
  problem p;
  if (problem_grid(&p, nx, 1, L, b, &s)) return NAN;
  for (int a = 0; a < p.m.nn; a++) {
    p.fixed[6 * a] = p.fixed[6 * a + 1] = p.fixed[6 * a + 5] = 1; /* membrane at rest */
    if (p.m.X[3 * a] == 0.0)
      for (int d = 0; d < 6; d++) p.fixed[6 * a + d] = 1;
  }
  p.f[6 * node(nx, nx, 0) + 2] = p.f[6 * node(nx, nx, 1) + 2] = 0.5 * P;
  double r = NAN;
  if (!dense_solve_constrained(p.n, p.A, p.f, p.fixed, p.x)) {
    const double tip = 0.5 * (p.x[6 * node(nx, nx, 0) + 2] + p.x[6 * node(nx, nx, 1) + 2]);
    r = tip / (P * L * L * L / (3.0 * s.young * b * t * t * t / 12.0));
  }
  problem_free(&p);
  return r;
}

/* Navier series for the centre deflection of a simply supported square plate under
 * uniform q: w = 16 q a⁴/(pi⁶ D) Σ_{m,n odd} (-1)^((m+n)/2-1) / (m n (m²+n²)²). */
static double navier_coefficient(void)
{
  double s = 0.0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) {
      const double sg = (((m + n) / 2 - 1) % 2) ? -1.0 : 1.0;
      s += sg / (m * n * pow((double)(m * m + n * n), 2));
    }
  return 16.0 * s / pow(M_PI, 6);
}

/* Square plate a x a on an N x N mesh, uniform q (consistent bilinear nodal loads).
 * clamped = 0: hard simple support (w = 0 and the rotation about the edge normal,
 * i.e. the tangential slope, = 0); clamped = 1: w and both rotations fixed.
 * Returns the centre deflection divided by q a⁴/D. */
static double square_plate(int N, int clamped)
{
  const csub_element_section s = {.young = 1e7, .poisson = 0.3, .density = 1, .thickness = 0.01};
  const double a = 1.0, q = 1.0, hx = a / N;
  problem p;
  if (problem_grid(&p, N, N, a, a, &s)) return NAN;
  for (int j = 0; j <= N; j++)
    for (int i = 0; i <= N; i++) {
      const int d = 6 * node(N, i, j);
      p.fixed[d] = p.fixed[d + 1] = p.fixed[d + 5] = 1;
      const int ex = i == 0 || i == N, ey = j == 0 || j == N;
      if (ex || ey) p.fixed[d + 2] = 1;
      if (ex || (ey && clamped)) p.fixed[d + 3] = 1; /* rx = w,y: tangential on x = const */
      if (ey || (ex && clamped)) p.fixed[d + 4] = 1; /* ry = -w,x: tangential on y = const */
      p.f[d + 2] = q * hx * hx * (ex ? 0.5 : 1.0) * (ey ? 0.5 : 1.0);
    }
  double r = NAN;
  if (!dense_solve_constrained(p.n, p.A, p.f, p.fixed, p.x)) {
    const double D = s.young * pow(s.thickness, 3) / (12.0 * (1.0 - s.poisson * s.poisson));
    r = p.x[6 * node(N, N / 2, N / 2) + 2] / (q * pow(a, 4) / D);
  }
  problem_free(&p);
  return r;
}

int main(void)
{
  inplane_cantilever();
  /* exact without drilling stiffness; the default penalty (1e-3 G t) stiffens by ~1e-4:
   * the bilinear v cannot follow v = kappa x²/2, so rz - ½(v,x - u,y) is not zero */
  inplane_pure_bending(1e-9, 1e-8);
  inplane_pure_bending(0.0, 5e-4);

  const double r8 = strip_ratio(8, 0.01);
  fprintf(stderr, "cantilever strip 8x1: w_tip / (P L^3/3EI) = %.5f\n", r8);
  CHECK_CLOSE(r8, 1.0, 0.02, 0.0);

  /* Kirchhoff element: no shear locking down to t/L = 1e-4 */
  for (double t = 1e-1; t > 0.5e-4; t *= 0.1) {
    const double r = strip_ratio(8, t);
    fprintf(stderr, "t/L = %.0e: ratio %.5f\n", t, r);
    CHECK_CLOSE(r, 1.0, 0.02, 0.0);
  }

  const double wn = navier_coefficient();
  const double ws = square_plate(8, 0);
  fprintf(stderr, "SS square plate 8x8: w_c D/(q a^4) = %.6f, Navier %.6f, ratio %.4f\n", ws, wn,
          ws / wn);
  CHECK_CLOSE(wn, 0.00406, 0.002, 0.0); /* the series itself (Timoshenko's table value) */
  CHECK_CLOSE(ws, wn, 0.02, 0.0);
  /* clamped: DKQ converges from above at O(h^2) (4x4: +15 %, 8x8: +4.5 %), so check
   * the 8x8 value loosely and its Richardson extrapolation from 4x4 and 8x8 tightly */
  const double wc4 = square_plate(4, 1), wc8 = square_plate(8, 1);
  const double wce = wc8 + (wc8 - wc4) / 3.0;
  fprintf(stderr,
          "clamped square plate: 4x4 %.6f, 8x8 %.6f, extrapolated %.6f, Timoshenko 0.00126\n", wc4,
          wc8, wce);
  CHECK(wc4 > wc8 && wc8 > 0.00126);
  CHECK_CLOSE(wc8, 0.00126, 0.06, 0.0);
  CHECK_CLOSE(wce, 0.00126, 0.015, 0.0);
  return csub_test_summary("test_shell_beams");
}
