/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A reduced substructure in new coordinates q = E Φ q' (csub_reduced_transform): the
 * energy tensors, mass and couplings transformed once, so that an evaluation in the new
 * coordinates costs O(k³) instead of O(n³) plus two basis changes. */
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* Y = X ×_mode Φ for X of dims [pre × n × post] (column-major): Y is [pre × k × post],
 * Y(p, a, r) = Σ_i X(p, i, r) Φ(i, a); Φ n × k column-major, NULL = identity (k = n). */
static void mode_product(const csub_real *X, size_t pre, int n, size_t post, const csub_real *Phi,
                         int k, csub_real *Y)
{
  if (Phi == NULL) {
    memcpy(Y, X, pre * (size_t)n * post * sizeof *Y);
    return;
  }
  for (size_t r = 0; r < post; r++)
    for (int a = 0; a < k; a++) {
      csub_real *y = Y + pre * ((size_t)a + (size_t)k * r);
      memset(y, 0, pre * sizeof *y);
      for (int i = 0; i < n; i++) {
        const csub_real phi = Phi[(size_t)i + (size_t)n * a];
        if (phi == 0) continue;
        const csub_real *x = X + pre * ((size_t)i + (size_t)n * r);
        for (size_t p = 0; p < pre; p++) y[p] += phi * x[p];
      }
    }
}

/* The block of the order-`rank` tensor X (every mode of length n0) at indices ≥ first,
 * then Φ applied to every mode: Y has k^rank entries. `t1`, `t2` scratch of n^rank reals
 * (n = n0 − first). Modes listed in `skip` (a bit per mode) keep their full length
 * `len_skip` and are neither restricted nor transformed (the stress index of R). */
static void transform_tensor(const csub_real *X, int n0, int rank, unsigned skip, int len_skip,
                             int first, const csub_real *Phi, int k, csub_real *t1, csub_real *t2,
                             csub_real *Y)
{
  int n = n0 - first, len[4], full[4];
  size_t total = 1;
  for (int d = 0; d < rank; d++) {
    full[d] = (skip >> d & 1) ? len_skip : n0;
    len[d] = (skip >> d & 1) ? len_skip : n;
    total *= (size_t)len[d];
  }
  /* restriction: t1(i_0, …) = X(first + i_0, …) on the transformed modes */
  for (size_t e = 0; e < total; e++) {
    size_t rest = e, src = 0, stride = 1;
    for (int d = 0; d < rank; d++) {
      size_t i = rest % (size_t)len[d];
      rest /= (size_t)len[d];
      src += stride * (i + ((skip >> d & 1) ? 0 : (size_t)first));
      stride *= (size_t)full[d];
    }
    t1[e] = X[src];
  }
  if (Phi == NULL) { /* the restriction is the result */
    memcpy(Y, t1, total * sizeof *Y);
    return;
  }
  /* one mode product per transformed mode: lengths n → k */
  const csub_real *in = t1;
  csub_real *out = t2;
  for (int d = 0; d < rank; d++) {
    if (skip >> d & 1) continue;
    size_t pre = 1, post = 1;
    for (int e = 0; e < d; e++) pre *= (size_t)len[e];
    for (int e = d + 1; e < rank; e++) post *= (size_t)len[e];
    mode_product(in, pre, n, post, Phi, k, out);
    len[d] = k;
    in = out;
    out = out == t2 ? t1 : t2;
  }
  size_t nout = 1;
  for (int d = 0; d < rank; d++) nout *= (size_t)len[d];
  memcpy(Y, in, nout * sizeof *Y);
}

int csub_reduced_transform(csub_context *ctx, const csub_reduced *red, int first, int k,
                           const csub_real *Phi, csub_reduced **out)
{
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (red == NULL || first < 0 || first >= red->n) return CSUB_EINVAL;
  const int n0 = red->n, n = n0 - first, m = red->n_sigma;
  if (Phi == NULL) k = n;
  if (k < 1 || k > n) return CSUB_EINVAL;
  csub_reduced *r = NULL;
  int rc = red_alloc(ctx, red->N, k, &r);
  if (rc) return rc;
  /* scratch for the largest tensor: n⁴ (CONDENSED), n² m (SPLIT) or n³ */
  size_t big = (size_t)n * n * n;
  if (red->T4) big *= (size_t)n;
  if (red->R && (size_t)n * n * m > big) big = (size_t)n * n * m;
  if ((size_t)6 * n > big) big = (size_t)6 * n; /* the coupling */
  csub_real *t1 = malloc(big * sizeof *t1), *t2 = malloc(big * sizeof *t2);
  if (!t1 || !t2) {
    rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: transform scratch for %d coordinates", n);
    goto fail;
  }
  r->stress = red->stress;
  r->n_frame = 0;
  r->n_points = red->n_points;
  r->n_elements = red->n_elements;
  r->tensor_asymmetry = red->tensor_asymmetry;
  memcpy(r->rigid_mass, red->rigid_mass, sizeof r->rigid_mass);
  memcpy(r->rigid_mask, red->rigid_mask, sizeof r->rigid_mask);
  if (Phi == NULL) memcpy(r->info, red->info + first, (size_t)k * sizeof *r->info);
  /* Ψ' = Ψ_e Φ: the fe columns N are the "pre" dimension of a mode product */
  mode_product(red->psi + (size_t)red->N * first, (size_t)red->N, n, 1, Phi, k, r->psi);
  transform_tensor(red->alin, n0, 2, 0, 0, first, Phi, k, t1, t2, r->alin);
  transform_tensor(red->mass, n0, 2, 0, 0, first, Phi, k, t1, t2, r->mass);
  transform_tensor(red->T, n0, 3, 0, 0, first, Phi, k, t1, t2, r->T);
  /* vectors and the n × 6 coupling: a rank-1 / rank-2 tensor with the 6 columns kept */
  transform_tensor(red->load, n0, 1, 0, 0, first, Phi, k, t1, t2, r->load);
  transform_tensor(red->coupling, n0, 2, 2u, 6, first, Phi, k, t1, t2, r->coupling);
  if (red->T4) {
    r->T4 = malloc((size_t)k * k * k * k * sizeof *r->T4);
    if (r->T4 == NULL) {
      rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: quartic tensor of %d coordinates", k);
      goto fail;
    }
    transform_tensor(red->T4, n0, 4, 0, 0, first, Phi, k, t1, t2, r->T4);
    if (red->T4p && (rc = red_quartic_pairs(r)) != CSUB_OK) goto fail;
  }
  if (red->R && m > 0) { /* R[i + n a + n m j]: modes i, j transformed, the stress index a kept */
    r->n_sigma = m;
    r->R = malloc((size_t)k * m * k * sizeof *r->R);
    if (r->R == NULL) {
      rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: split tensor of %d coordinates", k);
      goto fail;
    }
    transform_tensor(red->R, n0, 3, 2u, m, first, Phi, k, t1, t2, r->R);
  }
  free(t1);
  free(t2);
  *out = r;
  return CSUB_OK;
fail:
  free(t1);
  free(t2);
  csub_reduced_free(&r);
  return rc;
}
