/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tiny dense assembly and LAPACK helpers for the beam_mixed tests (not the real assembly). */
#include "beam_testutil.h"

#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

int bt_line(bt_model *m, const double P0[3], const double P1[3], int n_elem,
            const csub_element_section *sec)
{
  memset(m, 0, sizeof *m);
  m->n_elem = n_elem;
  m->n_nodes = n_elem + 1;
  m->ndof = 6 * m->n_nodes + n_elem;
  for (int i = 0; i <= n_elem; i++)
    for (int k = 0; k < 3; k++) m->X[3 * i + k] = P0[k] + (P1[k] - P0[k]) * i / n_elem;
  m->sec = *sec;
  return 0;
}

int bt_dof(const bt_model *m, int e, int i)
{
  if (i == CSUB_BEAM_N_INDEX) return 6 * m->n_nodes + e;
  return 6 * (e + i / 6) + i % 6;
}

static void scatter(const bt_model *m, int e, const double *Ke, double *K)
{
  const int n = m->ndof, ne = CSUB_BEAM_NE;
  for (int j = 0; j < ne; j++)
    for (int i = 0; i < ne; i++) K[bt_dof(m, e, i) + (size_t)n * bt_dof(m, e, j)] += Ke[i + ne * j];
}

int bt_assemble_linear(bt_model *m, double *K)
{
  double Ke[CSUB_BEAM_NE * CSUB_BEAM_NE];
  memset(K, 0, sizeof(double) * (size_t)m->ndof * m->ndof);
  for (int e = 0; e < m->n_elem; e++) {
    int rc = csub_element_beam_mixed.linear(m->X + 3 * e, &m->sec, Ke, m->work);
    if (rc) return rc;
    scatter(m, e, Ke, K);
  }
  return 0;
}

int bt_assemble_cubic(bt_model *m, const double *z, double *A1, double *f3)
{
  double Ke[CSUB_BEAM_NE * CSUB_BEAM_NE], ze[CSUB_BEAM_NE], fe[CSUB_BEAM_NE];
  memset(A1, 0, sizeof(double) * (size_t)m->ndof * m->ndof);
  if (f3) memset(f3, 0, sizeof(double) * (size_t)m->ndof);
  for (int e = 0; e < m->n_elem; e++) {
    for (int i = 0; i < CSUB_BEAM_NE; i++) ze[i] = z[bt_dof(m, e, i)];
    int rc = csub_element_beam_mixed.cubic(m->X + 3 * e, &m->sec, ze, Ke, fe, m->work);
    if (rc) return rc;
    scatter(m, e, Ke, A1);
    if (f3)
      for (int i = 0; i < CSUB_BEAM_NE; i++) f3[bt_dof(m, e, i)] += fe[i];
  }
  return 0;
}

int bt_assemble_mass(bt_model *m, int lumped, double *M)
{
  double Me[CSUB_BEAM_NE * CSUB_BEAM_NE];
  memset(M, 0, sizeof(double) * (size_t)m->ndof * m->ndof);
  for (int e = 0; e < m->n_elem; e++) {
    int rc = csub_element_beam_mixed.mass(m->X + 3 * e, &m->sec, lumped, Me, m->work);
    if (rc) return rc;
    scatter(m, e, Me, M);
  }
  return 0;
}

void bt_extract(const double *A, int n, const int *idx, int n_idx, double *B)
{
  for (int j = 0; j < n_idx; j++)
    for (int i = 0; i < n_idx; i++) B[i + (size_t)n_idx * j] = A[idx[i] + (size_t)n * idx[j]];
}

int bt_free_list(const int *fixed, int n, int *idx)
{
  int k = 0;
  for (int i = 0; i < n; i++)
    if (!fixed[i]) idx[k++] = i;
  return k;
}

int bt_solve(double *A, double *b, int n)
{
  lapack_int *piv = malloc(sizeof(lapack_int) * (size_t)n);
  if (!piv) return -1;
  int info = (int)LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, A, n, piv, b, n);
  free(piv);
  return info;
}

int bt_condense(const double *A, int n, const int *is_stress, double *S, int *keep)
{
  int nk = 0, ns = 0;
  int *sidx = malloc(sizeof(int) * (size_t)n);
  if (!sidx) return -1;
  for (int i = 0; i < n; i++) {
    if (is_stress[i])
      sidx[ns++] = i;
    else
      keep[nk++] = i;
  }
  double *Ass = malloc(sizeof(double) * ((size_t)ns * ns + (size_t)ns * nk + 1));
  lapack_int *piv = malloc(sizeof(lapack_int) * ((size_t)ns + 1));
  if (!Ass || !piv) {
    free(sidx);
    free(Ass);
    free(piv);
    return -1;
  }
  double *Asu = Ass + (size_t)ns * ns;
  for (int j = 0; j < ns; j++)
    for (int i = 0; i < ns; i++) Ass[i + (size_t)ns * j] = A[sidx[i] + (size_t)n * sidx[j]];
  for (int j = 0; j < nk; j++)
    for (int i = 0; i < ns; i++) Asu[i + (size_t)ns * j] = A[sidx[i] + (size_t)n * keep[j]];
  int info = ns ? (int)LAPACKE_dgesv(LAPACK_COL_MAJOR, ns, nk, Ass, ns, piv, Asu, ns) : 0;
  if (info == 0) {
    /* S = A_kk − A_ks A_ss⁻¹ A_sk (Asu now holds A_ss⁻¹ A_sk). */
    for (int j = 0; j < nk; j++)
      for (int i = 0; i < nk; i++) {
        double s = A[keep[i] + (size_t)n * keep[j]];
        for (int k = 0; k < ns; k++)
          s -= A[keep[i] + (size_t)n * sidx[k]] * Asu[k + (size_t)ns * j];
        S[i + (size_t)nk * j] = s;
      }
  }
  free(sidx);
  free(Ass);
  free(piv);
  return info == 0 ? nk : -1;
}

int bt_sygv(double *A, double *B, int n, double *w, int want_vectors)
{
  return (int)LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, want_vectors ? 'V' : 'N', 'U', n, A, n, B, n, w);
}

int bt_syev(double *A, int n, double *w)
{
  return (int)LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', n, A, n, w);
}

csub_element_section bt_rect_section(double E, double nu, double rho, double b, double h)
{
  csub_element_section s;
  memset(&s, 0, sizeof s);
  s.young = E;
  s.poisson = nu;
  s.density = rho;
  s.area = b * h;
  s.iy = b * h * h * h / 12.0; /* about local y: bending in x-z, depth h along z */
  s.iz = h * b * b * b / 12.0; /* about local z: bending in x-y, depth b along y */
  /* Saint-Venant constant of a rectangle, a = max, c = min (Roark, series to 1st term). */
  const double a = b > h ? b : h, c = b > h ? h : b;
  s.torsion_j =
      a * c * c * c * (1.0 / 3.0 - 0.21 * (c / a) * (1.0 - c * c * c * c / (12.0 * a * a * a * a)));
  s.orientation[0] = 0.0;
  s.orientation[1] = 1.0;
  s.orientation[2] = 0.0;
  return s;
}
