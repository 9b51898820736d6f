/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU on two substructures at once: a vertex separator, two bordered KLU factors on two
 * threads, and the dense Schur complement of the separator. */
#include <stdlib.h>
#include <string.h>

#include <amd.h>
#include <lapacke.h>

#include "core/worker.h"
#include "corosub/sparse.h"
#include "la/klu_border.h"
#include "la/klu_dd_worker.h"
#include "la/lu_det.h"

/*
 * The unknowns are split into two parts 1, 2 and a separator Γ that no entry of A
 * crosses (A_12 = A_21 = 0). Each part is factored with Γ as its border:
 *
 *   B_1 = [A_11 A_1Γ; A_Γ1 A_ΓΓ],   B_2 = [A_22 A_2Γ; A_Γ2 c I],
 *
 * whose trailing Schur complements T_i (csub_klu_trailing_schur) give the global one,
 * S = A_ΓΓ − Σ A_Γi A_ii⁻¹ A_iΓ = T_1 + T_2 − c I. c = −max|diag A_ΓΓ| keeps T_2 away
 * from singular (X_2 = A_Γ2 A_22⁻¹ A_2Γ is a condensed stiffness, T_2 = cI − X_2).
 * A solve (docs/la.md "Two-substructure KLU") is one sweep through each factor, split at
 * the border (csub_klu_border_forward / _backward):
 *   forward with [b_i; 0]:  g_i = A_Γi A_ii⁻¹ b_i   (L's leading columns),
 *   S x_Γ = b_Γ − g_1 − g_2,
 *   backward with x_Γ:      x_i = A_ii⁻¹ (b_i − A_iΓ x_Γ)   (U's columns).
 * Part 2 runs on a worker thread during factorizations and both solve sweeps; with one
 * thread the same operations run in turn, so the results do not depend on the threads.
 */

enum { DD_FACTOR, DD_SWEEP1, DD_SWEEP2 };

typedef struct dd_part {
  csub_index ni, nb; /* interior unknowns, ni + m */
  csub_index *glob;  /* [ni] A's index of interior unknown (in B's order) */
  csub_sparse *B;    /* bordered matrix */
  csub_index *src;   /* [nnz(B)] A's value index, -1: the shift c on B_2's diagonal */
  csub_klu *klu;
  csub_real *T;    /* [m·m] trailing Schur complement of B */
  csub_real *w;    /* [nb] the forward sweep, kept for the backward one */
  csub_real *p;    /* [ni] b_i in B's order, then x_i */
  csub_real *g;    /* [m] g_i = A_Γi A_ii⁻¹ b_i */
  csub_real *work; /* [m] */
  int crossed;     /* the last factorization's pivots crossed the border (T not available) */
} dd_part;

struct csub_klu_dd {
  csub_context *ctx;
  csub_index n, m, nnz;
  csub_index *gam;  /* [m] A's index of separator unknown */
  csub_index *diag; /* [m] A's value index of A_ΓΓ(j,j), -1 if not stored */
  dd_part part[2];
  csub_real c;  /* shift of B_2's border block */
  csub_real *S; /* [m·m] LU of the separator's Schur complement */
  lapack_int *piv;
  csub_real *xg;        /* [m] */
  const csub_sparse *A; /* the matrix of the current factorization job */
  csub_real *b;         /* the vector of the current solve job */
  csub_worker *worker;  /* runs part 2 (NULL: both parts in turn) */
  int job;              /* the job of run_both */
  int rc2;              /* the second part's status in the last run_both */
  int factored;         /* the last csub_klu_dd_factor succeeded */
};

/* ------------------------------------------------------------------ separator */

/* Breadth-first levels from `start` over A's (structurally symmetric) pattern;
 * returns the number of levels, level[v] = -1 for unreached unknowns. */
