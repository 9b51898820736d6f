/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bordered tangent solve, sign of det K by Cramer's rule, inertia and inverse iteration. */
#include <math.h>
#include <string.h>

#include "path/path_internal.h"

csub_real path_dot(const csub_path *P, const csub_real *u, const csub_real *v)
{
  csub_real s = 0;
  for (csub_index i = 0; i < P->n; i++) s += P->w[i] * u[i] * v[i];
  return s + P->psi * P->psi * u[P->n] * v[P->n];
}

csub_real path_norm(const csub_path *P, const csub_real *u) { return sqrt(path_dot(P, u, u)); }

void path_fill_bordered(csub_path *P, csub_real *values, const csub_real *a)
{
  const csub_sparse *K = P->K;
  memset(values, 0, (size_t)P->B->nnz * sizeof *values);
  for (csub_index q = 0; q < K->nnz; q++) values[P->mapK[q]] += K->values[q];
  for (csub_index i = 0; i < P->n; i++) values[P->pos_col[i]] = -P->p[i];
  for (csub_index j = 0; j < P->N; j++) values[P->pos_row[j]] = a[j];
}

/* [K −p; aᵀ] x = e_N. By Cramer's rule x_λ = det K / det B (the (N, N) cofactor of B
 * is det K), so sign det K = sign det B · sign x_λ and ln|det K| = ln|det B| + ln|x_λ|:
 * the stability of K comes out of the factorization we need for the tangent anyway,
 * and stays defined where K itself is singular (limit points, neutral branches). */
int path_tangent_solve(csub_path *P, const csub_real *y, const csub_real *a, path_state *s)
{
  int rc = path_eval_tangent(P, y);
  if (rc) return rc == CSUB_ERECOVERABLE ? CSUB_ECONV : rc;
  path_fill_bordered(P, P->B->values, a);
  P->reuse_ok = 0;
  rc = path_linear_factor(P, P->B, a);
  if (rc) return rc;
  P->reuse_ok = 1; /* K of a converged point: the modified corrector's next matrix */
  memcpy(P->held_y, y, (size_t)P->N * sizeof *y);
  int sB = 0;
  double logB = 0;
  path_linear_det(P, &sB, &logB);
  memset(P->x, 0, (size_t)P->N * sizeof *P->x);
  P->x[P->n] = 1;
  rc = path_linear_solve(P, P->x);
  if (rc) return rc;
  for (csub_index i = 0; i < P->N; i++)
    if (!isfinite(P->x[i])) return CSUB_ECONV;
  const csub_real xl = P->x[P->n];
  s->det_sign = xl > 0 ? sB : xl < 0 ? -sB : 0;
  s->log_abs_det = xl != 0 ? logB + log(fabs(xl)) : -INFINITY;
  return CSUB_OK;
}

int path_hold_at(csub_path *P, path_state *s)
{
  if (!P->modified || (P->reuse_ok && P->lin_gen == P->K_gen &&
                       memcmp(P->held_y, s->y, (size_t)P->N * sizeof *s->y) == 0))
    return CSUB_OK;
  path_state tmp = *s; /* det fields written here only; y and t are read */
  memset(P->ab, 0, (size_t)P->N * sizeof *P->ab);
  P->ab[P->n] = 1;
  int rc = path_tangent_solve(P, s->y, P->ab, &tmp);
  if (rc == CSUB_ESINGULAR || rc == CSUB_ECONV) { /* the next corrector starts afresh */
    P->reuse_ok = 0;
    return CSUB_OK;
  }
  return rc;
}

/* Inverse iteration x ← K⁻¹ M x for the eigenpair of K x = μ M x nearest 0, with M = 1
 * on displacement unknowns and 0 on stress unknowns (the displacement problem of a
 * mixed form: its eigenvalues are those of the Schur complement on displacements).
 * Rayleigh quotient μ = yᵀM x / yᵀM y for y = K⁻¹M x (symmetric K). */
int path_inverse_iteration(csub_path *P, int max_iter, csub_real *mu)
{
  const csub_index n = P->n;
  int rc = CSUB_OK;
  csub_factor *F = path_linear_factor_K(P, &rc);
  if (rc == CSUB_ESINGULAR) {
    *mu = 0;
    return rc;
  }
  if (rc) return rc;
  int all = 1;
  for (csub_index i = 0; i < n; i++)
    if (!P->stress[i]) all = 0;
  csub_real *x = P->eigvec, *v = P->vec1;
  csub_real nx = 0;
  for (csub_index i = 0; i < n; i++) nx += x[i] * x[i];
  if (!(nx > 0) || !isfinite(nx)) /* deterministic start with every component excited */
    for (csub_index i = 0; i < n; i++) x[i] = 1.0 + 0.37 * sin(1.7 * (double)i + 0.3);
  csub_real m_old = NAN;
  for (int it = 0; it < max_iter; it++) {
    for (csub_index i = 0; i < n; i++) v[i] = (all || !P->stress[i]) ? x[i] : 0.0;
    memcpy(P->vec2, v, (size_t)n * sizeof *v);
    rc = csub_factor_solve(F, P->vec2, 1);
    if (rc) return rc;
    csub_real yMx = 0, yMy = 0;
    for (csub_index i = 0; i < n; i++)
      if (all || !P->stress[i]) {
        yMx += P->vec2[i] * x[i];
        yMy += P->vec2[i] * P->vec2[i];
      }
    if (!(yMy > 0) || !isfinite(yMy)) return CSUB_ESINGULAR;
    const csub_real m = yMx / yMy, sc = 1.0 / sqrt(yMy);
    for (csub_index i = 0; i < n; i++) x[i] = P->vec2[i] * sc;
    if (it > 1 && fabs(m - m_old) <= 1e-13 * fabs(m)) {
      m_old = m;
      break;
    }
    m_old = m;
  }
  *mu = m_old;
  return CSUB_OK;
}

int path_stability(csub_path *P, path_state *s)
{
  /* P->K holds K(z) of this point (set by path_tangent_solve) */
  s->n_unstable = -1;
  s->eig_min = NAN;
  csub_index n_neg = 0;
  int rc_in = path_linear_inertia(P, &n_neg);
  if (rc_in == CSUB_OK) {
    s->n_unstable = n_neg - P->n_stress;
  } else if (rc_in != CSUB_EUNAVAIL) {
    return rc_in;
  } else if (P->opt.inertia_max_n > 0 && P->n <= P->opt.inertia_max_n) {
    csub_index neg = 0, zero = 0, pos = 0;
    /* ctx NULL: a non-symmetric model simply gets no count, not an error */
    if (csub_sparse_inertia_dense(NULL, P->K, &neg, &zero, &pos) == CSUB_OK)
      s->n_unstable = neg - P->n_stress;
  }
  if (P->opt.eigenvalue) {
    csub_real mu = NAN;
    int rc = path_inverse_iteration(P, 200, &mu);
    if (rc == CSUB_OK || rc == CSUB_ESINGULAR)
      s->eig_min = mu;
    else if (rc == CSUB_ENOMEM)
      return rc;
  }
  return CSUB_OK;
}
