/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Natural modes A_lin x = ω² M x by ARPACK shift-invert (mode 3, M semi-definite:
 * the stress unknowns of the mixed form are massless). */
#include <arpack/arpack.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fe/lu.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int csub_fe_modes(csub_fe_model *m, int n_modes, csub_real shift_hz, csub_real *freq_hz,
                  csub_real *shapes)
{
  if (!m || !freq_hz) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  const int n = (int)m->n;
  if (n_modes < 1 || 2 * n_modes + 1 >= n)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: %d modes requested of %d unknowns", n_modes, n);
  const csub_real sigma = (shift_hz < 0 ? -1 : 1) * pow(2 * M_PI * shift_hz, 2);
  int ncv = 2 * n_modes + 1 > 24 ? 2 * n_modes + 1 : 24;
  if (ncv > n) ncv = n;
  const int lworkl = ncv * (ncv + 8);
  int rc = CSUB_OK;
  fe_lu *lu = NULL;
  csub_real *Ks = malloc((size_t)m->nnz * sizeof *Ks);
  csub_real *resid = malloc((size_t)n * sizeof *resid);
  csub_real *v = malloc((size_t)n * ncv * sizeof *v);
  csub_real *workd = malloc(3 * (size_t)n * sizeof *workd);
  csub_real *workl = malloc((size_t)lworkl * sizeof *workl);
  csub_real *d = malloc((size_t)ncv * sizeof *d);
  csub_real *zv = malloc((size_t)n * ncv * sizeof *zv);
  int *select = calloc((size_t)ncv, sizeof *select);
  int *order = malloc((size_t)n_modes * sizeof *order);
  if (!Ks || !resid || !v || !workd || !workl || !d || !zv || !select || !order) {
    rc = CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: modes workspace");
    goto done;
  }
  for (csub_index k = 0; k < m->nnz; k++) Ks[k] = m->Alin[k] - sigma * m->M[k];
  if ((rc = fe_lu_create(m, &lu)) || (rc = fe_lu_factor(lu, Ks))) goto done;

  int ido = 0, info = 0, iparam[11] = {0}, ipntr[11] = {0};
  iparam[0] = 1;     /* exact shifts */
  iparam[2] = 1000;  /* max Arnoldi restarts */
  iparam[6] = 3;     /* shift-invert, B = M */
  for (;;) {
    dsaupd_c(&ido, "G", n, "LM", n_modes, 0.0, resid, ncv, v, n, iparam, ipntr, workd, workl,
             lworkl, &info);
    csub_real *x = &workd[ipntr[0] - 1], *y = &workd[ipntr[1] - 1];
    if (ido == -1) { /* y = (K - σM)⁻¹ M x */
      fe_matvec(m, m->M, x, y);
      if ((rc = fe_lu_solve(lu, y, 1))) goto done;
    } else if (ido == 1) { /* M x is given at ipntr[2] */
      memcpy(y, &workd[ipntr[2] - 1], (size_t)n * sizeof *y);
      if ((rc = fe_lu_solve(lu, y, 1))) goto done;
    } else if (ido == 2) {
      fe_matvec(m, m->M, x, y);
    } else {
      break;
    }
  }
  if (info < 0 || info == 1 || info == 3) {
    rc = CSUB_ERROR(m->ctx, CSUB_ECONV, "fe: ARPACK dsaupd info = %d (converged %d of %d)",
                    info, iparam[4], n_modes);
    goto done;
  }
  dseupd_c(1, "A", select, d, zv, n, sigma, "G", n, "LM", n_modes, 0.0, resid, ncv, v, n, iparam,
           ipntr, workd, workl, lworkl, &info);
  if (info != 0 || iparam[4] < n_modes) {
    rc = CSUB_ERROR(m->ctx, CSUB_ECONV, "fe: ARPACK dseupd info = %d (converged %d of %d)",
                    info, iparam[4], n_modes);
    goto done;
  }
  /* ascending ω² (selection sort of a few values) */
  for (int i = 0; i < n_modes; i++) order[i] = i;
  for (int i = 0; i < n_modes; i++)
    for (int j = i + 1; j < n_modes; j++)
      if (d[order[j]] < d[order[i]]) { int t = order[i]; order[i] = order[j]; order[j] = t; }
  for (int i = 0; i < n_modes; i++) {
    csub_real w2 = d[order[i]];
    freq_hz[i] = (w2 < 0 ? -1 : 1) * sqrt(fabs(w2)) / (2 * M_PI);
    if (shapes) {
      csub_real *s = &shapes[(size_t)i * n], *src = &zv[(size_t)order[i] * n];
      fe_matvec(m, m->M, src, resid);
      csub_real nn = 0;
      for (int k = 0; k < n; k++) nn += src[k] * resid[k];
      nn = nn > 0 ? 1 / sqrt(nn) : 1;
      for (int k = 0; k < n; k++) s[k] = src[k] * nn;
    }
  }
  csub_log(m->ctx, 2, "fe_modes: n = %d, lowest_hz = %.6g, arnoldi_restarts = %d", n_modes,
           freq_hz[0], iparam[2]);
done:
  fe_lu_free(&lu);
  free(Ks); free(resid); free(v); free(workd); free(workl); free(d); free(zv); free(select);
  free(order);
  return rc;
}

