/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced substructure object: storage, accessors and the O(n³) evaluation
 * of the reduced cubic (or condensed quartic) energy, force and tangent (seed Eqs. 13,
 * 15, 21). */
#define _POSIX_C_SOURCE 200809L
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

int red_alloc(csub_context *ctx, csub_index N, int n, csub_reduced **out)
{
  *out = NULL;
  if (N < 1 || n < 1) return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: empty basis (%d modes)", n);
  csub_reduced *r = calloc(1, sizeof *r);
  if (r == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: object");
  size_t nn = (size_t)n * (size_t)n;
  r->ctx = ctx;
  r->n = n;
  r->N = N;
  r->stress = CSUB_STRESS_TIED;
  r->info = calloc((size_t)n, sizeof *r->info);
  r->psi = calloc((size_t)N * (size_t)n, sizeof *r->psi);
  r->alin = calloc(nn, sizeof *r->alin);
  r->T = calloc(nn * (size_t)n, sizeof *r->T);
  r->mass = calloc(nn, sizeof *r->mass);
  r->load = calloc((size_t)n, sizeof *r->load);
  r->coupling = calloc((size_t)n * 6, sizeof *r->coupling);
  if (!r->info || !r->psi || !r->alin || !r->T || !r->mass || !r->load || !r->coupling) {
    csub_reduced_free(&r);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: arrays for %d modes of %lld unknowns", n,
                      (long long)N);
  }
  for (int i = 0; i < n; i++) {
    r->info[i].kind = CSUB_MODE_CUSTOM;
    r->info[i].point = -1;
    r->info[i].dof = -1;
  }
  *out = r;
  return CSUB_OK;
}

void csub_reduced_free(csub_reduced **red)
{
  if (red == NULL || *red == NULL) return;
  csub_reduced *r = *red;
  free(r->info);
  free(r->psi);
  free(r->alin);
  free(r->T);
  free(r->T4);
  free(r->T4p);
  free(r->R);
  free(r->mass);
  free(r->load);
  free(r->coupling);
  free(r);
  *red = NULL;
}

int csub_reduced_size(const csub_reduced *red) { return red ? red->n : 0; }
int csub_reduced_n_frame(const csub_reduced *red) { return red ? red->n_frame : 0; }
csub_index csub_reduced_n_full(const csub_reduced *red) { return red ? red->N : 0; }
const csub_mode_info *csub_reduced_mode(const csub_reduced *red, int i)
{
  return (red && i >= 0 && i < red->n) ? &red->info[i] : NULL;
}
const csub_real *csub_reduced_basis(const csub_reduced *red) { return red ? red->psi : NULL; }
const csub_real *csub_reduced_linear(const csub_reduced *red) { return red ? red->alin : NULL; }
const csub_real *csub_reduced_tensor(const csub_reduced *red) { return red ? red->T : NULL; }
const csub_real *csub_reduced_quartic(const csub_reduced *red) { return red ? red->T4 : NULL; }
csub_reduce_stress csub_reduced_stress_kind(const csub_reduced *red)
{
  return red ? red->stress : CSUB_STRESS_TIED;
}
const char *csub_reduce_stress_name(int stress)
{
  static const char *const names[] = {"condensed", "tied", "split"};
  return stress >= 0 && stress < 3 ? names[stress] : "?";
}

const char *csub_stress_pairs_name(int pairs)
{
  static const char *const names[] = {"auto", "none", "constraint"};
  return pairs >= 0 && pairs < 3 ? names[pairs] : "?";
}

int csub_reduced_stress_dim(const csub_reduced *red)
{
  return red && red->stress == CSUB_STRESS_SPLIT ? red->n_sigma : 0;
}
const csub_real *csub_reduced_mass(const csub_reduced *red) { return red ? red->mass : NULL; }
const csub_real *csub_reduced_load_vector(const csub_reduced *red)
{
  return red ? red->load : NULL;
}
csub_index csub_reduced_work_size(const csub_reduced *red)
{
  if (!red) return 0;
  const csub_index n = red->n;
  if (red->T4) return n * n * n + 2 * n * n;
  if (red->R) return n * n + n * (csub_index)red->n_sigma + red->n_sigma;
  return n * n;
}

void csub_reduced_rigid_coupling(const csub_reduced *red, const csub_real **C,
                                 const csub_real **rigid_mass, const int **mask)
{
  if (C) *C = red ? red->coupling : NULL;
  if (rigid_mass) *rigid_mass = red ? red->rigid_mass : NULL;
  if (mask) *mask = red ? red->rigid_mask : NULL;
}

