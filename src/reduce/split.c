/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The SPLIT (mixed) stress formulation of a reduced model: displacement columns Φ and a
 * stress space Σ of its own, eliminated in closed form (docs/reduction.md, "The mixed
 * reduced model").
 *
 * With z = (Φq, Σp) the mixed energy (seed Eq. 12 restricted, A_lin = [K_uu Bᵀ; B −H],
 * ε(u) = Bu + ½Q(u,u)) is
 *   W(q, p) = ½qᵀΦᵀK_uuΦq + pᵀΣᵀε(Φq) − ½pᵀΣᵀHΣp,
 * cubic (p enters linearly times the displacement quadratics, plus −½pᵀGp). The stress
 * coordinates have no mass and enter quadratically, so their equations Σᵀε(Φq) = Gp are
 * solved exactly: with Σ H-orthonormal (G = I) p*(q) = Σᵀε(Φq) and
 *   W(q) = ½qᵀΦᵀK_uuΦq + ½‖Σᵀε(Φq)‖².
 * Σ contains H⁻¹Bφ_i of every column, so the quadratic and cubic parts equal the
 * CONDENSED ones (Ā = ΦᵀKΦ with K the stiffness condensed on the displacements, T from
 * the columns with their linear stresses; red_condense_columns + red_operators), and only
 * the quartic part differs: ⅛‖ΣᵀQ(Φq,Φq)‖² instead of ⅛‖Q‖²_{H⁻¹}, i.e.
 *   W4 = ½ Σ_a g_a²,   g_a(q) = ½ qᵀR_a q,   R_a,ij = s_aᵀQ(φ_i, φ_j),
 * a rank-m quartic whose force and tangent cost O(m n²). Σ further holds the stress
 * parts of the static, critical, derivative and caller's columns (the nonlinear stresses
 * σ_C, σ_D of the states and the linearized stresses of the critical modes), so a full
 * state z_C = (u_C, σ_C) of the span stays an exact equilibrium of the reduced model, and
 * (without static modes, csub_stress_pairs) the second-order stresses of the pairs of
 * constraint columns (src/reduce/pairs.c), so the full model's stress under interface
 * displacements c is in Σ to O(c²) and model 1 is not softer than the full one
 * (docs/reduction.md, "Never softer"). */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* Which columns bring their own stress part into Σ: not the frame fields (strain-free),
 * not the constraint and natural modes (their stress parts are the linear stresses
 * H⁻¹Bφ already, by construction). */
static int brings_stress(csub_mode_kind k)
{
  return k != CSUB_MODE_FRAME && k != CSUB_MODE_CONSTRAINT && k != CSUB_MODE_NATURAL;
}

/* H-inner product (H = −A_σσ) of stress vectors a and b (ns entries); Hb in w. */
static csub_real h_dot(const red_sub *sub, const csub_real *a, const csub_real *b, csub_real *w)
{
  csub_sparse_matvec(sub->A, b, w);
  csub_real s = 0;
  for (csub_index i = 0; i < sub->n; i++) s -= a[i] * w[i];
  return s;
}

/* Negligible stress part: H-norm below this fraction of its column's energy norm. */
#define NEGLIGIBLE 1e-8

/* e[k] = φ_kᵀ K_uu φ_k, the displacement part of column k in A_lin with its stress
 * rows zeroed (the energy scale against which its stress part is judged). */
static int column_energies(const csub_reduced *red, const csub_sparse *A, const csub_index *mask,
                           csub_real *e)
{
  const csub_index N = red->N;
  csub_real *u = malloc((size_t)N * sizeof *u), *Au = malloc((size_t)N * sizeof *Au);
  if (!u || !Au) {
    free(u), free(Au);
    return CSUB_ENOMEM;
  }
  for (int k = 0; k < red->n; k++) {
    const csub_real *psi = red->psi + (size_t)N * k;
    for (csub_index i = 0; i < N; i++) u[i] = mask[i] ? 0 : psi[i];
    csub_sparse_matvec(A, u, Au);
    csub_real s = 0;
    for (csub_index i = 0; i < N; i++) s += u[i] * Au[i];
    e[k] = s;
  }
  free(u), free(Au);
  return CSUB_OK;
}