static csub_index bfs_levels(const csub_sparse *A, csub_index start, csub_index *level,
                             csub_index *queue, csub_index *last)
{
  for (csub_index v = 0; v < A->ncols; v++) level[v] = -1;
  csub_index head = 0, tail = 0, depth = 0;
  level[start] = 0;
  queue[tail++] = start;
  while (head < tail) {
    csub_index v = queue[head++];
    if (level[v] + 1 > depth) depth = level[v] + 1;
    for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++) {
      csub_index u = A->rowind[k];
      if (level[u] < 0) {
        level[u] = level[v] + 1;
        queue[tail++] = u;
      }
    }
  }
  *last = queue[tail - 1];
  return depth;
}

/* part[v] = 0, 1 or 2 (separator): the level that best halves the unknowns, then
 * separator unknowns without a neighbour on one side moved to the other side. */
static csub_index find_separator(const csub_sparse *A, unsigned char *part, csub_index *level,
                                 csub_index *queue)
{
  csub_index n = A->ncols, far = 0, far2 = 0;
  bfs_levels(A, 0, level, queue, &far);
  csub_index depth = bfs_levels(A, far, level, queue, &far2);
  if (depth < 3) return -1;
  csub_index *count = calloc((size_t)depth + 1, sizeof *count);
  if (count == NULL) return -2;
  for (csub_index v = 0; v < n; v++)
    if (level[v] >= 0) count[level[v]]++;
  csub_index best = -1, below = 0, best_gap = n + 1;
  for (csub_index d = 1; d + 1 < depth; d++) {
    below += count[d - 1];
    csub_index above = n - below - count[d];
    csub_index gap = below > above ? below - above : above - below;
    if (gap < best_gap) best_gap = gap, best = d;
  }
  free(count);
  for (csub_index v = 0; v < n; v++)
    part[v] = level[v] < 0 || level[v] > best ? 1 : level[v] < best ? 0 : 2;
  for (int side = 0; side < 2; side++)
    for (csub_index v = 0; v < n; v++) {
      if (part[v] != 2) continue;
      int touches = 0; /* a neighbour in the other part */
      for (csub_index k = A->colptr[v]; k < A->colptr[v + 1] && !touches; k++)
        touches = part[A->rowind[k]] == 1 - side;
      if (!touches) part[v] = (unsigned char)side;
    }
  csub_index m = 0;
  for (csub_index v = 0; v < n; v++) m += part[v] == 2;
  return m;
}

/* AMD order of part p's interior (local index of each unknown in *loc, -1 elsewhere). */
static int order_interior(const csub_sparse *A, const unsigned char *part, int p, csub_index ni,
                          csub_index *loc, csub_index *glob)
{
  csub_index n = A->ncols, cnt = 0, nz = 0;
  for (csub_index v = 0; v < n; v++) loc[v] = part[v] == p ? cnt++ : -1;
  for (csub_index v = 0; v < n; v++)
    if (part[v] == p)
      for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++) nz += loc[A->rowind[k]] >= 0;
  int *Ap = malloc(((size_t)ni + 1) * sizeof *Ap), *Ai = malloc(((size_t)nz + 1) * sizeof *Ai);
  int *P = malloc(((size_t)ni + 1) * sizeof *P);
  int rc = CSUB_ENOMEM;
  if (Ap && Ai && P) {
    csub_index c = 0, q = 0;
    for (csub_index v = 0; v < n; v++) {
      if (part[v] != p) continue;
      Ap[c++] = (int)q;
      for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++)
        if (loc[A->rowind[k]] >= 0) Ai[q++] = (int)loc[A->rowind[k]];
    }
    Ap[c] = (int)q;
    double control[AMD_CONTROL], info[AMD_INFO];
    amd_defaults(control);
    int st = amd_order((int)ni, Ap, Ai, P, control, info);
    rc = st == AMD_OK || st == AMD_OK_BUT_JUMBLED ? CSUB_OK : CSUB_ESOLVER;
    if (rc == CSUB_OK) {
      /* glob[position] = A's index; loc[A index] = position */
      csub_index *byloc = malloc(((size_t)ni + 1) * sizeof *byloc);
      if (byloc == NULL)
        rc = CSUB_ENOMEM;
      else {
        csub_index i = 0;
        for (csub_index v = 0; v < n; v++)
          if (part[v] == p) byloc[i++] = v;
        for (csub_index pos = 0; pos < ni; pos++) {
          glob[pos] = byloc[P[pos]];
          loc[glob[pos]] = pos;
        }
        free(byloc);
      }
    }
  }
  free(Ap);
  free(Ai);
  free(P);
  return rc;
}

