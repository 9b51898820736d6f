/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU on the Schur complement of small local blocks (element stresses condensed before KLU). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/sparse.h"
#include "la/klu_dd_worker.h"
#include "la/lu_det.h"

/*
 * A mixed finite-element matrix with element-local unknowns L (the stress
 * parameters of each element, coupled to nothing but their element's
 * displacements) and the rest K,
 *
 *     A = [A_KK  A_KL]      A_LL block diagonal (one small block per element),
 *         [A_LK  A_LL]
 *
 * is solved through S = A_KK − A_KL A_LL⁻¹ A_LK (docs/la.md "Condensed KLU"):
 *   y_L = A_LL⁻¹ b_L,  S x_K = b_K − A_KL y_L,  x_L = y_L − (A_LL⁻¹ A_LK) x_K,
 * and det A = det A_LL · det S. S has the displacement pattern: on the mixed
 * shell systems a third fewer unknowns and half the fill of L+U, and the
 * saddle-point pivots are replaced by positive element compliances.
 * The groups are the connected components of L's own pattern (A_LL entries).
 */

struct csub_klu_schur {
  csub_context *ctx;
  csub_index n, nnz, nk;     /* A's size and nonzeros, kept unknowns */
  csub_index *kept;          /* [n] index in S, -1 for local unknowns */
  csub_index *kept_of;       /* [nk] the unknown of each S index */
  csub_index ng;             /* groups */
  csub_index *gstart;        /* [ng + 1] members of group g: gmem[gstart[g] ..] */
  csub_index *gmem;          /* [number of local unknowns] */
  csub_index *ustart, *uidx; /* kept rows coupled to a group's columns (S indices) */
  csub_index *vstart, *vidx; /* kept columns coupled to a group's rows (S indices) */
  size_t *off;               /* [ng] start of a group's dense storage: A_gg, B1, X, y */
  csub_index *sstart, *smap; /* S positions of U_g × V_g, column-major */
  csub_real *dense;
  lapack_int *ipiv; /* [number of local unknowns], by gstart */
  csub_index *amap; /* [nnz] ≥ 0: position in S; ≤ −2: −2 − index in dense */
  csub_sparse *S;
  csub_klu *klu;
  csub_klu_dd *dd; /* S as two KLU substructures (csub_klu_schur_split), or NULL */
  csub_real *work; /* [nk] */
  int factored;
  int sign_local;   /* sign of det A_LL of the last factorization */
  double lad_local; /* ln |det A_LL| */
};

