/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Canonical orientation of computed eigenvectors (natural and critical modes): the sign of
 * each and, in a cluster of equal eigenvalues, the basis of the eigenspace, fixed from the
 * vectors' components in the BODY axes of the mesh, so a rigidly placed copy of the mesh
 * (x -> o + R x) gets the placed columns R ψ of the same modes and the same coordinates q
 * mean the same state (docs/reduction.md, "Placement").
 *
 * An eigensolver returns ±φ, and any orthonormal basis of a repeated eigenspace (the two
 * bending planes of a beam with iy = iz, the cos/sin pair of a full tube). The cubic
 * energy T_ijk q_i q_j q_k is odd in each column, so two builds of the same structure that
 * differ only by round-off (a translated mesh) gave different reduced energies at the same
 * q. The rule: with d fixed pseudo-random weight fields w_1..w_d on the body components
 * (a function of the point index, the dof and j only) and F_jk = w_j · ψ_k, the cluster's
 * basis V is replaced by V Q, Q orthogonal, such that F Q is lower triangular with a
 * positive diagonal (Q = Gram–Schmidt of the rows of F). A symmetric structure cannot fix
 * the sign from its geometry (a beam turned by π about its axis is the same beam while its
 * bending mode changes sign), hence the body axes: the placement's rotation is given. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* Eigenvalues closer than this (relative) form one cluster (round-off of a repeated one). */
#define CLUSTER_TOL 1e-6

/* Weight in [-1, 1] of body component c (0..5) of point p for rule j (splitmix64). */
static csub_real weight(csub_index p, int c, int j)
{
  uint64_t z =
      (uint64_t)p * 0x9E3779B97F4A7C15ull + (uint64_t)(6 * j + c + 1) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (csub_real)(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* w_j · v with v's translation and rotation triplets turned to the body axes (Rᵀ v). */
static csub_real body_dot(const csub_fe_model *fe, const csub_real R[9], int j, const csub_real *v)
{
  const csub_index np = csub_fe_n_points(fe);
  csub_real s = 0;
  for (csub_index p = 0; p < np; p++)
    for (int t = 0; t < 6; t += 3) {
      csub_real g[3];
      for (int c = 0; c < 3; c++) {
        csub_index i = csub_fe_dof_index(fe, p, t + c);
        g[c] = i >= 0 ? v[i] : 0;
      }
      for (int c = 0; c < 3; c++) { /* body component c = Σ_r R[r][c] g_r */
        csub_real b = R[c] * g[0] + R[3 + c] * g[1] + R[6 + c] * g[2];
        s += weight(p, t + c, j) * b;
      }
    }
  return s;
}

/* Canonical basis of one cluster V (N × d, columns in place); F, Q: d × d and W: N × d
 * workspaces. Returns 0, or 1 if F was too close to singular to fix it (V kept). */
static int canon_cluster(const csub_fe_model *fe, const csub_real R[9], csub_index N, int d,
                         csub_real *V, csub_real *F, csub_real *Q, csub_real *W)
{
  for (int k = 0; k < d; k++)
    for (int j = 0; j < d; j++) F[j + (size_t)d * k] = body_dot(fe, R, j, V + (size_t)N * k);
  /* q_k = Gram–Schmidt (twice) of row k of F against q_0..q_{k-1} */
  csub_real fmax = 0;
  for (int i = 0; i < d * d; i++) fmax = fmax > fabs(F[i]) ? fmax : fabs(F[i]);
  for (int k = 0; k < d; k++) {
    csub_real *q = Q + (size_t)d * k;
    for (int i = 0; i < d; i++) q[i] = F[k + (size_t)d * i];
    for (int pass = 0; pass < 2; pass++)
      for (int l = 0; l < k; l++) {
        const csub_real *u = Q + (size_t)d * l;
        csub_real s = 0;
        for (int i = 0; i < d; i++) s += u[i] * q[i];
        for (int i = 0; i < d; i++) q[i] -= s * u[i];
      }
    csub_real nq = 0;
    for (int i = 0; i < d; i++) nq += q[i] * q[i];
    nq = sqrt(nq);
    if (!(nq > 1e-8 * fmax)) return 1;
    for (int i = 0; i < d; i++) q[i] /= nq;
  }
  /* V ← V Q */
  memset(W, 0, (size_t)N * d * sizeof *W);
  for (int k = 0; k < d; k++)
    for (int i = 0; i < d; i++) {
      const csub_real c = Q[i + (size_t)d * k], *v = V + (size_t)N * i;
      csub_real *w = W + (size_t)N * k;
      for (csub_index r = 0; r < N; r++) w[r] += c * v[r];
    }
  memcpy(V, W, (size_t)N * d * sizeof *V);
  return 0;
}

int red_canonical_modes(csub_context *ctx, const csub_fe_model *fe, const csub_real body[9], int k,
                        const csub_real *eval, csub_real *modes)
{
  static const csub_real I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const csub_real *R = body ? body : I3;
  const csub_index N = csub_fe_n_unknowns(fe);
  if (k < 1) return CSUB_OK;
  csub_real *F = malloc((size_t)k * k * sizeof *F), *Q = malloc((size_t)k * k * sizeof *Q);
  csub_real *W = malloc((size_t)N * k * sizeof *W);
  int rc = CSUB_OK;
  if (!F || !Q || !W) {
    rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: canonical modes workspace");
    goto done;
  }
  for (int a = 0; a < k;) {
    int b = a + 1; /* cluster [a, b) */
    while (b < k &&
           fabs(eval[b] - eval[b - 1]) <= CLUSTER_TOL * fmax(fabs(eval[b]), fabs(eval[b - 1])))
      b++;
    int r = canon_cluster(fe, R, N, b - a, modes + (size_t)N * a, F, Q, W);
    if (r > 0)
      csub_log(ctx, 1, "reduce: modes %d..%d: no canonical orientation (weights degenerate)", a + 1,
               b);
    else if (b - a > 1)
      csub_log(ctx, 2,
               "reduce: modes %d..%d: repeated eigenvalue, canonical basis of the "
               "eigenspace",
               a + 1, b);
    a = b;
  }
done:
  free(F), free(Q), free(W);
  return rc;
}