/* B_p's pattern (interior in AMD order, then Γ) and the map of its values to A's. */
static int build_bordered(csub_klu_dd *dd, const csub_sparse *A, int p, const csub_index *loc,
                          const csub_index *gpos)
{
  dd_part *P = &dd->part[p];
  csub_index nb = P->nb, ni = P->ni, n = A->ncols;
  /* local index of A's unknown v in B_p: interior loc[v] if in part p, ni + gpos[v] on Γ */
  csub_index *bl = malloc((size_t)n * sizeof *bl);
  csub_index *cp = calloc((size_t)nb + 1, sizeof *cp), *ri = NULL;
  int rc = CSUB_ENOMEM;
  if (bl == NULL || cp == NULL) goto done;
  for (csub_index v = 0; v < n; v++) bl[v] = gpos[v] >= 0 ? ni + gpos[v] : loc[v];
  /* the interior and border columns restricted to B_p's rows; on B_2 the border block
   * is replaced by its diagonal (the shift c) */
  for (int pass = 0; pass < 2; pass++) {
    csub_index q = 0;
    for (csub_index j = 0; j < nb; j++) {
      csub_index v = j < ni ? P->glob[j] : dd->gam[j - ni], start = q;
      int shifted = p == 1 && j >= ni;
      cp[j] = q;
      for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++) {
        csub_index lr = bl[A->rowind[k]];
        if (lr < 0 || (shifted && lr >= ni)) continue;
        if (pass == 1) ri[q] = lr, P->src[q] = k;
        q++;
      }
      if (shifted) {
        if (pass == 1) ri[q] = j, P->src[q] = -1;
        q++;
      }
      if (pass == 1) /* rows ascending: insertion sort (columns are short) */
        for (csub_index a = start + 1; a < q; a++) {
          csub_index r = ri[a], sk = P->src[a], b = a;
          for (; b > start && ri[b - 1] > r; b--) ri[b] = ri[b - 1], P->src[b] = P->src[b - 1];
          ri[b] = r;
          P->src[b] = sk;
        }
    }
    cp[nb] = q;
    if (pass == 0) {
      ri = malloc(((size_t)q + 1) * sizeof *ri);
      P->src = malloc(((size_t)q + 1) * sizeof *P->src);
      if (ri == NULL || P->src == NULL) goto done;
    }
  }
  rc = csub_sparse_create_csc(dd->ctx, nb, nb, cp, ri, NULL, &P->B);
done:
  free(bl);
  free(cp);
  free(ri);
  return rc;
}

/* Every entry of A within a part or touching Γ (none between parts 0 and 1). */
static int separates(const csub_sparse *A, const unsigned char *part)
{
  for (csub_index v = 0; v < A->ncols; v++)
    for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++) {
      unsigned char a = part[v], b = part[A->rowind[k]];
      if (a != 2 && b != 2 && a != b) return 0;
    }
  return 1;
}

/* ------------------------------------------------------------------ jobs */

static int part_factor(csub_klu_dd *dd, int p)
{
  dd_part *P = &dd->part[p];
  const csub_real *ax = dd->A->values;
  csub_index nnz = P->B->nnz;
  for (csub_index q = 0; q < nnz; q++) P->B->values[q] = P->src[q] >= 0 ? ax[P->src[q]] : dd->c;
  int rc = csub_klu_factor(P->klu, P->B);
  /* A pivot row that crossed the border leaves no trailing Schur complement: not a failure
   * of the matrix, but of the split (the caller falls back to one KLU). */
  P->crossed = rc == CSUB_OK && csub_klu_border_crossed(P->klu, dd->m) == 1;
  if (rc == CSUB_OK && !P->crossed) rc = csub_klu_trailing_schur(P->klu, dd->m, P->T, P->work);
  return rc;
}