/* Union–find root with path halving. */
static csub_index uf_root(csub_index *parent, csub_index i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/* Group labels (0 .. ng−1, −1 for kept unknowns) of the local unknowns: the connected
 * components of A_LL's pattern, numbered in the order of their first member. `root`
 * is an n-entry workspace. */
static csub_index group_labels(const csub_sparse *A, const unsigned char *local, csub_index *label,
                               csub_index *root)
{
  csub_index n = A->ncols;
  for (csub_index i = 0; i < n; i++) root[i] = i;
  for (csub_index c = 0; c < n; c++) {
    if (!local[c]) continue;
    for (csub_index k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
      csub_index r = A->rowind[k];
      if (!local[r]) continue;
      csub_index a = uf_root(root, r), b = uf_root(root, c);
      if (a != b) root[a < b ? b : a] = a < b ? a : b;
    }
  }
  csub_index ng = 0;
  for (csub_index i = 0; i < n; i++) label[i] = -1;
  for (csub_index i = 0; i < n; i++) {
    if (!local[i]) continue;
    csub_index r = uf_root(root, i); /* r ≤ i: the root's label is already set */
    label[i] = r == i ? ng++ : label[r];
  }
  return ng;
}

int csub_klu_schur_largest_block(const csub_sparse *A, const unsigned char *local,
                                 csub_index *largest, csub_index *n_blocks)
{
  if (A == NULL || local == NULL || largest == NULL || A->nrows != A->ncols) return CSUB_EINVAL;
  csub_index n = A->ncols;
  csub_index *label = malloc((size_t)(n > 0 ? n : 1) * sizeof *label);
  csub_index *size = calloc((size_t)(n > 0 ? n : 1), sizeof *size);
  if (label == NULL || size == NULL) {
    free(label);
    free(size);
    return CSUB_ENOMEM;
  }
  csub_index ng = group_labels(A, local, label, size), best = 0;
  memset(size, 0, (size_t)n * sizeof *size);
  for (csub_index i = 0; i < n; i++)
    if (label[i] >= 0 && ++size[label[i]] > best) best = size[label[i]];
  *largest = best;
  if (n_blocks) *n_blocks = ng;
  free(label);
  free(size);
  return CSUB_OK;
}

void csub_klu_schur_free(csub_klu_schur **sp)
{
  if (sp == NULL || *sp == NULL) return;
  csub_klu_schur *s = *sp;
  free(s->kept);
  free(s->kept_of);
  free(s->gstart);
  free(s->gmem);
  free(s->ustart);
  free(s->uidx);
  free(s->vstart);
  free(s->vidx);
  free(s->off);
  free(s->sstart);
  free(s->smap);
  free(s->dense);
  free(s->ipiv);
  free(s->amap);
  free(s->work);
  csub_sparse_free(&s->S);
  csub_klu_free(&s->klu);
  csub_klu_dd_free(&s->dd);
  free(s);
  *sp = NULL;
}

static csub_index gsize(const csub_klu_schur *s, csub_index g)
{
  return s->gstart[g + 1] - s->gstart[g];
}
static csub_index usize(const csub_klu_schur *s, csub_index g)
{
  return s->ustart[g + 1] - s->ustart[g];
}
static csub_index vsize(const csub_klu_schur *s, csub_index g)
{
  return s->vstart[g + 1] - s->vstart[g];
}

/* Kept rows U_g (of the group's columns) and kept columns V_g (of its rows), deduplicated. */
static int couplings(csub_klu_schur *s, const csub_sparse *A, const csub_index *label)
{
  csub_index n = s->n, ng = s->ng;
  csub_index *stamp = malloc((size_t)(n > ng ? n : ng) * sizeof *stamp);
  s->ustart = calloc((size_t)ng + 1, sizeof *s->ustart);
  s->vstart = calloc((size_t)ng + 1, sizeof *s->vstart);
  if (stamp == NULL || s->ustart == NULL || s->vstart == NULL) goto fail;
  for (int pass = 0; pass < 2; pass++) {
    csub_index *cnt_u = s->ustart, *cnt_v = s->vstart;
    csub_index *fill_u = NULL, *fill_v = NULL;
    if (pass == 1) {
      fill_u = calloc((size_t)ng, sizeof *fill_u);
      fill_v = calloc((size_t)ng, sizeof *fill_v);
      if (fill_u == NULL || fill_v == NULL) {
        free(fill_u);
        free(fill_v);
        goto fail;
      }
    }
    /* U_g: rows r kept of the columns of g; stamp[r] = g dedupes within the group */
    for (csub_index i = 0; i < n; i++) stamp[i] = -1;
    for (csub_index g = 0; g < ng; g++)
      for (csub_index m = s->gstart[g]; m < s->gstart[g + 1]; m++) {
        csub_index c = s->gmem[m];
        for (csub_index k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
          csub_index r = A->rowind[k];
          if (s->kept[r] < 0 || stamp[r] == g) continue;
          stamp[r] = g;
          if (pass == 0)
            cnt_u[g + 1]++;
          else
            s->uidx[s->ustart[g] + fill_u[g]++] = s->kept[r];
        }
      }
    /* V_g: kept columns c with an entry in a row of g; columns are visited in order */
    for (csub_index g = 0; g < ng; g++) stamp[g] = -1;
    for (csub_index c = 0; c < n; c++) {
      if (s->kept[c] < 0) continue;
      for (csub_index k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
        csub_index g = label[A->rowind[k]];
        if (g < 0 || stamp[g] == c) continue;
        stamp[g] = c;
        if (pass == 0)
          cnt_v[g + 1]++;
        else
          s->vidx[s->vstart[g] + fill_v[g]++] = s->kept[c];
      }
    }
    if (pass == 0) {
      for (csub_index g = 0; g < ng; g++) {
        s->ustart[g + 1] += s->ustart[g];
        s->vstart[g + 1] += s->vstart[g];
      }
      s->uidx = malloc((size_t)(s->ustart[ng] + 1) * sizeof *s->uidx);
      s->vidx = malloc((size_t)(s->vstart[ng] + 1) * sizeof *s->vidx);
      if (s->uidx == NULL || s->vidx == NULL) goto fail;
    } else {
      free(fill_u);
      free(fill_v);
    }
  }
  free(stamp);
  return CSUB_OK;
fail:
  free(stamp);
  return CSUB_ENOMEM;
}

/* Position of S index `want` in the list idx[0..len-1] (setup only). */
static csub_index find_in(const csub_index *idx, csub_index len, csub_index want)
{
  for (csub_index i = 0; i < len; i++)
    if (idx[i] == want) return i;
  return -1;
}

/* S's pattern (A_KK ∪ every U_g × V_g), the S positions of the updates, A's scatter map. */
static int condensed_pattern(csub_klu_schur *s, const csub_sparse *A, const csub_index *label)
{
  csub_sparse_pattern *p = NULL;
  int rc = csub_sparse_pattern_create(s->ctx, s->nk, s->nk, &p);
  for (csub_index c = 0; rc == CSUB_OK && c < s->n; c++) {
    if (s->kept[c] < 0) continue;
    for (csub_index k = A->colptr[c]; rc == CSUB_OK && k < A->colptr[c + 1]; k++)
      if (s->kept[A->rowind[k]] >= 0)
        rc = csub_sparse_pattern_add_entry(p, s->kept[A->rowind[k]], s->kept[c]);
  }
  for (csub_index g = 0; rc == CSUB_OK && g < s->ng; g++)
    rc = csub_sparse_pattern_add_block_rect(p, (int)usize(s, g), s->uidx + s->ustart[g],
                                            (int)vsize(s, g), s->vidx + s->vstart[g]);
  csub_sparse_pattern_add_diagonal(p);
  if (rc == CSUB_OK) rc = csub_sparse_pattern_finalize(p, &s->S);
  csub_sparse_pattern_free(&p);
  if (rc) return rc;

  /* dense storage per group: A_gg (m²), B1 = A_{U g} (p m), X = A_gg⁻¹ A_{g V} (m q), y (m) */
  s->off = malloc(((size_t)s->ng + 1) * sizeof *s->off);
  s->sstart = malloc(((size_t)s->ng + 1) * sizeof *s->sstart);
  if (s->off == NULL || s->sstart == NULL) return CSUB_ENOMEM;
  size_t tot = 0;
  csub_index stot = 0;
  for (csub_index g = 0; g < s->ng; g++) {
    size_t m = (size_t)gsize(s, g), pu = (size_t)usize(s, g), qv = (size_t)vsize(s, g);
    s->off[g] = tot;
    tot += m * m + pu * m + m * qv + m;
    s->sstart[g] = stot;
    stot += (csub_index)(pu * qv);
  }
  s->off[s->ng] = tot;
  s->sstart[s->ng] = stot;
  s->dense = calloc(tot + 1, sizeof *s->dense);
  s->smap = malloc(((size_t)stot + 1) * sizeof *s->smap);
  s->amap = malloc(((size_t)s->nnz + 1) * sizeof *s->amap);
  s->work = malloc(((size_t)s->nk + 1) * sizeof *s->work);
  if (s->dense == NULL || s->smap == NULL || s->amap == NULL || s->work == NULL) return CSUB_ENOMEM;
  for (csub_index g = 0; g < s->ng; g++) {
    csub_index pu = usize(s, g), qv = vsize(s, g);
    const csub_index *U = s->uidx + s->ustart[g], *V = s->vidx + s->vstart[g];
    for (csub_index b = 0; b < qv; b++)
      for (csub_index a = 0; a < pu; a++)
        s->smap[s->sstart[g] + a + pu * b] = csub_sparse_find(s->S, U[a], V[b]);
  }

  /* position of every local unknown inside its group */
  csub_index *lpos = malloc((size_t)s->n * sizeof *lpos);
  if (lpos == NULL) return CSUB_ENOMEM;
  for (csub_index g = 0; g < s->ng; g++)
    for (csub_index m = s->gstart[g]; m < s->gstart[g + 1]; m++)
      lpos[s->gmem[m]] = m - s->gstart[g];
  for (csub_index c = 0; c < s->n; c++)
    for (csub_index k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
      csub_index r = A->rowind[k], kr = s->kept[r], kc = s->kept[c];
      if (kr >= 0 && kc >= 0) {
        s->amap[k] = csub_sparse_find(s->S, kr, kc);
        continue;
      }
      csub_index g = label[kr >= 0 ? c : r];
      csub_index m = gsize(s, g), pu = usize(s, g);
      size_t base = s->off[g], at;
      if (kr < 0 && kc < 0) /* A_gg (column-major m × m) */
        at = base + (size_t)(lpos[r] + m * lpos[c]);
      else if (kr >= 0) /* B1 = A_{U g}: p × m */
        at = base + (size_t)(m * m) +
             (size_t)(find_in(s->uidx + s->ustart[g], pu, kr) + pu * lpos[c]);
      else /* A_{g V}: m × q, turned into X at factorization */
        at = base + (size_t)(m * m + pu * m) +
             (size_t)(lpos[r] + m * find_in(s->vidx + s->vstart[g], vsize(s, g), kc));
      s->amap[k] = -2 - (csub_index)at;
    }
  free(lpos);
  return CSUB_OK;
}

int csub_klu_schur_create(csub_context *ctx, const csub_sparse *A, const unsigned char *local,
                          csub_index max_block, csub_klu_schur **out)
{
  if (out == NULL || A == NULL || local == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "klu_schur_create: NULL argument");
  *out = NULL;
  if (A->nrows != A->ncols || A->nrows < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "klu_schur_create: matrix is %lld x %lld, need square",
                      (long long)A->nrows, (long long)A->ncols);
  int rc = CSUB_ENOMEM;
  csub_index *label = NULL;
  csub_klu_schur *s = calloc(1, sizeof *s);
  if (s == NULL) goto fail;
  s->ctx = ctx;
  s->n = A->ncols;
  s->nnz = A->nnz;
  label = malloc((size_t)s->n * sizeof *label);
  s->kept = malloc((size_t)s->n * sizeof *s->kept);
  s->kept_of = malloc((size_t)s->n * sizeof *s->kept_of);
  s->gmem = malloc((size_t)s->n * sizeof *s->gmem);
  s->ipiv = malloc((size_t)s->n * sizeof *s->ipiv);
  if (label == NULL || s->kept == NULL || s->kept_of == NULL || s->gmem == NULL || s->ipiv == NULL)
    goto fail;
  s->ng = group_labels(A, local, label, s->kept); /* kept: workspace until set below */
  for (csub_index i = 0; i < s->n; i++) {
    s->kept[i] = local[i] ? -1 : s->nk;
    if (!local[i]) s->kept_of[s->nk++] = i;
  }
  if (s->nk == 0) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "klu_schur_create: every unknown is local");
    goto fail_reported;
  }
  s->gstart = calloc((size_t)s->ng + 1, sizeof *s->gstart);
  if (s->gstart == NULL) goto fail;
  for (csub_index i = 0; i < s->n; i++)
    if (label[i] >= 0) s->gstart[label[i] + 1]++;
  for (csub_index g = 0; g < s->ng; g++) {
    if (s->gstart[g + 1] > max_block) {
      rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                      "klu_schur_create: a local block has %lld unknowns (at most %lld)",
                      (long long)s->gstart[g + 1], (long long)max_block);
      goto fail_reported;
    }
    s->gstart[g + 1] += s->gstart[g];
  }
  {
    csub_index *fill = calloc((size_t)s->ng + 1, sizeof *fill);
    if (fill == NULL) goto fail;
    for (csub_index i = 0; i < s->n; i++)
      if (label[i] >= 0) s->gmem[s->gstart[label[i]] + fill[label[i]]++] = i;
    free(fill);
  }
  if ((rc = couplings(s, A, label)) != CSUB_OK) goto fail;
  if ((rc = condensed_pattern(s, A, label)) != CSUB_OK) {
    if (rc == CSUB_ENOMEM) goto fail;
    goto fail_reported;
  }
  /* S has the symmetric displacement pattern: AMD (4× fewer flops than COLAMD on the tube) */
  if ((rc = csub_klu_create_ordered(ctx, s->S, CSUB_KLU_ORDERING_AMD, &s->klu)) != CSUB_OK)
    goto fail_reported;
  free(label);
  *out = s;
  return CSUB_OK;
