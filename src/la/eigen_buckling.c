/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linear buckling (A + λB) x = 0 by ARPACK's nonsymmetric driver on OP = −A⁻¹B (ν = 1/λ). */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <arpack/arpack.h>
#include <lapacke.h>

#include "la/eigen_impl.h"

#define BUCKLING_MAXITER 1000

typedef struct {
  double lambda;
  const double *vec; /* reduced-size eigenvector (real) */
} buckling_candidate;

/* Positive load factors first (ascending), then negative ones by ascending magnitude. */
static int candidate_order(const void *pa, const void *pb)
{
  double a = ((const buckling_candidate *)pa)->lambda;
  double b = ((const buckling_candidate *)pb)->lambda;
  if ((a > 0) != (b > 0)) return a > 0 ? -1 : 1;
  double ka = fabs(a), kb = fabs(b);
  return (ka > kb) - (ka < kb);
}

/* Collect the real eigenvalues ν (columns of vecs, LAPACK/ARPACK real-Schur
 * convention: a complex pair occupies two columns) as candidates λ = 1/ν,
 * keeping the `keep` of largest |ν| and dropping ν ≈ 0 (λ = ∞). */
static int collect_candidates(int n, int m, const double *nr, const double *ni, const double *vecs,
                              int keep, buckling_candidate *cand, int *n_complex)
{
  double numax = 0.0;
  for (int j = 0; j < m; ++j) numax = fmax(numax, hypot(nr[j], ni[j]));
  int nc = 0;
  *n_complex = 0;
  for (int j = 0; j < m; ++j) {
    if (ni[j] != 0.0) {
      (*n_complex)++;
      j++; /* skip the conjugate partner */
      continue;
    }
    if (fabs(nr[j]) <= 1e-13 * numax) continue;
    cand[nc].lambda = 1.0 / nr[j];
    cand[nc].vec = vecs + (size_t)n * j;
    nc++;
  }
  /* keep the `keep` candidates of smallest |λ| (selection by insertion) */
  for (int i = 1; i < nc; ++i) {
    buckling_candidate c = cand[i];
    int j = i;
    while (j > 0 && fabs(cand[j - 1].lambda) > fabs(c.lambda)) {
      cand[j] = cand[j - 1];
      --j;
    }
    cand[j] = c;
  }
  return nc < keep ? nc : keep;
}

int csub_eigen_buckling(csub_context *ctx, const csub_sparse *A, const csub_sparse *B, int nev,
                        const csub_index *free_mask, csub_real *load_factors, csub_real *modes,
                        csub_eigen_stats *stats)
{
  return csub_eigen_buckling_on(ctx, CSUB_FACTOR_AUTO, A, B, nev, free_mask, load_factors, modes,
                                stats);
}