/* Forward sweep of B_i with [b_i; 0]: g_i = A_Γi A_ii⁻¹ b_i (w keeps the sweep). */
static int part_sweep1(csub_klu_dd *dd, int p)
{
  dd_part *P = &dd->part[p];
  csub_index ni = P->ni;
  for (csub_index i = 0; i < ni; i++) P->p[i] = dd->b[P->glob[i]];
  return csub_klu_border_forward(P->klu, dd->m, P->p, P->w, P->g);
}

/* Backward sweep of B_i with the border at x_Γ: x_i = A_ii⁻¹ (b_i − A_iΓ x_Γ). */
static int part_sweep2(csub_klu_dd *dd, int p)
{
  dd_part *P = &dd->part[p];
  int rc = csub_klu_border_backward(P->klu, dd->m, P->w, dd->xg, P->p);
  if (rc) return rc;
  for (csub_index i = 0; i < P->ni; i++) dd->b[P->glob[i]] = P->p[i];
  return CSUB_OK;
}

static int run_job(csub_klu_dd *dd, int job, int p)
{
  switch (job) {
  case DD_FACTOR:
    return part_factor(dd, p);
  case DD_SWEEP1:
    return part_sweep1(dd, p);
  case DD_SWEEP2:
    return part_sweep2(dd, p);
  default:
    return CSUB_OK;
  }
}

static int part2_job(void *arg)
{
  csub_klu_dd *dd = arg;
  return run_job(dd, dd->job, 1);
}

/* Part 2 on the worker (or in turn), part 1 here; the first failure wins. */
static int run_both(csub_klu_dd *dd, int job)
{
  dd->job = job;
  csub_worker_start(dd->worker, part2_job, dd);
  int rc = run_job(dd, job, 0);
  int rc2 = csub_worker_wait(dd->worker);
  dd->rc2 = rc2;
  return rc ? rc : rc2;
}

/* ------------------------------------------------------------------ public */

void csub_klu_dd_free(csub_klu_dd **ddp)
{
  if (ddp == NULL || *ddp == NULL) return;
  csub_klu_dd *dd = *ddp;
  csub_worker_free(&dd->worker);
  for (int p = 0; p < 2; p++) {
    dd_part *P = &dd->part[p];
    free(P->glob);
    csub_sparse_free(&P->B);
    free(P->src);
    csub_klu_free(&P->klu);
    free(P->T);
    free(P->w);
    free(P->p);
    free(P->g);
    free(P->work);
  }
  free(dd->gam);
  free(dd->diag);
  free(dd->S);
  free(dd->piv);
  free(dd->xg);
  free(dd);
  *ddp = NULL;
}

