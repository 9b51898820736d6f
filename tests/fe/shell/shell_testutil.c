/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tiny dense assembly and LAPACK solves for the shell element tests. */
#include "shell_testutil.h"

#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

int tmesh_ndof(const tmesh *m) { return 6 * m->nn + 5 * m->ne; }

int tmesh_grid(tmesh *m, int nx, int ny, csub_real a, csub_real b)
{
  m->nn = (nx + 1) * (ny + 1);
  m->ne = nx * ny;
  m->X = calloc((size_t)m->nn * 3, sizeof(csub_real));
  m->conn = calloc((size_t)m->ne * 4, sizeof(int));
  if (!m->X || !m->conn) return CSUB_ENOMEM;
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++) {
      int n = j * (nx + 1) + i;
      m->X[3 * n] = a * i / nx;
      m->X[3 * n + 1] = b * j / ny;
    }
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      int e = j * nx + i, n0 = j * (nx + 1) + i;
      m->conn[4 * e] = n0;
      m->conn[4 * e + 1] = n0 + 1;
      m->conn[4 * e + 2] = n0 + nx + 2;
      m->conn[4 * e + 3] = n0 + nx + 1;
    }
  return CSUB_OK;
}

int tmesh_patch5(tmesh *m)
{
  static const csub_real xy[8][2] = {{0.0, 0.0},   {0.24, 0.0},  {0.24, 0.12}, {0.0, 0.12},
                                     {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  static const int cn[5][4] = {
      {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  m->nn = 8;
  m->ne = 5;
  m->X = calloc(24, sizeof(csub_real));
  m->conn = calloc(20, sizeof(int));
  if (!m->X || !m->conn) return CSUB_ENOMEM;
  for (int n = 0; n < 8; n++) {
    m->X[3 * n] = xy[n][0];
    m->X[3 * n + 1] = xy[n][1];
  }
  memcpy(m->conn, cn, sizeof cn);
  return CSUB_OK;
}

void tmesh_free(tmesh *m)
{
  free(m->X);
  free(m->conn);
  m->X = NULL;
  m->conn = NULL;
}

static void element_map(const tmesh *m, int e, int map[29])
{
  for (int a = 0; a < 4; a++)
    for (int d = 0; d < 6; d++) map[6 * a + d] = 6 * m->conn[4 * e + a] + d;
  for (int k = 0; k < 5; k++) map[24 + k] = 6 * m->nn + 5 * e + k;
}

int tmesh_assemble(const tmesh *m, const csub_element_section *sec, int which, const csub_real *z,
                   csub_real *A)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  const int n = tmesh_ndof(m);
  csub_real Xe[12], Ae[29 * 29], ze[29], work[128];
  int map[29];
  memset(A, 0, sizeof(csub_real) * (size_t)n * n);
  for (int e = 0; e < m->ne; e++) {
    for (int a = 0; a < 4; a++)
      for (int d = 0; d < 3; d++) Xe[3 * a + d] = m->X[3 * m->conn[4 * e + a] + d];
    element_map(m, e, map);
    int rc;
    if (which == 2) {
      rc = k->mass(Xe, sec, 0, Ae, work);
    } else if (z) {
      for (int i = 0; i < 29; i++) ze[i] = z[map[i]];
      rc = k->cubic(Xe, sec, ze, Ae, NULL, work);
    } else {
      rc = k->linear(Xe, sec, Ae, work);
    }
    if (rc) return rc;
    for (int c = 0; c < 29; c++)
      for (int r = 0; r < 29; r++) A[map[r] + (size_t)map[c] * n] += Ae[r + 29 * c];
  }
  return CSUB_OK;
}

int dense_solve_constrained(int n, const csub_real *A, const csub_real *f, const int *fixed,
                            csub_real *x)
{
  int nf = 0;
  int *idx = malloc(sizeof(int) * (size_t)n);
  if (!idx) return CSUB_ENOMEM;
  for (int i = 0; i < n; i++)
    if (!fixed[i]) idx[nf++] = i;
  csub_real *K = malloc(sizeof(csub_real) * (size_t)nf * nf + 1);
  csub_real *b = malloc(sizeof(csub_real) * (size_t)nf + 1);
  lapack_int *piv = malloc(sizeof(lapack_int) * (size_t)nf + 1);
  int rc = CSUB_ENOMEM;
  if (!K || !b || !piv) goto done;
  for (int r = 0; r < nf; r++) {
    csub_real s = f[idx[r]];
    for (int c = 0; c < n; c++)
      if (fixed[c]) s -= A[idx[r] + (size_t)c * n] * x[c];
    b[r] = s;
    for (int c = 0; c < nf; c++) K[r + (size_t)c * nf] = A[idx[r] + (size_t)idx[c] * n];
  }
  rc = LAPACKE_dgesv(LAPACK_COL_MAJOR, nf, 1, K, nf, piv, b, nf) ? CSUB_ESINGULAR : CSUB_OK;
  if (!rc)
    for (int r = 0; r < nf; r++) x[idx[r]] = b[r];
done:
  free(idx);
  free(K);
  free(b);
  free(piv);
  return rc;
}

int schur_eigen(int n, int nu, const csub_real *A, csub_real *eig)
{
  const int ns = n - nu;
  csub_real *K = malloc(sizeof(csub_real) * (size_t)nu * nu);
  csub_real *S = malloc(sizeof(csub_real) * (size_t)ns * ns + 1);
  csub_real *B = malloc(sizeof(csub_real) * (size_t)ns * nu + 1);
  lapack_int *piv = malloc(sizeof(lapack_int) * (size_t)ns + 1);
  int rc = CSUB_ENOMEM;
  if (!K || !S || !B || !piv) goto done;
  for (int c = 0; c < nu; c++)
    for (int r = 0; r < nu; r++) K[r + (size_t)c * nu] = A[r + (size_t)c * n];
  for (int c = 0; c < ns; c++)
    for (int r = 0; r < ns; r++) S[r + (size_t)c * ns] = A[nu + r + (size_t)(nu + c) * n];
  for (int c = 0; c < nu; c++)
    for (int r = 0; r < ns; r++) B[r + (size_t)c * ns] = A[nu + r + (size_t)c * n];
  rc = CSUB_ESINGULAR;
  if (ns > 0 && LAPACKE_dgesv(LAPACK_COL_MAJOR, ns, nu, S, ns, piv, B, ns)) goto done;
  /* K -= A_us (A_ss^-1 A_su) */
  for (int c = 0; c < nu; c++)
    for (int r = 0; r < nu; r++) {
      csub_real s = 0.0;
      for (int k = 0; k < ns; k++) s += A[r + (size_t)(nu + k) * n] * B[k + (size_t)c * ns];
      K[r + (size_t)c * nu] -= s;
    }
  rc = LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', nu, K, nu, eig) ? CSUB_ESOLVER : CSUB_OK;
done:
  free(K);
  free(S);
  free(B);
  free(piv);
  return rc;
}