int red_split(csub_reduced *red, csub_fe_model *fe, csub_stress_pairs pairs, int natural)
{
  csub_context *ctx = red->ctx;
  const csub_index N = red->N;
  const int n = red->n;
  const size_t P = (size_t)n * (n + 1) / 2;
  csub_sparse *A = NULL;
  red_sub *sub = NULL;
  csub_index *mask = NULL;
  csub_real *S = NULL, *w = NULL, *E = NULL, *Rp = NULL, *eu = NULL, *Y = NULL;
  csub_real *ce = malloc((size_t)n * sizeof *ce); /* φ_uᵀK_uuφ_u of every column */
  int rc = ce ? red_stress_block(ctx, fe, &A, &sub, &mask) : CSUB_ENOMEM;
  if (rc) goto done;
  const csub_index ns = sub->n;
  const int npair = red_pair_count(red, pairs, natural);
  rc = CSUB_ENOMEM;
  S = malloc((size_t)ns * (2 * n + npair) * sizeof *S); /* candidates, then Σ in place */
  w = malloc((size_t)ns * sizeof *w);
  eu = malloc((size_t)2 * n * sizeof *eu);
  if (!S || !w || !eu || (rc = column_energies(red, A, mask, ce))) goto done;
  rc = CSUB_ENOMEM;
  /* the columns' own stress parts (nonlinear for the static states) go after the linear
   * stresses of all columns */
  int nown = 0;
  for (int k = 0; k < n; k++) {
    if (!brings_stress(red->info[k].kind)) continue;
    const csub_real *psi = red->psi + (size_t)N * k;
    eu[n + nown] = ce[k];
    csub_real *s = S + (size_t)ns * (n + nown++);
    for (csub_index i = 0; i < ns; i++) s[i] = psi[sub->from_sub[i]];
  }
  if ((rc = red_condense_columns(red, fe))) goto done; /* stress parts ← H⁻¹Bφ_i */
  int nlin = 0;
  for (int k = 0; k < n; k++) {
    if (red->info[k].kind == CSUB_MODE_FRAME) continue;
    const csub_real *psi = red->psi + (size_t)N * k;
    eu[nlin] = ce[k];
    csub_real *s = S + (size_t)ns * nlin++;
    for (csub_index i = 0; i < ns; i++) s[i] = psi[sub->from_sub[i]];
  }
  if (nlin < n) { /* close the gap between the linear and the own stress parts */
    memmove(S + (size_t)ns * nlin, S + (size_t)ns * n, (size_t)ns * nown * sizeof *S);
    memmove(eu + nlin, eu + n, (size_t)nown * sizeof *eu);
  }
  /* H-orthonormal Σ: modified Gram–Schmidt twice; a candidate whose H-norm drops below
   * 1e-8 of its own is dependent (e.g. a static state's stress already spanned) */
  int m = 0, dropped = 0, mpair = 0;
  for (int c = 0; c < nlin + nown; c++) {
    csub_real *s = S + (size_t)ns * c;
    csub_real n0 = sqrt(fabs(h_dot(sub, s, s, w)));
    /* a stress part that is round-off of its column's energy (the axial stress of a
     * straight beam's bending mode: 1e-14 against 1e2) carries no direction: normalized,
     * it would put an arbitrary, build-dependent direction into Σ */
    if (!(n0 > 0) || !isfinite(n0) || !(n0 > NEGLIGIBLE * sqrt(fabs(eu[c]) + n0 * n0))) {
      dropped++;
      continue;
    }
    for (int pass = 0; pass < 2; pass++)
      for (int k = 0; k < m; k++) {
        const csub_real *u = S + (size_t)ns * k;
        csub_real d = h_dot(sub, u, s, w);
        for (csub_index i = 0; i < ns; i++) s[i] -= d * u[i];
      }
    csub_real n1 = sqrt(fabs(h_dot(sub, s, s, w)));
    if (!(n1 > 1e-8 * n0)) {
      dropped++;
      continue;
    }
    csub_real *dst = S + (size_t)ns * m++;
    for (csub_index i = 0; i < ns; i++) dst[i] = s[i] / n1;
  }
  /* then the second-order stresses of pairs of columns (the constraint columns by default:
   * the full model's stress under interface displacements c to O(c²), src/reduce/pairs.c),
   * the principal directions of their parts outside the Σ so far */
  int npk = 0;
  if (npair > 0) {
    Y = malloc((size_t)ns * npair * sizeof *Y);
    rc = Y ? red_pair_stresses(red, fe, A, sub, pairs, natural, Y, &npk) : CSUB_ENOMEM;
    if (!rc) rc = red_pair_space(sub, S, m, Y, npk, S + (size_t)ns * m, &mpair);
    if (rc == CSUB_ESOLVER) CSUB_ERROR(ctx, rc, "reduce: dsyev failed on the pair stresses");
    if (rc) goto done;
    m += mpair;
    dropped += npk - mpair;
  }
  /* R_a,(ij) = s_aᵀ Q(φ_i, φ_j) over the pairs i ≤ j, then unpacked to R[i + n a + n m j] */
  E = malloc((size_t)ns * P * sizeof *E);
  Rp = malloc((size_t)(m > 0 ? m : 1) * P * sizeof *Rp);
  free(red->R);
  red->R = calloc((size_t)n * n * (m > 0 ? m : 1), sizeof *red->R);
  rc = CSUB_ENOMEM;
  if (!E || !Rp || !red->R) goto done;
  if ((rc = red_pair_strains(red, fe, mask, sub, E))) goto done;
  if (m > 0)
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, m, (int)P, (int)ns, 1.0, S, (int)ns, E,
                (int)ns, 0.0, Rp, m);
  const size_t nm = (size_t)n * m;
  for (int j = 0; j < n; j++)
    for (int a = 0; a < m; a++)
      for (int i = 0; i < n; i++)
        red->R[i + (size_t)n * a + nm * j] =
            Rp[a + (size_t)m * (i <= j ? red_pair(i, j) : red_pair(j, i))];
  red->n_sigma = m;
  red->stress = CSUB_STRESS_SPLIT;
  csub_log(ctx, 2,
           "reduce: split stress space m = %d (linear stresses of %d columns, own "
           "stress parts of %d, second-order stresses of %d pairs, %d negligible or "
           "dependent dropped)",
           m, nlin, nown, mpair, dropped);
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: split stress space (%d modes)", n);
  csub_sparse_free(&A);
  red_sub_free(&sub);
  free(mask), free(S), free(w), free(E), free(Rp), free(eu), free(ce), free(Y);
  return rc;
}
