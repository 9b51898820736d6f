/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The path's linear algebra: B = [K −p; cᵀ c_λ] (c the border row of the corrector or the
 * tangent) factored as one unsymmetric matrix (KLU, as before), or, for a symmetric K on
 * the MUMPS backend, K factored by LDLᵀ and B solved by block elimination (bordering):
 *   K v = p once per factorization, K u = b_z per solve,
 *   λ = (b_λ − cᵀu) / (c_λ + cᵀv),  x_z = u + λ v,
 *   det B = det K · (c_λ + cᵀv)  (Schur complement of K in B),
 * followed by one step of iterative refinement with B's residual (block elimination
 * alone loses digits as K nears a singular point; one refinement step restores backward
 * stability, Govaerts 2000, "Numerical methods for bifurcations", ch. 3). The inertia of
 * the LDLᵀ is the number of negative eigenvalues of K at every point. Where K is exactly
 * singular (MUMPS finds a null pivot, at a located critical point) B is factored by KLU
 * instead, created on first use. */
#include <math.h>
#include <string.h>

#include "path/path_internal.h"

int path_linear_create(csub_path *P)
{
  csub_factor_options o;
  csub_factor_options_default(&o);
  const csub_factor_kind kind =
      P->symmetric ? CSUB_FACTOR_SYMMETRIC_INDEFINITE : CSUB_FACTOR_UNSYMMETRIC;
  csub_factor_backend b = P->opt.factorization;
  /* auto: where the dense count stops (inertia_max_n) the LDLᵀ keeps n_unstable exact,
   * also below the size at which it is the faster factorization */
  if (b == CSUB_FACTOR_AUTO)
    b = P->symmetric && P->n > P->opt.inertia_max_n ? CSUB_FACTOR_MUMPS
                                                    : csub_factor_choose(kind, P->n);
  P->on_K = b == CSUB_FACTOR_MUMPS && P->symmetric;
  /* auto: modified Newton where K has its own LDLᵀ (the held factorization is reused
   * with each corrector's border row), full Newton on KLU's factorization of B */
  P->modified = P->opt.corrector == CSUB_PATH_CORRECTOR_MODIFIED ||
                (P->opt.corrector == CSUB_PATH_CORRECTOR_AUTO && P->on_K);
  if (P->on_K) {
    o.backend = CSUB_FACTOR_MUMPS;
    o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
    int rc = csub_factor_create(P->ctx, P->K, &o, &P->fac);
    if (rc) return rc;
    P->lin_v = malloc((size_t)P->n * sizeof *P->lin_v);
    P->lin_b = malloc((size_t)P->N * sizeof *P->lin_b);
    P->lin_r = malloc((size_t)P->N * sizeof *P->lin_r);
    P->lin_c = malloc((size_t)P->N * sizeof *P->lin_c);
    if (!P->lin_v || !P->lin_b || !P->lin_r || !P->lin_c) return CSUB_ENOMEM;
    return CSUB_OK;
  }
  o.backend = b; /* B is unsymmetric: KLU, or MUMPS' LU if asked for */
  return csub_factor_create(P->ctx, P->B, &o, &P->fac);
}

void path_linear_free(csub_path *P)
{
  csub_factor_free(&P->fac);
  csub_factor_free(&P->facB);
  csub_factor_free(&P->facK);
  free(P->lin_v);
  free(P->lin_b);
  free(P->lin_r);
  free(P->lin_c);
  P->lin_v = P->lin_b = P->lin_r = P->lin_c = NULL;
}

csub_factor_backend path_linear_backend(const csub_path *P)
{
  return csub_factor_get_backend(P->fac);
}

static int factor_B(csub_path *P, const csub_sparse *B)
{
  if (!P->facB) {
    csub_factor_options o;
    csub_factor_options_default(&o);
    o.backend = CSUB_FACTOR_KLU;
    int rc = csub_factor_create(P->ctx, B, &o, &P->facB);
    if (rc) return rc;
  }
  P->lin_on_B = 1;
  return csub_factor_factor(P->facB, B);
}

int path_eval_tangent(csub_path *P, const csub_real *y)
{
  P->K_gen++;
  return P->tangent(P->user, y, P->K);
}

int path_linear_factor(csub_path *P, const csub_sparse *B, const csub_real *c)
{
  P->lin_neg = -1;
  P->lin_ok = 0;
  P->lin_gen = P->K_gen;
  if (!P->on_K) {
    int rc = csub_factor_factor(P->fac, B);
    if (rc == CSUB_OK) P->lin_ok = 1;
    return rc;
  }
  P->lin_on_B = 0;
  int rc = csub_factor_factor(P->fac, P->K);
  csub_index neg = -1;
  if (rc == CSUB_OK || rc == CSUB_ESINGULAR)
    if (csub_factor_inertia(P->fac, &neg, NULL, NULL) == CSUB_OK) P->lin_neg = neg;
  if (rc == CSUB_ESINGULAR) { /* K singular, B may not be: factor B itself */
    rc = factor_B(P, B);
    if (rc == CSUB_OK) P->lin_ok = 1;
    return rc;
  }
  if (rc) return rc;
  const csub_index n = P->n;
  memcpy(P->lin_c, c, (size_t)P->N * sizeof *c);
  memcpy(P->lin_v, P->p, (size_t)n * sizeof *P->lin_v);
  if ((rc = csub_factor_solve(P->fac, P->lin_v, 1))) return rc;
  csub_real den = c[n];
  for (csub_index i = 0; i < n; i++) den += c[i] * P->lin_v[i];
  if (!(fabs(den) > 0) || !isfinite(den)) { /* the elimination breaks down: factor B */
    rc = factor_B(P, B);
    if (rc == CSUB_OK) P->lin_ok = 1;
    return rc;
  }
  P->lin_den = den;
  P->lin_ok = 1;
  return CSUB_OK;
}

