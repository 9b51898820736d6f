/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Second-order stresses of pairs of columns, the enrichment of the SPLIT stress space that
 * keeps a mixed reduced model from being softer than the full one (docs/reduction.md, "Never
 * softer than the full model").
 *
 * With the interfaces held at c (the constraint coordinates) and no load inside, the full
 * model's state is z*(c) = Σ c_a ψ_a + ½ Σ c_a c_b θ_ab + O(c³): the interior rows of seed
 * Eq. 13, A_lin z + ½A1(z)z = 0, at second order give
 *   A_II θ_ab = −[A1(ψ_a) ψ_b]_I,
 * the static (Idelsohn–Cardona) derivative of the columns a and b with full z vectors, so
 * A1(ψ_a)ψ_b carries the geometric terms of the linear stresses of ψ_a, ψ_b as well as the
 * quadratic strains Q(φ_a, φ_b) in its stress rows. Its stress part σ(θ_ab) = H⁻¹(Bu_ab +
 * Q(φ_a, φ_b)) is the membrane stress of the pair after the full model relaxes it: with
 * σ(θ_ab) in Σ the full stress σ*(c) lies in Σ up to O(c³), and the mixed reduced energy is
 * an upper bound of the full one up to O(c⁶). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* Principal pair directions kept: singular value above this fraction of the largest pair
 * stress. Measured on the 8 x 16 tube's model 1 (P vs the full model at v = 0.05 m): above
 * 1e-2 only (2 of 6 directions) it is still 0.7 % softer than the full model, above 1e-3
 * (4 of 6) +2.1 %, all six (1e-4 and below) +4.7 %: the directions between 1e-3 and 1e-2 hold
 * the bound; those below 1e-3 only stiffen, and their subspace carries the basis' round-off
 * amplified by > 1e3 (a placed copy of a full tube: W off by 2.5e-10 with them, 4e-12 without,
 * test_reduce_placement). The principal directions depend on the span only, so a placed copy
 * gets the same Σ. */
#define PAIR_RANK 1e-3

/* Columns whose pairs enrich Σ: the constraint columns, then the first k natural ones;
 * none for NONE and for AUTO on a basis with static modes (their own stresses σ_C, σ_D hold
 * the second-order stress along the path already). */
static int pair_columns(const csub_reduced *red, csub_stress_pairs pairs, int k, int *cols)
{
  int nc = 0, statics = 0;
  for (int i = 0; i < red->n; i++) statics += red->info[i].kind == CSUB_MODE_STATIC;
  if (pairs == CSUB_PAIRS_NONE || (pairs == CSUB_PAIRS_AUTO && statics > 0)) return 0;
  if (pairs == CSUB_PAIRS_AUTO) k = 0;
  for (int i = 0; i < red->n; i++)
    if (red->info[i].kind == CSUB_MODE_CONSTRAINT) cols[nc++] = i;
  for (int i = 0, got = 0; i < red->n && got < k; i++)
    if (red->info[i].kind == CSUB_MODE_NATURAL) cols[nc++] = i, got++;
  return nc;
}

int red_pair_count(const csub_reduced *red, csub_stress_pairs pairs, int natural)
{
  if (red == NULL) return 0;
  int *cols = malloc((size_t)(red->n > 0 ? red->n : 1) * sizeof *cols);
  if (cols == NULL) return 0;
  int nc = pair_columns(red, pairs, natural, cols);
  free(cols);
  return nc * (nc + 1) / 2;
}

/* H-inner product −aᵀA_σσb of stress vectors (ssub->n entries); w workspace. */
static csub_real h_dot(const red_sub *ssub, const csub_real *a, const csub_real *b, csub_real *w)
{
  csub_sparse_matvec(ssub->A, b, w);
  csub_real r = 0;
  for (csub_index i = 0; i < ssub->n; i++) r -= a[i] * w[i];
  return r;
}

/* Weight of a column's coordinate, 1/sqrt(ψᵀA_linψ) averaged over the columns its
 * coordinate mixes with under a rotation of the mesh (the translation or rotation triplet of
 * a constraint interface; a natural mode alone, whose ψᵀA_linψ = ω² is shared by a cluster of
 * repeated eigenvalues): the pair stresses get the same units whatever their columns' and
 * the weighted set of a placed copy is an orthogonal transformation of the original's. */
static void column_weights(const csub_reduced *red, const csub_sparse *A, const int *cols, int nc,
                           csub_real *wt, csub_real *work)
{
  const csub_index N = red->N;
  for (int a = 0; a < nc; a++) {
    const csub_real *psi = red->psi + (size_t)N * cols[a];
    csub_sparse_matvec(A, psi, work);
    csub_real e = 0;
    for (csub_index i = 0; i < N; i++) e += psi[i] * work[i];
    wt[a] = e;
  }
  for (int a = 0; a < nc; a++) {
    const csub_mode_info *ma = &red->info[cols[a]];
    csub_real sum = 0;
    int cnt = 0;
    for (int b = 0; b < nc; b++) {
      const csub_mode_info *mb = &red->info[cols[b]];
      int same = a == b || (ma->kind == CSUB_MODE_CONSTRAINT && mb->kind == CSUB_MODE_CONSTRAINT &&
                            ma->point == mb->point && ma->dof / 3 == mb->dof / 3);
      if (same) sum += fabs(wt[b]), cnt++;
    }
    work[N + a] = sum > 0 ? 1 / sqrt(sum / cnt) : 0; /* work has N + nc entries */
  }
  for (int a = 0; a < nc; a++) wt[a] = work[N + a];
}

int red_pair_stresses(csub_reduced *red, csub_fe_model *fe, const csub_sparse *A,
                      const red_sub *ssub, csub_stress_pairs pairs, int natural, csub_real *Y,
                      int *count)
{
  csub_context *ctx = red->ctx;
  const csub_index N = red->N, ns = ssub->n;
  const int n = red->n;
  *count = 0;
  int *cols = malloc((size_t)(n > 0 ? n : 1) * sizeof *cols);
  if (cols == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: pair columns");
  const int nc = pair_columns(red, pairs, natural, cols);
  if (nc == 0) {
    free(cols);
    return CSUB_OK;
  }
  red_sub *isub = NULL;
  csub_sparse *A1 = NULL;
  csub_index *keep = malloc((size_t)N * sizeof *keep);
  csub_real *w = malloc((size_t)(N + nc) * sizeof *w), *wt = malloc((size_t)nc * sizeof *wt);
  csub_real *rhs = NULL;
  int rc = keep && w && wt ? CSUB_OK : CSUB_ENOMEM;
  if (rc) goto done;
  column_weights(red, A, cols, nc, wt, w);
  /* the interior: every unknown but the interface dofs (frame and constraint columns) */
  for (csub_index i = 0; i < N; i++) keep[i] = 1;
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = &red->info[i];
    if ((mi->kind != CSUB_MODE_FRAME && mi->kind != CSUB_MODE_CONSTRAINT) || mi->point < 0)
      continue;
    csub_index k = csub_fe_dof_index(fe, mi->point, mi->dof);
    if (k >= 0) keep[k] = 0;
  }
  if ((rc = red_sub_create(ctx, A, keep, csub_fe_factorization(fe), &isub)) ||
      (rc = red_sub_factor(isub, A))) {
    CSUB_ERROR(ctx, rc, "reduce: the substructure with its interfaces held (pair stresses)");
    goto done;
  }
  rc = CSUB_ENOMEM;
  rhs = malloc((size_t)isub->n * nc * sizeof *rhs);
  if (!rhs || (rc = csub_fe_matrix_create(fe, &A1))) goto done;
  int p = 0; /* pair counter (a ≤ b in the order of cols) */
  for (int ia = 0; ia < nc; ia++) {
    if ((rc = csub_fe_cubic_matrix(fe, red->psi + (size_t)N * cols[ia], A1))) {
      CSUB_ERROR(ctx, rc, "reduce: A1 of mode %d (pair stresses)", cols[ia]);
      goto done;
    }
    const int nb = nc - ia;
    for (int ib = ia; ib < nc; ib++) {
      csub_sparse_matvec(A1, red->psi + (size_t)N * cols[ib], w);
      csub_real *r = rhs + (size_t)isub->n * (ib - ia);
      for (csub_index i = 0; i < isub->n; i++) r[i] = -w[isub->from_sub[i]];
    }
    if ((rc = csub_factor_solve(isub->fac, rhs, nb))) goto done;
    /* weighted: w_a w_b, and √2 off the diagonal (the pairs are the packed entries of a
     * symmetric tensor, so the Frobenius inner product is the Euclidean one of these) */
    for (int ib = ia; ib < nc; ib++) {
      const csub_real *r = rhs + (size_t)isub->n * (ib - ia);
      const csub_real f = wt[ia] * wt[ib] * (ib == ia ? 1 : sqrt(2.0));
      csub_real *y = Y + (size_t)ns * (p + ib - ia);
      for (csub_index i = 0; i < ns; i++) y[i] = f * r[isub->to_sub[ssub->from_sub[i]]];
    }
    p += nb;
  }
  *count = p;
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: pair stress workspace (%d columns)", nc);
  red_sub_free(&isub);
  csub_sparse_free(&A1);
  free(cols), free(keep), free(w), free(wt), free(rhs);
  return rc;
}

int red_pair_space(const red_sub *ssub, const csub_real *S, int m0, csub_real *Y, int np,
                   csub_real *out, int *added)
{
  const csub_index ns = ssub->n;
  *added = 0;
  if (np == 0) return CSUB_OK;
  csub_real *w = malloc((size_t)ns * sizeof *w), *G = malloc((size_t)np * np * sizeof *G);
  csub_real *ev = malloc((size_t)np * sizeof *ev);
  int rc = w && G && ev ? CSUB_OK : CSUB_ENOMEM;
  if (rc) goto done;
  /* the parts outside Σ₀ (H-orthonormal S), twice for round-off; eref: the largest pair
   * stress (the scale of the rank decision: a pair set wholly in Σ₀ adds nothing, its
   * residuals are round-off whatever their spread) */
  csub_real eref = 0;
  for (int c = 0; c < np; c++) {
    csub_real *y = Y + (size_t)ns * c;
    eref = fmax(eref, h_dot(ssub, y, y, w));
    for (int pass = 0; pass < 2; pass++)
      for (int k = 0; k < m0; k++) {
        const csub_real *u = S + (size_t)ns * k;
        csub_real d = h_dot(ssub, u, y, w);
        for (csub_index i = 0; i < ns; i++) y[i] -= d * u[i];
      }
  }
  /* their H-Gram matrix; its eigenvectors give the principal directions, which depend on
   * the span of the weighted pairs only (not on the order or basis of the columns) */
  for (int b = 0; b < np; b++)
    for (int a = 0; a <= b; a++)
      G[a + (size_t)np * b] = G[b + (size_t)np * a] =
          h_dot(ssub, Y + (size_t)ns * a, Y + (size_t)ns * b, w);
  if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', np, G, np, ev) != 0) {
    rc = CSUB_ESOLVER;
    goto done;
  }
  for (int k = np - 1; k >= 0; k--) {
    if (!(ev[k] > PAIR_RANK * PAIR_RANK * eref)) break;
    csub_real *o = out + (size_t)ns * *added;
    memset(o, 0, (size_t)ns * sizeof *o);
    for (int c = 0; c < np; c++) {
      const csub_real g = G[c + (size_t)np * k] / sqrt(ev[k]);
      const csub_real *y = Y + (size_t)ns * c;
      for (csub_index i = 0; i < ns; i++) o[i] += g * y[i];
    }
    (*added)++;
  }
done:
  free(w), free(G), free(ev);
  return rc;
}
