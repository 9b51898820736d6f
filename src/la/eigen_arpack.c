/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Symmetric generalized eigenproblem K x = λ M x by ARPACK shift-invert (mode 3) with csub_factor. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <arpack/arpack.h>

#include "la/eigen_impl.h"

#define EIGEN_MAXITER 1000

/* Identity of order n (the mass of a standard problem). */
static int identity_matrix(csub_context *ctx, csub_index n, csub_sparse **out)
{
  csub_sparse_pattern *p = NULL;
  int st = csub_sparse_pattern_create(ctx, n, n, &p);
  if (st == CSUB_OK) {
    csub_sparse_pattern_add_diagonal(p);
    st = csub_sparse_pattern_finalize(p, out);
  }
  csub_sparse_pattern_free(&p);
  if (st == CSUB_OK)
    for (csub_index i = 0; i < n; ++i) (*out)->values[i] = 1.0;
  return st;
}

static double dot(csub_index n, const double *a, const double *b)
{
  double s = 0.0;
  for (csub_index i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

/* Insertion sort of the index permutation by ascending value (nev is small). */
static void sort_ascending(int n, const double *val, int *perm)
{
  for (int i = 0; i < n; ++i) perm[i] = i;
  for (int i = 1; i < n; ++i) {
    int p = perm[i], j = i;
    while (j > 0 && val[perm[j - 1]] > val[p]) {
      perm[j] = perm[j - 1];
      --j;
    }
    perm[j] = p;
  }
}

int csub_eigen_shift_invert(csub_context *ctx, const csub_sparse *K, const csub_sparse *M,
                            csub_real sigma, int nev, const csub_index *free_mask,
                            csub_real *eigenvalues, csub_real *eigenvectors,
                            csub_eigen_stats *stats)
{
  return csub_eigen_shift_invert_on(ctx, CSUB_FACTOR_AUTO, K, M, sigma, nev, free_mask, eigenvalues,
                                    eigenvectors, stats);
}

int csub_eigen_shift_invert_on(csub_context *ctx, csub_factor_backend backend, const csub_sparse *K,
                               const csub_sparse *M, csub_real sigma, int nev,
                               const csub_index *free_mask, csub_real *eigenvalues,
                               csub_real *eigenvectors, csub_eigen_stats *stats)
{
  if (K == NULL || eigenvalues == NULL || nev < 1)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "eigen_shift_invert: invalid arguments (nev = %d)", nev);
  if (K->nrows != K->ncols || (M && (M->nrows != K->nrows || M->ncols != K->ncols)))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "eigen_shift_invert: K and M must be square, same size");
  const csub_index nfull = K->nrows;
  const csub_index n64 = csub_eigen_count_free(nfull, free_mask);
  if (n64 > INT_MAX / 32)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "eigen_shift_invert: n = %lld too large for ARPACK",
                      (long long)n64);
  const int n = (int)n64;
  if (nev >= n)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "eigen_shift_invert: nev = %d must be < free dofs %d", nev,
                      n);
  int ncv = 2 * nev + 1 > 20 ? 2 * nev + 1 : 20; /* ncv = min(n, max(2 nev + 1, 20)) */
  if (ncv > n) ncv = n;
  const int lworkl = ncv * (ncv + 8);
  const char *bmat = M ? "G" : "I";

  int status = CSUB_OK;
  csub_sparse *Kf = NULL, *Mf = NULL, *C = NULL;
  csub_factor *fac = NULL;
  double *resid = NULL, *v = NULL, *workd = NULL, *workl = NULL, *d = NULL, *z = NULL;
  double *Kx = NULL, *Mx = NULL;
  a_int *select = NULL;
  int *perm = NULL;

  status = csub_eigen_restrict(ctx, K, free_mask, &Kf);
  if (status == CSUB_OK)
    status = M ? csub_eigen_restrict(ctx, M, free_mask, &Mf) : identity_matrix(ctx, n, &Mf);
  if (status == CSUB_OK) status = csub_sparse_create_sum(ctx, 1.0, Kf, -sigma, Mf, &C);
  if (status == CSUB_OK) status = csub_eigen_factor_create(ctx, backend, C, &fac);
  if (status != CSUB_OK) goto done;
  status = csub_factor_factor(fac, C);
  if (status == CSUB_ESINGULAR) {
    CSUB_ERROR(ctx, status,
               "eigen_shift_invert: K - sigma M is singular for sigma = %g "
               "(sigma is an eigenvalue or K has an unconstrained null space): move the shift",
               sigma);
    goto done;
  }
  if (status != CSUB_OK) goto done;

  resid = malloc((size_t)n * sizeof *resid);
  v = malloc((size_t)n * ncv * sizeof *v);
  workd = malloc(3 * (size_t)n * sizeof *workd);
  workl = malloc((size_t)lworkl * sizeof *workl);
  d = malloc((size_t)nev * sizeof *d);
  z = malloc((size_t)n * nev * sizeof *z);
  Kx = malloc((size_t)n * sizeof *Kx);
  Mx = malloc((size_t)n * sizeof *Mx);
  select = calloc((size_t)ncv, sizeof *select);
  perm = malloc((size_t)nev * sizeof *perm);
  if (!resid || !v || !workd || !workl || !d || !z || !Kx || !Mx || !select || !perm) {
    status = CSUB_ERROR(ctx, CSUB_ENOMEM, "eigen_shift_invert: out of memory (n = %d)", n);
    goto done;
  }

  a_int iparam[11] = {0}, ipntr[14] = {0}, ido = 0, info = 0;
  iparam[0] = 1;             /* exact shifts */
  iparam[2] = EIGEN_MAXITER; /* max restarts */
  iparam[6] = 3;             /* mode 3: shift-invert */
  const double tol = 0.0;    /* machine precision */
  for (;;) {
    dsaupd_c(&ido, bmat, n, "LM", nev, tol, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl,
             &info);
    /* ipntr holds 1-based positions into workd */
    double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
    if (ido == -1) { /* y = (K − σM)⁻¹ M x (also used to start in range(OP)) */
      if (M)
        csub_sparse_matvec(Mf, x, y);
      else
        memcpy(y, x, (size_t)n * sizeof *y);
    } else if (ido == 1) { /* y = (K − σM)⁻¹ (M x), M x given at ipntr[2] */
      memcpy(y, M ? workd + ipntr[2] - 1 : x, (size_t)n * sizeof *y);
    } else if (ido == 2) { /* y = M x */
      csub_sparse_matvec(Mf, x, y);
      continue;
    } else {
      break;
    }
    status = csub_factor_solve(fac, y, 1);
    if (status != CSUB_OK) goto done;
  }
  if (info < 0 || info == 3) {
    status = CSUB_ERROR(ctx, info == 3 ? CSUB_ECONV : CSUB_ESOLVER,
                        "eigen_shift_invert: ARPACK dsaupd info = %d: %s", (int)info,
                        csub_arpack_info_text((int)info, 0, 0));
    goto done;
  }
  if (info == 1 || iparam[4] < nev) {
    status = CSUB_ERROR(ctx, CSUB_ECONV,
                        "eigen_shift_invert: only %d of %d eigenvalues converged after %d "
                        "restarts (ARPACK info = %d)",
                        (int)iparam[4], nev, (int)iparam[2], (int)info);
    goto done;
  }
  a_int rvec = 1;
  dseupd_c(rvec, "A", select, d, z, n, sigma, bmat, n, "LM", nev, tol, resid, ncv, v, n, iparam,
           ipntr, workd, workl, lworkl, &info);
  if (info != 0) {
    status = CSUB_ERROR(ctx, CSUB_ESOLVER, "eigen_shift_invert: ARPACK dseupd info = %d: %s",
                        (int)info, csub_arpack_info_text((int)info, 0, 1));
    goto done;
  }

  /* sort, M-normalize, residuals; write outputs only now (untouched on failure) */
  sort_ascending(nev, d, perm);
  double maxres = 0.0;
  for (int k = 0; k < nev; ++k) {
    double *xk = z + (size_t)n * perm[k];
    csub_sparse_matvec(Mf, xk, Mx);
    double mn = dot(n, xk, Mx);
    double s = mn > 0.0 ? 1.0 / sqrt(mn) : 1.0;
    for (int i = 0; i < n; ++i) {
      xk[i] *= s;
      Mx[i] *= s;
    }
    csub_sparse_matvec(Kf, xk, Kx);
    double lam = d[perm[k]], r2 = 0.0;
    for (int i = 0; i < n; ++i) r2 += (Kx[i] - lam * Mx[i]) * (Kx[i] - lam * Mx[i]);
    double scale = sqrt(dot(n, Kx, Kx)) + fabs(lam) * sqrt(dot(n, Mx, Mx));
    double rel = scale > 0.0 ? sqrt(r2) / scale : sqrt(r2);
    if (rel > maxres) maxres = rel;
  }
  for (int k = 0; k < nev; ++k) {
    eigenvalues[k] = d[perm[k]];
    if (eigenvectors)
      csub_eigen_scatter(nfull, free_mask, z + (size_t)n * perm[k],
                         eigenvectors + (size_t)nfull * k);
  }
  if (stats) {
    memset(stats, 0, sizeof *stats);
    stats->n_requested = nev;
    stats->n_converged = (int)iparam[4];
    stats->n_found = nev;
    stats->n_restarts = (int)iparam[2];
    stats->n_op = (int)iparam[8];
    stats->ncv = ncv;
    stats->max_rel_residual = maxres;
  }
  csub_log(ctx, 2, "eigen: nev = %d, ncv = %d, restarts = %d, op = %d, max_rel_residual = %.3e",
           nev, ncv, (int)iparam[2], (int)iparam[8], maxres);
done:
  free(resid);
  free(v);
  free(workd);
  free(workl);
  free(d);
  free(z);
  free(Kx);
  free(Mx);
  free(select);
  free(perm);
  csub_factor_free(&fac);
  csub_sparse_free(&C);
  csub_sparse_free(&Kf);
  csub_sparse_free(&Mf);
  return status;
}
