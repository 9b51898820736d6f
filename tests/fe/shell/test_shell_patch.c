/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Patch tests on the distorted 5-element patch (MacNeal & Harder 1985): membrane and bending. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shell_testutil.h"
#include "testlib.h"

static const csub_element_section sec = {
    .young = 1e6, .poisson = 0.25, .density = 1.0, .thickness = 0.001, .drill_factor = 0.0};

static void element_X(const tmesh *m, int e, double *Xe, int *map)
{
  for (int a = 0; a < 4; a++) {
    for (int d = 0; d < 3; d++) Xe[3 * a + d] = m->X[3 * m->conn[4 * e + a] + d];
    for (int d = 0; d < 6; d++) map[6 * a + d] = 6 * m->conn[4 * e + a] + d;
  }
  for (int k = 0; k < 5; k++) map[24 + k] = 6 * m->nn + 5 * e + k;
}

/* invariants of a symmetric 2x2 tensor [[a, c], [c, b]]: trace and determinant */
static void check_tensor(const double *got, double a, double b, double c, double scale)
{
  CHECK_CLOSE(got[0] + got[1], a + b, 1e-9, 1e-9 * scale);
  CHECK_CLOSE(got[0] * got[1] - got[2] * got[2], a * b - c * c, 1e-8, 1e-9 * scale * scale);
}

/* exact linear field u = 1e-3 (x + 0.5 y), v = 1e-3 (0.2 x + y), rz = ½(v,x - u,y) */
static void membrane_patch(void)
{
  tmesh m;
  CHECK_OK(tmesh_patch5(&m));
  const int n = tmesh_ndof(&m);
  double *A = malloc(sizeof(double) * n * n), *x = calloc(n, sizeof(double));
  double *f = calloc(n, sizeof(double));
  int *fixed = calloc(n, sizeof(int));
  CHECK_OK(tmesh_assemble(&m, &sec, 0, NULL, A));
  const double ex = 1e-3, ey = 1e-3, gxy = 0.7e-3, om = 0.5 * (0.2e-3 - 0.5e-3);
  for (int a = 0; a < m.nn; a++) {
    const double X = m.X[3 * a], Y = m.X[3 * a + 1];
    const double u[6] = {1e-3 * (X + 0.5 * Y), 1e-3 * (0.2 * X + Y), 0, 0, 0, om};
    if (a < 4) {
      for (int d = 0; d < 6; d++) {
        fixed[6 * a + d] = 1;
        x[6 * a + d] = u[d];
      }
    } /* interior nodes and all stress unknowns are free */
  }
  CHECK_OK(dense_solve_constrained(n, A, f, fixed, x));
  for (int a = 4; a < m.nn; a++) {
    const double X = m.X[3 * a], Y = m.X[3 * a + 1];
    CHECK_CLOSE(x[6 * a], 1e-3 * (X + 0.5 * Y), 1e-10, 1e-15);
    CHECK_CLOSE(x[6 * a + 1], 1e-3 * (0.2 * X + Y), 1e-10, 1e-15);
    CHECK_CLOSE(x[6 * a + 2], 0.0, 0.0, 1e-15);
    CHECK_CLOSE(x[6 * a + 5], om, 1e-9, 1e-15);
  }
  /* plane stress resultants N = C_m e */
  const double c = sec.young * sec.thickness / (1.0 - sec.poisson * sec.poisson);
  const double Nxx = c * (ex + sec.poisson * ey), Nyy = c * (ey + sec.poisson * ex);
  const double Nxy = c * 0.5 * (1.0 - sec.poisson) * gxy;
  for (int e = 0; e < m.ne; e++) {
    double Xe[12], ze[29], out[6], work[128];
    int map[29];
    element_X(&m, e, Xe, map);
    for (int i = 0; i < 29; i++) ze[i] = x[map[i]];
    CHECK_OK(csub_element_shell_mixed.output(Xe, &sec, ze, out, work));
    check_tensor(out, Nxx, Nyy, Nxy, Nxx);
    /* the linear stress modes are not excited by a constant stress state */
    CHECK(fabs(ze[27]) < 1e-9 * Nxx && fabs(ze[28]) < 1e-9 * Nxx);
    CHECK(fabs(out[3]) + fabs(out[4]) + fabs(out[5]) < 1e-15);
  }
  free(A);
  free(x);
  free(f);
  free(fixed);
  tmesh_free(&m);
}

