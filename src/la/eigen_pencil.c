/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A dense real pencil A x = s B x by QZ (LAPACK dggev), read as the frequencies of a
 * spinning structure's linearized equations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/eigen.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct csub_eigen_pencil {
  csub_context *ctx;
  lapack_int n, lwork;
  csub_real *A, *B, *vr, *ar, *ai, *be, *work;
  csub_real *cand; /* candidate frequencies, then the chosen ones first */
  int *col;        /* their eigenvalue index */
  int n_found;
};

void csub_eigen_pencil_free(csub_eigen_pencil **pp)
{
  if (pp == NULL || *pp == NULL) return;
  csub_eigen_pencil *p = *pp;
  free(p->A);
  free(p->B);
  free(p->vr);
  free(p->ar);
  free(p->ai);
  free(p->be);
  free(p->work);
  free(p->cand);
  free(p->col);
  free(p);
  *pp = NULL;
}

int csub_eigen_pencil_create(csub_context *ctx, csub_index n, csub_eigen_pencil **out)
{
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (n < 1) return CSUB_ERROR(ctx, CSUB_EINVAL, "eigen: pencil of order %lld", (long long)n);
  csub_eigen_pencil *p = calloc(1, sizeof *p);
  if (p == NULL) return CSUB_ENOMEM;
  size_t N = (size_t)n;
  p->ctx = ctx;
  p->n = (lapack_int)n;
  p->A = malloc(N * N * sizeof *p->A);
  p->B = malloc(N * N * sizeof *p->B);
  p->vr = malloc(N * N * sizeof *p->vr);
  p->ar = malloc(N * sizeof *p->ar);
  p->ai = malloc(N * sizeof *p->ai);
  p->be = malloc(N * sizeof *p->be);
  p->cand = malloc(N * sizeof *p->cand);
  p->col = malloc(N * sizeof *p->col);
  if (!p->A || !p->B || !p->vr || !p->ar || !p->ai || !p->be || !p->cand || !p->col) {
    csub_eigen_pencil_free(&p);
    return CSUB_ENOMEM;
  }
  /* workspace query once: nothing is allocated per solve */
  double q = 0;
  lapack_int info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'V', p->n, p->A, p->n, p->B, p->n,
                                       p->ar, p->ai, p->be, NULL, 1, p->vr, p->n, &q, -1);
  if (info != 0) {
    csub_eigen_pencil_free(&p);
    return CSUB_ERROR(ctx, CSUB_ESOLVER, "eigen: dggev workspace query failed (info = %d)",
                      (int)info);
  }
  p->lwork = (lapack_int)q;
  p->work = malloc((size_t)p->lwork * sizeof *p->work);
  if (p->work == NULL) {
    csub_eigen_pencil_free(&p);
    return CSUB_ENOMEM;
  }
  *out = p;
  return CSUB_OK;
}

csub_real *csub_eigen_pencil_matrix(csub_eigen_pencil *p, int which)
{
  if (p == NULL) return NULL;
  return which == 0 ? p->A : which == 1 ? p->B : NULL;
}

int csub_eigen_pencil_frequencies(csub_eigen_pencil *p, int n_max, csub_real *freq, int *found)
{
  if (p == NULL || freq == NULL || found == NULL || n_max < 0) return CSUB_EINVAL;
  *found = p->n_found = 0;
  lapack_int N = p->n;
  lapack_int info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'V', N, p->A, N, p->B, N, p->ar,
                                       p->ai, p->be, NULL, 1, p->vr, N, p->work, p->lwork);
  if (info != 0)
    return CSUB_ERROR(p->ctx, CSUB_ESOLVER, "eigen: LAPACK dggev failed (info = %d)", (int)info);
  /* candidates: finite, nonzero, one of each ±iω or ±σ pair */
  int nc = 0;
  for (lapack_int j = 0; j < N; j++) {
    csub_real mag = hypot(p->ar[j], p->ai[j]);
    if (!(fabs(p->be[j]) > 1e-300) || mag > 1e9 * fabs(p->be[j])) continue; /* infinite */
    csub_real sr = p->ar[j] / p->be[j], si = p->ai[j] / p->be[j];
    if (hypot(sr, si) < 1e-7) continue; /* drive work, rigid motion */
    csub_real f;
    if (fabs(si) > fabs(sr)) {
      if (si < 0) continue;
      f = si / (2 * M_PI);
    } else {
      if (sr < 0) continue;
      f = -sr / (2 * M_PI); /* divergence */
    }
    p->cand[nc] = f;
    p->col[nc++] = (int)j;
  }
  /* the n_max smallest (selection: the first n_max entries end up sorted) */
  int n = nc < n_max ? nc : n_max;
  for (int i = 0; i < n; i++) {
    int best = i;
    for (int k = i + 1; k < nc; k++)
      if (p->cand[k] < p->cand[best]) best = k;
    csub_real tf = p->cand[i];
    p->cand[i] = p->cand[best];
    p->cand[best] = tf;
    int tc = p->col[i];
    p->col[i] = p->col[best];
    p->col[best] = tc;
    freq[i] = p->cand[i];
  }
  *found = p->n_found = n;
  return CSUB_OK;
}

int csub_eigen_pencil_mode(const csub_eigen_pencil *p, int i, const csub_real **re,
                           const csub_real **im)
{
  if (p == NULL || re == NULL || im == NULL || i < 0 || i >= p->n_found) return CSUB_EINVAL;
  size_t N = (size_t)p->n;
  int j = p->col[i];
  const csub_real *vre = p->vr + (size_t)j * N, *vim = NULL;
  if (p->ai[j] != 0) {
    /* complex pair: columns j, j+1 hold re, im of the first of the pair */
    if (p->ai[j] > 0)
      vim = p->vr + (size_t)(j + 1) * N;
    else {
      vre = p->vr + (size_t)(j - 1) * N;
      vim = p->vr + (size_t)j * N;
    }
  }
  *re = vre;
  *im = vim;
  return CSUB_OK;
}