int path_linear_reborder(csub_path *P, const csub_real *c)
{
  if (!P->reuse_ok || !P->on_K || !P->lin_ok || P->lin_on_B || P->lin_gen != P->K_gen)
    return CSUB_EUNAVAIL;
  const csub_index n = P->n;
  csub_real den = c[n];
  for (csub_index i = 0; i < n; i++) den += c[i] * P->lin_v[i];
  if (!(fabs(den) > 0) || !isfinite(den)) return CSUB_EUNAVAIL;
  memcpy(P->lin_c, c, (size_t)P->N * sizeof *c);
  P->lin_den = den;
  return CSUB_OK;
}

/* x ← B⁻¹ x by block elimination with the factored K. */
static int border_solve(csub_path *P, csub_real *x)
{
  const csub_index n = P->n;
  const csub_real bl = x[n];
  int rc = csub_factor_solve(P->fac, x, 1);
  if (rc) return rc;
  csub_real cu = 0;
  for (csub_index i = 0; i < n; i++) cu += P->lin_c[i] * x[i];
  const csub_real lam = (bl - cu) / P->lin_den;
  for (csub_index i = 0; i < n; i++) x[i] += lam * P->lin_v[i];
  x[n] = lam;
  return CSUB_OK;
}

int path_linear_solve(csub_path *P, csub_real *x)
{
  if (!P->lin_ok) return CSUB_ERROR(P->ctx, CSUB_EINVAL, "path: solve without a factorization");
  if (!P->on_K) return csub_factor_solve(P->fac, x, 1);
  if (P->lin_on_B) return csub_factor_solve(P->facB, x, 1);
  const csub_index n = P->n, N = P->N;
  memcpy(P->lin_b, x, (size_t)N * sizeof *x);
  int rc = border_solve(P, x);
  if (rc) return rc;
  /* one refinement step: r = b − B x, x += B⁻¹ r */
  csub_real *r = P->lin_r;
  csub_sparse_matvec(P->K, x, r);
  csub_real cx = P->lin_c[n] * x[n];
  for (csub_index i = 0; i < n; i++) {
    r[i] = P->lin_b[i] - r[i] + P->p[i] * x[n];
    cx += P->lin_c[i] * x[i];
  }
  r[n] = P->lin_b[n] - cx;
  if ((rc = border_solve(P, r))) return rc;
  for (csub_index i = 0; i < N; i++) x[i] += r[i];
  return CSUB_OK;
}

int path_linear_det(const csub_path *P, int *sign, double *log_abs_det)
{
  if (!P->on_K) return csub_factor_det(P->fac, sign, log_abs_det);
  if (P->lin_on_B) return csub_factor_det(P->facB, sign, log_abs_det);
  int s = 0;
  double l = 0;
  int rc = csub_factor_det(P->fac, &s, &l);
  if (rc) return rc;
  *sign = P->lin_den > 0 ? s : -s;
  if (log_abs_det) *log_abs_det = l + log(fabs(P->lin_den));
  return CSUB_OK;
}

/* The factorization of P->K for inverse iteration and the inertia: the path's own LDLᵀ
 * when it holds the factors of this K (no tangent evaluated since), else a separate
 * factorization of K, created on first use. */
csub_factor *path_linear_factor_K(csub_path *P, int *rc)
{
  *rc = CSUB_OK;
  if (P->on_K && P->lin_ok && !P->lin_on_B && P->lin_gen == P->K_gen) return P->fac;
  if (P->facK && P->facK_gen == P->K_gen) return P->facK;
  if (!P->facK) {
    csub_factor_options o;
    csub_factor_options_default(&o);
    o.backend = P->opt.factorization;
    o.kind = P->symmetric ? CSUB_FACTOR_SYMMETRIC_INDEFINITE : CSUB_FACTOR_UNSYMMETRIC;
    if ((*rc = csub_factor_create(P->ctx, P->K, &o, &P->facK))) return NULL;
  }
  P->facK_gen = P->K_gen;
  *rc = csub_factor_factor(P->facK, P->K);
  return P->facK;
}

int path_linear_inertia(csub_path *P, csub_index *n_neg)
{
  if (!P->on_K) return CSUB_EUNAVAIL; /* an unsymmetric K, or KLU: the det sign only */
  if (P->lin_gen == P->K_gen && P->lin_neg >= 0) {
    *n_neg = P->lin_neg;
    return CSUB_OK;
  }
  int rc = CSUB_OK;
  csub_factor *f = path_linear_factor_K(P, &rc);
  if (f == NULL || (rc && rc != CSUB_ESINGULAR)) return rc ? rc : CSUB_EUNAVAIL;
  return csub_factor_inertia(f, n_neg, NULL, NULL);
}

void path_linear_stats(const csub_path *P, long *n_factor, long *n_analyze)
{
  csub_factor_stats s;
  csub_factor_get_stats(P->fac, &s);
  *n_factor = s.n_factor;
  *n_analyze = s.n_analyze;
  if (P->facB) {
    csub_factor_get_stats(P->facB, &s);
    *n_factor += s.n_factor;
  }
}