int csub_eigen_buckling_on(csub_context *ctx, csub_factor_backend backend, const csub_sparse *A,
                           const csub_sparse *B, int nev, const csub_index *free_mask,
                           csub_real *load_factors, csub_real *modes, csub_eigen_stats *stats)
{
  if (A == NULL || B == NULL || load_factors == NULL || nev < 1)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "eigen_buckling: invalid arguments (nev = %d)", nev);
  if (A->nrows != A->ncols || B->nrows != A->nrows || B->ncols != A->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "eigen_buckling: A and B must be square, same size");
  const csub_index nfull = A->nrows;
  const csub_index n64 = csub_eigen_count_free(nfull, free_mask);
  if (n64 < 1 || n64 > INT_MAX / 32)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "eigen_buckling: %lld free dofs", (long long)n64);
  const int n = (int)n64;
  int kreq = 2 * nev > nev + 2 ? 2 * nev : nev + 2;
  const int dense = (n < kreq + 2);
  if (dense && kreq > n) kreq = n;
  int ncv = 2 * kreq + 1 > 20 ? 2 * kreq + 1 : 20;
  if (ncv > n) ncv = n;
  const int m = dense ? n : kreq + 1; /* columns of eigenvalue/vector arrays */

  int status = CSUB_OK, n_complex = 0;
  a_int iparam[11] = {0}, ipntr[14] = {0};
  csub_sparse *Af = NULL, *Bf = NULL;
  csub_factor *fac = NULL;
  double *nr = NULL, *ni = NULL, *z = NULL, *work = NULL, *resid = NULL, *v = NULL;
  double *workd = NULL, *workl = NULL, *workev = NULL, *Ax = NULL, *Bx = NULL;
  a_int *select = NULL;
  buckling_candidate *cand = NULL;

  status = csub_eigen_restrict(ctx, A, free_mask, &Af);
  if (status == CSUB_OK) status = csub_eigen_restrict(ctx, B, free_mask, &Bf);
  if (status == CSUB_OK) status = csub_eigen_factor_create(ctx, backend, Af, &fac);
  if (status == CSUB_OK) status = csub_factor_factor(fac, Af);
  if (status != CSUB_OK) goto done;

  nr = calloc((size_t)m + 1, sizeof *nr);
  ni = calloc((size_t)m + 1, sizeof *ni);
  z = malloc((size_t)n * (m + 1) * sizeof *z);
  Ax = malloc((size_t)n * sizeof *Ax);
  Bx = malloc((size_t)n * sizeof *Bx);
  cand = malloc(((size_t)m + 1) * sizeof *cand);
  if (!nr || !ni || !z || !Ax || !Bx || !cand) goto nomem;

  if (dense) {
    /* OP = −A⁻¹B densely (n is tiny here), then all eigenpairs by dgeev */
    work = malloc((size_t)n * n * sizeof *work);
    if (!work) goto nomem;
    csub_sparse_to_dense(Bf, work, n);
    for (size_t k = 0; k < (size_t)n * n; ++k) work[k] = -work[k];
    if ((status = csub_factor_solve(fac, work, n)) != CSUB_OK) goto done;
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', n, work, n, nr, ni, NULL, 1, z, n);
    if (info != 0) {
      status = CSUB_ERROR(ctx, CSUB_ESOLVER, "eigen_buckling: LAPACK dgeev info = %d", (int)info);
      goto done;
    }
  } else {
    const int lworkl = 3 * ncv * ncv + 6 * ncv;
    resid = malloc((size_t)n * sizeof *resid);
    v = malloc((size_t)n * ncv * sizeof *v);
    workd = malloc(3 * (size_t)n * sizeof *workd);
    workl = malloc((size_t)lworkl * sizeof *workl);
    workev = malloc(3 * (size_t)ncv * sizeof *workev);
    select = calloc((size_t)ncv, sizeof *select);
    if (!resid || !v || !workd || !workl || !workev || !select) goto nomem;
    a_int ido = 0, info = 0;
    iparam[0] = 1;
    iparam[2] = BUCKLING_MAXITER;
    iparam[6] = 1; /* mode 1: OP x given by us, bmat = 'I' */
    for (;;) {
      dnaupd_c(&ido, "I", n, "LM", kreq, 0.0, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl,
               &info);
      if (ido != -1 && ido != 1) break;
      double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1; /* 1-based */
      csub_sparse_matvec(Bf, x, y);
      for (int i = 0; i < n; ++i) y[i] = -y[i];
      if ((status = csub_factor_solve(fac, y, 1)) != CSUB_OK) goto done;
    }
    if (info < 0 || info == 3 || info == 1) {
      status = CSUB_ERROR(ctx, info < 0 ? CSUB_ESOLVER : CSUB_ECONV,
                          "eigen_buckling: ARPACK dnaupd info = %d: %s", (int)info,
                          csub_arpack_info_text((int)info, 1, 0));
      goto done;
    }
    dneupd_c(1, "A", select, nr, ni, z, n, 0.0, 0.0, workev, "I", n, "LM", kreq, 0.0, resid, ncv, v,
             n, iparam, ipntr, workd, workl, lworkl, &info);
    if (info != 0) {
      status = CSUB_ERROR(ctx, CSUB_ESOLVER, "eigen_buckling: ARPACK dneupd info = %d: %s",
                          (int)info, csub_arpack_info_text((int)info, 1, 1));
      goto done;
    }
  }

  {
    int mconv = dense ? n : (int)iparam[4];
    if (mconv > m) mconv = m;
    int nc = collect_candidates(n, mconv, nr, ni, z, kreq, cand, &n_complex);
    qsort(cand, (size_t)nc, sizeof *cand, candidate_order);
    int nout = nc < nev ? nc : nev;
    double maxres = 0.0;
    for (int k = 0; k < nout; ++k) {
      /* unit 2-norm, largest component positive; residual of (A + λB) x = 0 */
      double *x = (double *)cand[k].vec, nn = 0.0, big = 0.0;
      for (int i = 0; i < n; ++i) {
        nn += x[i] * x[i];
        if (fabs(x[i]) > fabs(big)) big = x[i];
      }
      double s = (big < 0 ? -1.0 : 1.0) / sqrt(nn);
      for (int i = 0; i < n; ++i) x[i] *= s;
      double lam = cand[k].lambda, r2 = 0.0, a2 = 0.0, b2 = 0.0;
      csub_sparse_matvec(Af, x, Ax);
      csub_sparse_matvec(Bf, x, Bx);
      for (int i = 0; i < n; ++i) {
        r2 += (Ax[i] + lam * Bx[i]) * (Ax[i] + lam * Bx[i]);
        a2 += Ax[i] * Ax[i];
        b2 += Bx[i] * Bx[i];
      }
      double scale = sqrt(a2) + fabs(lam) * sqrt(b2);
      maxres = fmax(maxres, scale > 0 ? sqrt(r2) / scale : sqrt(r2));
      load_factors[k] = lam;
      if (modes) csub_eigen_scatter(nfull, free_mask, x, modes + (size_t)nfull * k);
    }
    if (stats) {
      memset(stats, 0, sizeof *stats);
      stats->n_requested = kreq;
      stats->n_converged = mconv;
      stats->n_found = nout;
      stats->n_restarts = dense ? 0 : (int)iparam[2];
      stats->n_op = dense ? n : (int)iparam[8];
      stats->ncv = dense ? n : ncv;
      stats->n_complex = n_complex;
      stats->dense_fallback = dense;
      stats->max_rel_residual = maxres;
    }
    if (nout < nev)
      status = CSUB_ERROR(ctx, CSUB_ENOTFOUND,
                          "eigen_buckling: only %d real finite load factors among %d candidates "
                          "(%d complex pairs discarded)",
                          nout, kreq, n_complex);
  }
  goto done;
nomem:
  status = CSUB_ERROR(ctx, CSUB_ENOMEM, "eigen_buckling: out of memory (n = %d)", n);
done:
  free(nr);
  free(ni);
  free(z);
  free(work);
  free(resid);
  free(v);
  free(workd);
  free(workl);
  free(workev);
  free(select);
  free(cand);
  free(Ax);
  free(Bx);
  csub_factor_free(&fac);
  csub_sparse_free(&Af);
  csub_sparse_free(&Bf);
  return status;
}