int csub_klu_dd_create(csub_context *ctx, const csub_sparse *A, int threads, csub_index min_size,
                       csub_klu_dd **out)
{
  if (out == NULL || A == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "klu_dd_create: NULL argument");
  *out = NULL;
  if (A->nrows != A->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "klu_dd_create: matrix is %lld x %lld, need square",
                      (long long)A->nrows, (long long)A->ncols);
  csub_index n = A->ncols;
  if (n < min_size || n < 16) return CSUB_OK;
  unsigned char *part = malloc((size_t)n);
  csub_index *level = malloc((size_t)n * sizeof *level), *queue = malloc((size_t)n * sizeof *queue);
  csub_klu_dd *dd = calloc(1, sizeof *dd);
  int rc = CSUB_ENOMEM;
  if (!part || !level || !queue || !dd) goto done;
  csub_index m = find_separator(A, part, level, queue);
  if (m == -2) goto done;
  csub_index n0 = 0, n1 = 0;
  for (csub_index v = 0; v < n; v++) n0 += part[v] == 0, n1 += part[v] == 1;
  /* worth it only with a thin separator and two comparable parts */
  if (m < 1 || m > n / 8 || n0 < n / 4 || n1 < n / 4 || !separates(A, part)) {
    rc = CSUB_OK;
    goto done;
  }
  dd->ctx = ctx;
  dd->n = n;
  dd->m = m;
  dd->nnz = A->nnz;
  dd->gam = malloc((size_t)m * sizeof *dd->gam);
  dd->diag = malloc((size_t)m * sizeof *dd->diag);
  dd->S = malloc((size_t)m * (size_t)m * sizeof *dd->S);
  dd->piv = malloc((size_t)m * sizeof *dd->piv);
  dd->xg = malloc((size_t)m * sizeof *dd->xg);
  if (!dd->gam || !dd->diag || !dd->S || !dd->piv || !dd->xg) goto done;
  /* queue doubles as gpos: Γ position of each unknown, -1 elsewhere */
  csub_index *gpos = queue, g = 0;
  for (csub_index v = 0; v < n; v++) {
    gpos[v] = part[v] == 2 ? g : -1;
    if (part[v] == 2) dd->gam[g++] = v;
  }
  for (csub_index a = 0; a < m; a++) {
    csub_index v = dd->gam[a];
    dd->diag[a] = -1;
    for (csub_index k = A->colptr[v]; k < A->colptr[v + 1]; k++)
      if (A->rowind[k] == v) dd->diag[a] = k;
  }
  for (int p = 0; p < 2; p++) {
    dd_part *P = &dd->part[p];
    P->ni = p == 0 ? n0 : n1;
    P->nb = P->ni + m;
    P->glob = malloc(((size_t)P->ni + 1) * sizeof *P->glob);
    P->T = malloc((size_t)m * (size_t)m * sizeof *P->T);
    P->w = malloc((size_t)P->nb * sizeof *P->w);
    P->p = malloc(((size_t)P->ni + 1) * sizeof *P->p);
    P->g = malloc((size_t)m * sizeof *P->g);
    P->work = malloc((size_t)m * sizeof *P->work);
    if (!P->glob || !P->T || !P->w || !P->p || !P->g || !P->work) goto done;
    /* level doubles as the interior's local index */
    if ((rc = order_interior(A, part, p, P->ni, level, P->glob)) != CSUB_OK) {
      if (rc == CSUB_ESOLVER) CSUB_ERROR(ctx, rc, "klu_dd_create: AMD ordering failed");
      goto done;
    }
    if ((rc = build_bordered(dd, A, p, level, gpos)) != CSUB_OK) goto done;
    /* the second block runs on the worker: its KLU reports nothing itself (one context,
     * one message buffer); csub_klu_dd_factor reports its failures from this thread */
    rc = csub_klu_create_ordered(p == 0 ? ctx : NULL, P->B, CSUB_KLU_ORDERING_GIVEN, &P->klu);
    if (rc) goto done;
  }
  if (threads >= 2 && csub_worker_create(&dd->worker) == CSUB_ENOMEM) {
    rc = CSUB_ENOMEM;
    goto done;
  } /* no thread: both parts in turn */
  *out = dd;
  dd = NULL;
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "klu_dd_create: out of memory");
  csub_klu_dd_free(&dd);
  free(part);
  free(level);
  free(queue);
  return rc;
}

csub_index csub_klu_dd_separator_size(const csub_klu_dd *dd) { return dd ? dd->m : 0; }