/* exact quadratic w = 1e-3 (x² + x y + 2 y²)/2, rx = w,y, ry = -w,x: constant curvature */
static void bending_patch(void)
{
  tmesh m;
  CHECK_OK(tmesh_patch5(&m));
  const int n = tmesh_ndof(&m);
  double *A = malloc(sizeof(double) * n * n), *x = calloc(n, sizeof(double));
  double *f = calloc(n, sizeof(double));
  int *fixed = calloc(n, sizeof(int));
  CHECK_OK(tmesh_assemble(&m, &sec, 0, NULL, A));
  for (int a = 0; a < m.nn; a++) {
    const double X = m.X[3 * a], Y = m.X[3 * a + 1];
    const double w = 0.5e-3 * (X * X + X * Y + 2 * Y * Y);
    const double wx = 1e-3 * (X + 0.5 * Y), wy = 1e-3 * (0.5 * X + 2 * Y);
    fixed[6 * a] = fixed[6 * a + 1] = fixed[6 * a + 5] = 1; /* membrane stays at rest */
    if (a < 4) {
      fixed[6 * a + 2] = fixed[6 * a + 3] = fixed[6 * a + 4] = 1;
      x[6 * a + 2] = w;
      x[6 * a + 3] = wy;
      x[6 * a + 4] = -wx;
    }
  }
  CHECK_OK(dense_solve_constrained(n, A, f, fixed, x));
  for (int a = 4; a < m.nn; a++) {
    const double X = m.X[3 * a], Y = m.X[3 * a + 1];
    CHECK_CLOSE(x[6 * a + 2], 0.5e-3 * (X * X + X * Y + 2 * Y * Y), 1e-9, 1e-16);
    CHECK_CLOSE(x[6 * a + 3], 1e-3 * (0.5 * X + 2 * Y), 1e-9, 1e-16);
    CHECK_CLOSE(x[6 * a + 4], -1e-3 * (X + 0.5 * Y), 1e-9, 1e-16);
  }
  /* M = D kappa, kappa = (-w,xx, -w,yy, -2 w,xy) = -1e-3 (1, 2, 1) */
  const double D = sec.young * pow(sec.thickness, 3) / (12.0 * (1.0 - sec.poisson * sec.poisson));
  const double Mxx = -1e-3 * D * (1.0 + 2.0 * sec.poisson), Myy = -1e-3 * D * (2.0 + sec.poisson);
  const double Mxy = -1e-3 * D * 0.5 * (1.0 - sec.poisson);
  for (int e = 0; e < m.ne; e++) {
    double Xe[12], ze[29], out[6], work[128];
    int map[29];
    element_X(&m, e, Xe, map);
    for (int i = 0; i < 29; i++) ze[i] = x[map[i]];
    CHECK_OK(csub_element_shell_mixed.output(Xe, &sec, ze, out, work));
    check_tensor(out + 3, Mxx, Myy, Mxy, fabs(Myy));
    fprintf(stderr, "bending patch element %d: M = %.6g %.6g %.6g (exact invariants tr %.6g)\n", e,
            out[3], out[4], out[5], Mxx + Myy);
  }
  free(A);
  free(x);
  free(f);
  free(fixed);
  tmesh_free(&m);
}

int main(void)
{
  membrane_patch();
  bending_patch();
  return csub_test_summary("test_shell_patch");
}
