/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CONDENSED stress formulation of a reduced model: element stress resultants
 * eliminated from the displacement field, σ*(u) = H⁻¹(Bu + ½Q(u,u)), which turns the
 * seed's cubic mixed energy (Eq. 12) into the exact quartic displacement energy
 *   W(u) = ½uᵀK_uu u + ½ε(u)ᵀH⁻¹ε(u),   ε(u) = Bu + ½Q(u,u),
 * with A_lin = [K_uu Bᵀ; B −H] and Q(u,v) the σ rows of A1((u,0))(v,0).
 * With u = Φq: the quadratic and cubic parts equal Ψᵀ A_lin Ψ and ψ_iᵀA1(ψ_j)ψ_k
 * once each column carries its linear stress H⁻¹Bφ_i (so red_operators computes
 * them); the quartic part ⅛‖Q(Φq,Φq)‖²_{H⁻¹} is the tensor T4 made here. */
#include <cblas.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

csub_index *red_stress_mask(const csub_fe_model *fe)
{
  csub_index *m = calloc((size_t)csub_fe_n_unknowns(fe), sizeof *m);
  if (!m) return NULL;
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64; k++) {
      csub_index i = csub_fe_stress_index(fe, e, k);
      if (i < 0) break;
      m[i] = 1;
    }
  return m;
}

/* The stress block A_σσ = −H of A_lin (block-diagonal, one block per element), factored. */
int red_stress_block(csub_context *ctx, csub_fe_model *fe, csub_sparse **A, red_sub **sub,
                     csub_index **mask)
{
  *mask = red_stress_mask(fe);
  if (!*mask) return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: stress mask");
  int rc = csub_fe_matrix_create(fe, A);
  if (!rc) rc = csub_fe_linear_matrix(fe, *A);
  if (!rc) rc = red_sub_create(ctx, *A, *mask, csub_fe_factorization(fe), sub);
  if (!rc) rc = red_sub_factor(*sub, *A);
  if (rc) CSUB_ERROR(ctx, rc, "reduce: stress block of A_lin (%s)", csub_strerror(rc));
  return rc;
}

int red_condense_columns(csub_reduced *red, csub_fe_model *fe)
{
  csub_context *ctx = red->ctx;
  const csub_index N = red->N;
  csub_sparse *A = NULL;
  red_sub *sub = NULL;
  csub_index *mask = NULL;
  csub_real *work = malloc((size_t)N * sizeof *work);
  csub_real *rhs = NULL;
  int rc = work ? red_stress_block(ctx, fe, &A, &sub, &mask) : CSUB_ENOMEM;
  if (rc) goto done;
  rhs = malloc((size_t)(sub->n > 0 ? sub->n : 1) * sizeof *rhs);
  if (!rhs) {
    rc = CSUB_ENOMEM;
    goto done;
  }
  for (int k = 0; k < red->n; k++) {
    csub_real *psi = red->psi + (size_t)N * k;
    for (csub_index i = 0; i < N; i++)
      if (mask[i]) psi[i] = 0;
    /* σ rows of A_lin (φ, σ): Bφ − Hσ = 0  ⇒  A_σσ σ = −Bφ */
    csub_sparse_matvec(A, psi, work);
    for (csub_index i = 0; i < sub->n; i++) rhs[i] = -work[sub->from_sub[i]];
    if ((rc = csub_factor_solve(sub->fac, rhs, 1))) goto done;
    for (csub_index i = 0; i < sub->n; i++) psi[sub->from_sub[i]] = rhs[i];
  }
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: condensation workspace");
  csub_sparse_free(&A);
  red_sub_free(&sub);
  free(mask), free(work), free(rhs);
  return rc;
}

/* Pair index of (i, j), i <= j, in the packed upper triangle by columns. */
size_t red_pair(int i, int j) { return (size_t)j * (j + 1) / 2 + (size_t)i; }

int red_pair_strains(const csub_reduced *red, csub_fe_model *fe, const csub_index *mask,
                     const red_sub *sub, csub_real *E)
{
  const csub_index N = red->N, ns = sub->n;
  const int n = red->n;
  csub_sparse *A1 = NULL;
  csub_real *phi = malloc((size_t)N * sizeof *phi), *work = malloc((size_t)N * sizeof *work);
  int rc = phi && work ? csub_fe_matrix_create(fe, &A1) : CSUB_ENOMEM;
  for (int i = 0; i < n && rc == CSUB_OK; i++) {
    /* A1 is linear in z and its σ-u block depends only on u: use ψ_i as stored */
    if ((rc = csub_fe_cubic_matrix(fe, red->psi + (size_t)N * i, A1))) {
      CSUB_ERROR(red->ctx, rc, "reduce: A1 of mode %d", i);
      break;
    }
    for (int j = i; j < n; j++) {
      memcpy(phi, red->psi + (size_t)N * j, (size_t)N * sizeof *phi);
      for (csub_index k = 0; k < N; k++)
        if (mask[k]) phi[k] = 0;
      csub_sparse_matvec(A1, phi, work);
      csub_real *e = E + (size_t)ns * red_pair(i, j);
      for (csub_index k = 0; k < ns; k++) e[k] = work[sub->from_sub[k]];
    }
  }
  if (rc == CSUB_ENOMEM) CSUB_ERROR(red->ctx, rc, "reduce: pair strain workspace");
  csub_sparse_free(&A1);
  free(phi), free(work);
  return rc;
}