fail:
  rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "klu_schur_create: out of memory");
fail_reported:
  free(label);
  csub_klu_schur_free(&s);
  return rc;
}

csub_index csub_klu_schur_size(const csub_klu_schur *s) { return s ? s->nk : 0; }

int csub_klu_schur_factor(csub_klu_schur *s, const csub_sparse *A)
{
  if (s == NULL || A == NULL) return CSUB_EINVAL;
  if (A->ncols != s->n || A->nnz != s->nnz)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT,
                      "klu_schur_factor: pattern differs from the analyzed one");
  s->factored = 0;
  csub_real *Sv = s->S->values;
  memset(Sv, 0, (size_t)s->S->nnz * sizeof *Sv);
  memset(s->dense, 0, s->off[s->ng] * sizeof *s->dense);
  for (csub_index k = 0; k < s->nnz; k++) {
    if (s->amap[k] >= 0)
      Sv[s->amap[k]] += A->values[k];
    else
      s->dense[-2 - s->amap[k]] = A->values[k];
  }
  int sign = 1;
  double lad = 0;
  for (csub_index g = 0; g < s->ng; g++) {
    lapack_int m = (lapack_int)gsize(s, g), pu = (lapack_int)usize(s, g),
               qv = (lapack_int)vsize(s, g);
    csub_real *Agg = s->dense + s->off[g], *B1 = Agg + (size_t)m * m, *X = B1 + (size_t)pu * m;
    lapack_int *piv = s->ipiv + s->gstart[g];
    lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, m, m, Agg, m, piv);
    if (info != 0)
      return CSUB_ERROR(
          s->ctx, CSUB_ESINGULAR,
          "klu_schur_factor: local block %lld (unknown %lld, %d unknowns) is singular",
          (long long)g, (long long)s->gmem[s->gstart[g]], (int)m);
    csub_lu_det_update(m, Agg, piv, &sign, &lad);
    if (qv > 0) LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', m, qv, Agg, m, piv, X, m);
    /* S_{U V} −= B1 X */
    const csub_index *map = s->smap + s->sstart[g];
    for (lapack_int b = 0; b < qv; b++)
      for (lapack_int a = 0; a < pu; a++) {
        csub_real t = 0;
        for (lapack_int l = 0; l < m; l++) t += B1[a + (size_t)pu * l] * X[l + (size_t)m * b];
        Sv[map[a + (size_t)pu * b]] -= t;
      }
  }
  s->sign_local = sign;
  s->lad_local = lad;
  int rc = CSUB_OK, crossed = 0;
  if (s->dd) rc = csub_klu_dd_factor(s->dd, s->S, &crossed);
  if (crossed) csub_klu_dd_free(&s->dd); /* a block's pivots crossed its border: one KLU now */
  if (s->dd == NULL) rc = csub_klu_factor(s->klu, s->S);
  if (rc == CSUB_OK) s->factored = 1;
  return rc;
}