/* ----------------------------------------------------------- buckling */

typedef struct eig_pair { csub_real lambda; int idx; } eig_pair;

static int cmp_abs(const void *a, const void *b)
{
  csub_real x = fabs(((const eig_pair *)a)->lambda), y = fabs(((const eig_pair *)b)->lambda);
  return (x > y) - (x < y);
}

/* (A_lin + λ A1(z0)) x = 0  <=>  A_lin⁻¹ A1 x = μ x with λ = −1/μ: the largest |μ|
 * are the smallest |λ|. Neither matrix is definite in the mixed form, so the
 * nonsymmetric Arnoldi (dnaupd, mode 1) is used; physical factors come out real. */
int csub_fe_buckle(csub_fe_model *m, int n_req, csub_real *factors, csub_real *shapes)
{
  if (!m || !factors) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  const int n = (int)m->n;
  const int nev = n_req + 2;
  if (n_req < 1 || nev + 2 >= n)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: %d buckling modes requested of %d unknowns",
                      n_req, n);
  int ncv = 2 * nev + 1 > 30 ? 2 * nev + 1 : 30;
  if (ncv > n) ncv = n;
  const int lworkl = 3 * ncv * ncv + 6 * ncv;
  int rc = CSUB_OK;
  fe_lu *lu = NULL;
  csub_real *A1 = malloc(((size_t)m->nnz + 1) * sizeof *A1);
  csub_real *z0 = malloc((size_t)n * sizeof *z0);
  csub_real *resid = malloc((size_t)n * sizeof *resid);
  csub_real *v = malloc((size_t)n * ncv * sizeof *v);
  csub_real *workd = malloc(3 * (size_t)n * sizeof *workd);
  csub_real *workl = malloc((size_t)lworkl * sizeof *workl);
  csub_real *workev = malloc(3 * (size_t)ncv * sizeof *workev);
  csub_real *dr = malloc(((size_t)nev + 1) * sizeof *dr);
  csub_real *di = malloc(((size_t)nev + 1) * sizeof *di);
  csub_real *zv = malloc((size_t)n * (nev + 1) * sizeof *zv);
  int *select = calloc((size_t)ncv, sizeof *select);
  eig_pair *pairs = malloc(((size_t)nev + 1) * sizeof *pairs);
  if (!A1 || !z0 || !resid || !v || !workd || !workl || !workev || !dr || !di || !zv ||
      !select || !pairs) {
    rc = CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: buckling workspace");
    goto done;
  }
  if ((rc = fe_lu_create(m, &lu)) || (rc = fe_lu_factor(lu, m->Alin))) goto done;
  for (int i = 0; i < n; i++) z0[i] = m->p[i];
  if ((rc = fe_lu_solve(lu, z0, 1))) goto done; /* linear solution at λ = 1 */
  /* Classical linear buckling about the linear PRESTRESS state: keep only the
   * stress resultants of z0. A1 of the full z0 would add the coupling of the
   * prestate rotations with the stress unknowns (uN blocks), which is not a
   * prestress effect and yields spurious ±λ pairs on bending-dominated
   * structures (the cantilever tube under a tip force). */
  for (csub_index i = 0; i < m->n; i++) resid[i] = 0;
  for (csub_index e = 0; e < m->n_elem; e++)
    for (int k = 0; k < m->nst; k++) {
      csub_index j = m->sdof[(size_t)e * m->nst + k];
      if (j >= 0) resid[j] = z0[j];
    }
  if ((rc = fe_cubic_values(m, resid, A1))) goto done;
  for (csub_index i = 0; i < m->n; i++) resid[i] = 0;

  int ido = 0, info = 0, iparam[11] = {0}, ipntr[14] = {0};
  iparam[0] = 1;
  iparam[2] = 2000;
  iparam[6] = 1;
  for (;;) {
    dnaupd_c(&ido, "I", n, "LM", nev, 0.0, resid, ncv, v, n, iparam, ipntr, workd, workl,
             lworkl, &info);
    if (ido != -1 && ido != 1) break;
    csub_real *x = &workd[ipntr[0] - 1], *y = &workd[ipntr[1] - 1];
    fe_matvec(m, A1, x, y);
    if ((rc = fe_lu_solve(lu, y, 1))) goto done;
  }
  if (info < 0 || info == 1 || info == 3) {
    rc = CSUB_ERROR(m->ctx, CSUB_ECONV, "fe: ARPACK dnaupd info = %d (converged %d of %d)",
                    info, iparam[4], nev);
    goto done;
  }
  dneupd_c(1, "A", select, dr, di, zv, n, 0.0, 0.0, workev, "I", n, "LM", nev, 0.0, resid, ncv,
           v, n, iparam, ipntr, workd, workl, lworkl, &info);
  if (info != 0) {
    rc = CSUB_ERROR(m->ctx, CSUB_ECONV, "fe: ARPACK dneupd info = %d", info);
    goto done;
  }
  int nconv = iparam[4] < nev ? iparam[4] : nev, nreal = 0;
  for (int i = 0; i < nconv; i++)
    if (fabs(di[i]) <= 1e-8 * fabs(dr[i]) && dr[i] != 0.0) {
      pairs[nreal].lambda = -1.0 / dr[i];
      pairs[nreal].idx = i;
      nreal++;
    }
  if (nreal < n_req) {
    rc = CSUB_ERROR(m->ctx, CSUB_ECONV, "fe: only %d real buckling factors of %d requested "
                    "(%d converged)", nreal, n_req, nconv);
    goto done;
  }
  qsort(pairs, (size_t)nreal, sizeof *pairs, cmp_abs);
  for (int i = 0; i < n_req; i++) {
    factors[i] = pairs[i].lambda;
    if (shapes) {
      /* real eigenvectors come first in zv's column for a real eigenvalue */
      const csub_real *src = &zv[(size_t)pairs[i].idx * n];
      csub_real nn = 0;
      for (int k = 0; k < n; k++) nn += src[k] * src[k];
      nn = nn > 0 ? 1 / sqrt(nn) : 1;
      for (int k = 0; k < n; k++) shapes[(size_t)i * n + k] = src[k] * nn;
    }
  }
done:
  fe_lu_free(&lu);
  free(A1); free(z0); free(resid); free(v); free(workd); free(workl); free(workev); free(dr);
  free(di); free(zv); free(select); free(pairs);
  return rc;
}