int red_quartic_pairs(csub_reduced *red)
{
  free(red->T4p);
  red->T4p = NULL;
  if (red->T4 == NULL) return CSUB_OK;
  const int n = red->n;
  const size_t P = (size_t)n * (n + 1) / 2, nn = (size_t)n * n;
  red->T4p = malloc(P * P * sizeof *red->T4p);
  if (red->T4p == NULL) return CSUB_ERROR(red->ctx, CSUB_ENOMEM, "reduce: pair form of T4");
  /* T4 is fully symmetric (a sum over the three pairings of a symmetric b) */
  for (int l = 0; l < n; l++)
    for (int k = 0; k <= l; k++)
      for (int j = 0; j < n; j++)
        for (int i = 0; i <= j; i++)
          red->T4p[red_pair(i, j) + P * red_pair(k, l)] =
              red->T4[i + (size_t)n * j + nn * k + nn * n * l] / 3.0;
  return CSUB_OK;
}

int red_quartic(csub_reduced *red, csub_fe_model *fe)
{
  csub_context *ctx = red->ctx;
  const int n = red->n;
  const size_t P = (size_t)n * (n + 1) / 2, nn = (size_t)n * n;
  csub_sparse *A = NULL;
  red_sub *sub = NULL;
  csub_index *mask = NULL;
  csub_real *E = NULL, *Y = NULL, *b = NULL;
  int rc = red_stress_block(ctx, fe, &A, &sub, &mask);
  if (rc) goto done;
  const csub_index ns = sub->n;
  const size_t chunk = 64;
  rc = CSUB_ENOMEM;
  free(red->T4);
  red->T4 = calloc(nn * nn, sizeof *red->T4);
  E = malloc((size_t)ns * P * sizeof *E);     /* E_ij = Q(φ_i, φ_j), stress rows */
  Y = malloc((size_t)ns * chunk * sizeof *Y); /* H⁻¹ E for a chunk of pairs */
  b = malloc(P * P * sizeof *b);              /* b = Eᵀ H⁻¹ E */
  if (!red->T4 || !E || !Y || !b) goto done;
  if ((rc = red_pair_strains(red, fe, mask, sub, E))) goto done;
  /* b[:, chunk] = Eᵀ H⁻¹ E[:, chunk], H = −A_σσ */
  for (size_t c0 = 0; c0 < P; c0 += chunk) {
    size_t m = P - c0 < chunk ? P - c0 : chunk;
    for (size_t k = 0; k < (size_t)ns * m; k++) Y[k] = -E[(size_t)ns * c0 + k];
    if ((rc = csub_factor_solve(sub->fac, Y, (csub_index)m))) goto done;
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)P, (int)m, (int)ns, 1.0, E, (int)ns,
                Y, (int)ns, 0.0, b + P * c0, (int)P);
  }
  /* T4_ijkl = b_(ij)(kl) + b_(ik)(jl) + b_(il)(jk): (1/24)T4 q⁴ = ⅛ Σ b q⁴ */
#define PB(a, c) ((a) <= (c) ? red_pair(a, c) : red_pair(c, a))
#define BB(a, c, d, e) b[PB(a, c) + P * PB(d, e)]
  for (int l = 0; l < n; l++)
    for (int j = 0; j < n; j++)
      for (int k = 0; k < n; k++)
        for (int i = 0; i < n; i++)
          red->T4[i + (size_t)n * k + nn * j + nn * n * l] =
              BB(i, j, k, l) + BB(i, k, j, l) + BB(i, l, j, k);
#undef BB
#undef PB
  rc = red_quartic_pairs(red);
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: quartic tensor (%d modes)", n);
  csub_sparse_free(&A);
  red_sub_free(&sub);
  free(mask), free(E), free(Y), free(b);
  return rc;
}

int csub_reduced_expand_condensed(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                                  const csub_real *q, csub_real *z)
{
  if (!red || !fe || !q || !z) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  const csub_index N = red->N;
  if (csub_fe_n_unknowns(fe) != N)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: fe model has %lld unknowns, basis %lld",
                      (long long)csub_fe_n_unknowns(fe), (long long)N);
  csub_sparse *A = NULL;
  red_sub *sub = NULL;
  csub_index *mask = NULL;
  csub_real *f = malloc((size_t)N * sizeof *f), *rhs = NULL;
  int rc = f ? red_stress_block(ctx, fe, &A, &sub, &mask) : CSUB_ENOMEM;
  if (rc) goto done;
  rhs = malloc((size_t)(sub->n > 0 ? sub->n : 1) * sizeof *rhs);
  if (!rhs) {
    rc = CSUB_ENOMEM;
    goto done;
  }
  cblas_dgemv(CblasColMajor, CblasNoTrans, (int)N, red->n, 1.0, red->psi, (int)N, q, 1, 0.0, z, 1);
  for (csub_index i = 0; i < N; i++)
    if (mask[i]) z[i] = 0;
  /* σ rows of f_int((u, 0)) are ε(u) = Bu + ½Q(u,u); then A_σσ σ = −ε(u) */
  if ((rc = csub_fe_internal_force(fe, z, f))) goto done;
  for (csub_index i = 0; i < sub->n; i++) rhs[i] = -f[sub->from_sub[i]];
  if ((rc = csub_factor_solve(sub->fac, rhs, 1))) goto done;
  for (csub_index i = 0; i < sub->n; i++) z[sub->from_sub[i]] = rhs[i];
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: expansion workspace");
  csub_sparse_free(&A);
  red_sub_free(&sub);
  free(mask), free(f), free(rhs);
  return rc;
}