int csub_klu_schur_solve(csub_klu_schur *s, csub_real *b)
{
  if (s == NULL || b == NULL) return CSUB_EINVAL;
  if (!s->factored)
    return CSUB_ERROR(s->ctx, CSUB_EINVAL, "klu_schur_solve: no valid factorization");
  /* y_g = A_gg⁻¹ b_g; b_U −= B1 y_g */
  for (csub_index g = 0; g < s->ng; g++) {
    lapack_int m = (lapack_int)gsize(s, g), pu = (lapack_int)usize(s, g),
               qv = (lapack_int)vsize(s, g);
    csub_real *Agg = s->dense + s->off[g], *B1 = Agg + (size_t)m * m;
    csub_real *y = B1 + (size_t)pu * m + (size_t)m * qv;
    const csub_index *mem = s->gmem + s->gstart[g], *U = s->uidx + s->ustart[g];
    for (lapack_int l = 0; l < m; l++) y[l] = b[mem[l]];
    LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', m, 1, Agg, m, s->ipiv + s->gstart[g], y, m);
    for (lapack_int l = 0; l < m; l++) {
      csub_real yl = y[l];
      if (yl == 0) continue;
      for (lapack_int a = 0; a < pu; a++) b[s->kept_of[U[a]]] -= B1[a + (size_t)pu * l] * yl;
    }
  }
  for (csub_index i = 0; i < s->nk; i++) s->work[i] = b[s->kept_of[i]];
  int rc = s->dd ? csub_klu_dd_solve(s->dd, s->work) : csub_klu_solve(s->klu, s->work, 1);
  if (rc) return rc;
  /* x_g = y_g − X x_V */
  for (csub_index g = 0; g < s->ng; g++) {
    lapack_int m = (lapack_int)gsize(s, g), pu = (lapack_int)usize(s, g),
               qv = (lapack_int)vsize(s, g);
    const csub_real *X = s->dense + s->off[g] + (size_t)m * m + (size_t)pu * m;
    const csub_real *y = X + (size_t)m * qv;
    const csub_index *mem = s->gmem + s->gstart[g], *V = s->vidx + s->vstart[g];
    for (lapack_int l = 0; l < m; l++) {
      csub_real t = y[l];
      for (lapack_int c = 0; c < qv; c++) t -= X[l + (size_t)m * c] * s->work[V[c]];
      b[mem[l]] = t;
    }
  }
  for (csub_index i = 0; i < s->nk; i++) b[s->kept_of[i]] = s->work[i];
  return CSUB_OK;
}