const char *csub_mode_kind_name(csub_mode_kind kind)
{
  switch (kind) {
  case CSUB_MODE_FRAME:
    return "frame";
  case CSUB_MODE_CONSTRAINT:
    return "constraint";
  case CSUB_MODE_NATURAL:
    return "natural";
  case CSUB_MODE_STATIC:
    return "static";
  case CSUB_MODE_DERIVATIVE:
    return "derivative";
  case CSUB_MODE_CUSTOM:
    return "custom";
  case CSUB_MODE_STRESS:
    return "stress";
  case CSUB_MODE_CRITICAL:
    return "critical";
  }
  return "unknown";
}

static int finite_vector(int n, const csub_real *q)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(q[i])) return 0;
  return 1;
}

/* B(q) = Σ_j q_j T_·j· : one matrix-vector product with T seen as n² × n. */
static void contract(const csub_reduced *r, const csub_real *q, csub_real *B)
{
  const int n = r->n, nn = n * n;
  cblas_dgemv(CblasColMajor, CblasNoTrans, nn, n, 1.0, r->T, nn, q, 1, 0.0, B, 1);
}

/* X(q) = Σ_jl q_j q_l T4_·j·l (CONDENSED): T4 as n³ × n, then n² × n; w has n³ reals. */
static void contract4(const csub_reduced *r, const csub_real *q, csub_real *X, csub_real *w)
{
  const int n = r->n, nn = n * n, n3 = nn * n;
  cblas_dgemv(CblasColMajor, CblasNoTrans, n3, n, 1.0, r->T4, n3, q, 1, 0.0, w, 1);
  cblas_dgemv(CblasColMajor, CblasNoTrans, nn, n, 1.0, w, nn, q, 1, 0.0, X, 1);
}

/* Quartic force and energy from the pair form (red_quartic_pairs): p̃_(ab) = w_ab q_a q_b,
 * s = T4p p̃ (work: P + P reals); f += ½ Ŝ q; returns W4 = ⅛ p̃ᵀ s. */
static csub_real quartic_pairs(const csub_reduced *r, const csub_real *q, csub_real *f,
                               csub_real *work)
{
  const int n = r->n, P = n * (n + 1) / 2;
  csub_real *pt = work, *s = work + P;
  for (int b = 0; b < n; b++)
    for (int a = 0; a <= b; a++) pt[red_pair(a, b)] = (a == b ? 1.0 : 2.0) * q[a] * q[b];
  cblas_dsymv(CblasColMajor, CblasUpper, P, 1.0, r->T4p, P, pt, 1, 0.0, s, 1);
  if (f)
    for (int b = 0; b < n; b++)
      for (int a = 0; a <= b; a++) {
        csub_real sab = 0.5 * s[red_pair(a, b)];
        f[a] += sab * q[b];
        if (a != b) f[b] += sab * q[a];
      }
  return 0.125 * cblas_ddot(P, pt, 1, s, 1);
}

/* SPLIT quartic (src/reduce/split.c): Y_a = R_a q (n × m), g = ½ Yᵀq, then
 * f += Y g, K += Y Yᵀ + Σ_a g_a R_a, W4 = ½ gᵀg. O(m n²). */
static csub_real split_terms(const csub_reduced *r, const csub_real *q, csub_real *f, csub_real *K,
                             csub_real *Y)
{
  const int n = r->n, m = r->n_sigma;
  if (m == 0) return 0;
  csub_real *g = Y + (size_t)n * m;
  cblas_dgemv(CblasColMajor, CblasNoTrans, n * m, n, 1.0, r->R, n * m, q, 1, 0.0, Y, 1);
  cblas_dgemv(CblasColMajor, CblasTrans, n, m, 0.5, Y, n, q, 1, 0.0, g, 1);
  if (f) cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, Y, n, g, 1, 1.0, f, 1);
  if (K) {
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasTrans, n, n, m, 1.0, Y, n, Y, n, 1.0, K, n);
    for (int j = 0; j < n; j++) /* column j of Σ_a g_a R_a: the n × m slice j times g */
      cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, r->R + (size_t)n * m * j, n, g, 1, 1.0,
                  K + (size_t)n * j, 1);
  }
  return 0.5 * cblas_ddot(m, g, 1, g, 1);
}