int csub_klu_dd_factor(csub_klu_dd *dd, const csub_sparse *A, int *crossed)
{
  if (dd == NULL || A == NULL || crossed == NULL) return CSUB_EINVAL;
  *crossed = 0;
  if (A->ncols != dd->n || A->nnz != dd->nnz)
    return CSUB_ERROR(dd->ctx, CSUB_EINPUT, "klu_dd_factor: pattern differs from the analyzed one");
  csub_real cmax = 0;
  for (csub_index a = 0; a < dd->m; a++) {
    csub_real v = dd->diag[a] >= 0 ? A->values[dd->diag[a]] : 0;
    if (v < 0) v = -v;
    if (v > cmax) cmax = v;
  }
  dd->c = cmax > 0 ? -cmax : -1.0;
  dd->factored = 0;
  dd->A = A;
  int rc = run_both(dd, DD_FACTOR);
  dd->A = NULL;
  if (rc && rc == dd->rc2)
    return CSUB_ERROR(dd->ctx, rc, "klu_dd_factor: the second block (%lld of %lld unknowns) %s",
                      (long long)dd->part[1].ni, (long long)dd->n,
                      rc == CSUB_ESINGULAR ? "is singular" : csub_strerror(rc));
  if (rc) return rc;
  if (dd->part[0].crossed || dd->part[1].crossed) {
    *crossed = 1;
    return CSUB_OK;
  }
  csub_index m = dd->m;
  size_t mm = (size_t)m * (size_t)m;
  for (size_t q = 0; q < mm; q++) dd->S[q] = dd->part[0].T[q] + dd->part[1].T[q];
  for (csub_index a = 0; a < m; a++) dd->S[(size_t)a * (size_t)m + (size_t)a] -= dd->c;
  lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)m, dd->S,
                                        (lapack_int)m, dd->piv);
  if (info != 0)
    return CSUB_ERROR(
        dd->ctx, CSUB_ESINGULAR,
        "klu_dd_factor: the separator's Schur complement is singular (pivot %d of %lld)", (int)info,
        (long long)m);
  dd->factored = 1;
  return CSUB_OK;
}

/* det A = det A_11 · det A_22 · det S_Γ (A symmetrically permuted to [part 1, part 2, Γ]:
 * the sign is unchanged); det A_ii from the leading block of B_i's factor. */
int csub_klu_dd_det_sign(const csub_klu_dd *dd, int *sign, double *log_abs_det)
{
  if (dd == NULL || sign == NULL || !dd->factored) return CSUB_EINVAL;
  int s = 1;
  double lad = 0;
  for (int p = 0; p < 2; p++) {
    int sp = 0;
    double lp = 0;
    int rc = csub_klu_border_det_sign(dd->part[p].klu, dd->m, &sp, &lp);
    if (rc) return rc;
    s *= sp;
    lad += lp;
  }
  csub_lu_det_update((lapack_int)dd->m, dd->S, dd->piv, &s, &lad);
  *sign = s;
  if (log_abs_det) *log_abs_det = lad;
  return CSUB_OK;
}

int csub_klu_dd_solve(csub_klu_dd *dd, csub_real *b)
{
  if (dd == NULL || b == NULL) return CSUB_EINVAL;
  dd->b = b;
  int rc = run_both(dd, DD_SWEEP1);
  if (rc == CSUB_OK) {
    csub_index m = dd->m;
    for (csub_index a = 0; a < m; a++)
      dd->xg[a] = b[dd->gam[a]] - dd->part[0].g[a] - dd->part[1].g[a];
    lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)m, 1, dd->S,
                                          (lapack_int)m, dd->piv, dd->xg, (lapack_int)m);
    rc = info == 0 ? CSUB_OK : CSUB_ESOLVER;
  }
  if (rc == CSUB_OK) rc = run_both(dd, DD_SWEEP2);
  if (rc == CSUB_OK)
    for (csub_index a = 0; a < dd->m; a++) b[dd->gam[a]] = dd->xg[a];
  dd->b = NULL;
  return rc;
}

void csub_klu_dd_get_stats(const csub_klu_dd *dd, csub_klu_stats *stats)
{
  if (dd && stats) csub_klu_get_stats(dd->part[0].klu, stats);
}

void csub_klu_dd_set_worker(csub_klu_dd *dd, struct csub_worker *w)
{
  if (dd == NULL) return;
  csub_worker_free(&dd->worker);
  dd->worker = csub_worker_share(w);
}