int csub_klu_schur_det_sign(const csub_klu_schur *s, int *sign, double *log_abs_det)
{
  if (s == NULL || sign == NULL || !s->factored) return CSUB_EINVAL;
  int sg = 0;
  int rc = s->dd ? csub_klu_dd_det_sign(s->dd, &sg, log_abs_det)
                 : csub_klu_det_sign(s->klu, &sg, log_abs_det);
  if (rc) return rc;
  *sign = sg * s->sign_local;
  if (log_abs_det) *log_abs_det += s->lad_local;
  return CSUB_OK;
}

void csub_klu_schur_get_stats(const csub_klu_schur *s, csub_klu_stats *stats)
{
  if (s && stats) {
    if (s->dd)
      csub_klu_dd_get_stats(s->dd, stats);
    else
      csub_klu_get_stats(s->klu, stats);
  }
}

int csub_klu_schur_split(csub_klu_schur *s, int threads, csub_index min_size)
{
  if (s == NULL) return CSUB_EINVAL;
  if (s->dd) return CSUB_OK;
  return csub_klu_dd_create(s->ctx, s->S, threads, min_size, &s->dd);
}

csub_index csub_klu_schur_separator_size(const csub_klu_schur *s)
{
  return s ? csub_klu_dd_separator_size(s->dd) : 0;
}

void csub_klu_schur_set_worker(csub_klu_schur *s, struct csub_worker *w)
{
  if (s) csub_klu_dd_set_worker(s->dd, w);
}