/* f = Ā q + ½ B q [+ ⅙ X q],  K = Ā + B [+ ½ X]  (seed Eqs. 13, 15; quartic terms of the
 * condensed energy, docs/reduction.md). */
int csub_reduced_force_tangent(const csub_reduced *red, const csub_real *q, csub_real *f,
                               csub_real *K, csub_real *work)
{
  if (!red || !q || (!f && !K)) return CSUB_EINVAL;
  if ((red->T4 || red->R) && !work) return CSUB_EINVAL;
  if (!finite_vector(red->n, q)) return CSUB_ERECOVERABLE;
  const int n = red->n, nn = n * n;
  csub_real *B = K ? K : work;
  if (B == NULL) return CSUB_EINVAL;
  if (red->T4p && !K) { /* force only: the pair form, a quarter of T4's products */
    contract(red, q, B);
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 0.5, B, n, q, 1, 0.0, f, 1);
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, red->alin, n, q, 1, 1.0, f, 1);
    quartic_pairs(red, q, f, work + nn);
    return CSUB_OK;
  }
  if (red->T4) {
    csub_real *X = work + (size_t)nn * n, *Bf = X + nn;
    contract4(red, q, X, work);
    contract(red, q, B);
    if (f) { /* Bf = B + X/3 */
      for (int k = 0; k < nn; k++) Bf[k] = B[k] + X[k] / 3.0;
      cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 0.5, Bf, n, q, 1, 0.0, f, 1);
      cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, red->alin, n, q, 1, 1.0, f, 1);
    }
    if (K)
      for (int k = 0; k < nn; k++) K[k] += red->alin[k] + 0.5 * X[k];
    return CSUB_OK;
  }
  contract(red, q, B);
  if (f) { /* f = Ā q + ½ B q */
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 0.5, B, n, q, 1, 0.0, f, 1);
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, red->alin, n, q, 1, 1.0, f, 1);
  }
  if (K)
    for (int k = 0; k < nn; k++) K[k] += red->alin[k];
  if (red->R) split_terms(red, q, f, K, work + nn);
  return CSUB_OK;
}

int csub_reduced_force(const csub_reduced *red, const csub_real *q, csub_real *f, csub_real *work)
{
  if (!f || !work) return CSUB_EINVAL;
  return csub_reduced_force_tangent(red, q, f, NULL, work);
}

int csub_reduced_tangent(const csub_reduced *red, const csub_real *q, csub_real *K, csub_real *work)
{
  if (!K) return CSUB_EINVAL;
  return csub_reduced_force_tangent(red, q, NULL, K, work);
}

/* W = ½qᵀĀq + ⅙qᵀB(q)q [+ (1/24)qᵀX(q)q]  (seed Eq. 21; quartic term if condensed). */
int csub_reduced_energy(const csub_reduced *red, const csub_real *q, csub_real *W, csub_real *work)
{
  if (!red || !q || !W || !work) return CSUB_EINVAL;
  if (!finite_vector(red->n, q)) return CSUB_ERECOVERABLE;
  const int n = red->n, nn = n * n;
  csub_real *X = red->T4 && !red->T4p ? work + (size_t)nn * n : NULL, *Bq = X ? X + nn : work;
  if (X) contract4(red, q, X, work);
  contract(red, q, Bq); /* B(q) */
  csub_real e = 0;
  for (int j = 0; j < n; j++) {
    csub_real s2 = 0, s3 = 0, s4 = 0;
    for (int i = 0; i < n; i++) {
      s2 += red->alin[i + (size_t)n * j] * q[i];
      s3 += Bq[i + (size_t)n * j] * q[i];
      if (X) s4 += X[i + (size_t)n * j] * q[i];
    }
    e += q[j] * (0.5 * s2 + s3 / 6.0 + s4 / 24.0);
  }
  if (red->R) e += split_terms(red, q, NULL, NULL, work + nn);
  if (red->T4p) e += quartic_pairs(red, q, NULL, work + nn);
  *W = e;
  return CSUB_OK;
}

int csub_reduced_expand(const csub_reduced *red, const csub_real *q, csub_real *z)
{
  if (!red || !q || !z) return CSUB_EINVAL;
  cblas_dgemv(CblasColMajor, CblasNoTrans, (int)red->N, red->n, 1.0, red->psi, (int)red->N, q, 1,
              0.0, z, 1);
  return CSUB_OK;
}
