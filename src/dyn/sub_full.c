/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The full finite-element substructure kind: q = z, inertia from the constant fe mass. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"
#include "corosub/sparse.h"
#include "dyn/det_sign.h"
#include "dyn/substructure.h"

typedef struct full_sub {
  csub_context *ctx;
  csub_fe_model *fe; /* not owned */
  csub_index n, nnz;
  csub_sparse *M;     /* fe mass in the fe pattern (owned) */
  csub_sparse *Mnz;   /* its nonzeros only, for the products of every residual (the
                               mixed pattern's stress rows and columns hold no mass) */
  signed char *dkind; /* [n] 0..2 translation x,y,z; 3..5 rotation; -1 other */
  unsigned char *alg; /* [n] 1 = massless (algebraic) */
  csub_index *tr3;    /* [3n] the point's x, y, z dofs of the same triplet (translation
                               or rotation) as dof i (-1 none) */
  csub_real *Xr;      /* [n] reference coordinate relative to the origin (translations) */
  int nb;             /* number of precomputed angular-velocity directions */
  csub_real basis[3][3];
  csub_real *MS[3];                     /* [nnz] values of M S(b_m) */
  csub_real *SMS[9];                    /* [nnz] values of S(b_m) M S(b_l), index 3m + l */
  csub_index *tpos;                     /* [nnz] position of the transposed entry */
  csub_real *w, *acc, *Mw, *Macc, *tmp; /* [n] workspaces */
  /* Rayleigh damping (full_set_damping): C = α M + β A_lin on the massive columns */
  csub_real alpha, beta;
  csub_real *Alin; /* [nnz] tangent at z = 0, NULL without β */
  csub_real *vm;   /* [n] v with the massless entries zeroed */
  /* Kelvin–Voigt part of the β dissipation (kv_setup): the stress unknowns in blocks
   * coupled by A_σσ (one per element), each block's (−A_σσ)⁻¹ dense */
  csub_index nkv;       /* stress unknowns in the blocks */
  csub_index *kv_idx;   /* [nkv] their indices, block by block */
  csub_index *kv_start; /* [nblk + 1] block b = kv_idx[kv_start[b] .. kv_start[b+1]) */
  csub_index nblk;
  csub_index *kv_inv_off; /* [nblk] offset of block b's inverse in kv_inv */
  csub_real *kv_inv;      /* Σ size² values, column-major */
  /* the Kelvin–Voigt stresses τ = βH⁻¹ε̇ work on the rate of the nonlinear strain,
   * ε̇ = A_σu(u) v̂ (strain_rate): the power the residual's damping applies is τᵀε̇ ≥ 0 */
  csub_real *kv_r;        /* [n] ε̇ on the stress rows (strain_rate) */
  csub_real *er_q, *er_v; /* [n] the state kv_r belongs to */
  int er_valid;           /* kv_r is ε̇ at (er_q, er_v) */
  csub_real *zp, *zm;     /* [n] the central-difference states u ± h v̂ */
  csub_real *fp, *fm;     /* [n] their internal forces */
  csub_real *Kv;          /* [nnz] tangent at z = v̂ (the σu block: ∂ε̇/∂u) */
  csub_dyn_det *det;      /* det-sign factorization of the tangent (full_det_sign), lazily */
} full_sub;

/* out = S(Ω) x: Ω × each point's translation triplet and Ω × its rotation triplet
 * (both are frame vectors: docs/theory.md §2a), zero on stress unknowns. */
static void s_apply(const full_sub *s, const csub_real om[3], const csub_real *x, csub_real *out)
{
  for (csub_index i = 0; i < s->n; i++) {
    int k = s->dkind[i];
    if (k < 0) {
      out[i] = 0;
      continue;
    }
    const csub_index *t = s->tr3 + 3 * i;
    csub_real xp[3];
    for (int c = 0; c < 3; c++) xp[c] = t[c] >= 0 ? x[t[c]] : 0;
    int a = (k + 1) % 3, b = (k + 2) % 3;
    out[i] = om[a] * xp[b] - om[b] * xp[a];
  }
}

/* out += H ξ with ξ = (vel, om): the rigid velocity field at the reference positions. */
static void h_add(const full_sub *s, const csub_real vel[3], const csub_real om[3], csub_real *out)
{
  for (csub_index i = 0; i < s->n; i++) {
    int k = s->dkind[i];
    if (k < 0) continue;
    if (k >= 3) {
      out[i] += om[k - 3];
      continue;
    }
    const csub_index *t = s->tr3 + 3 * i;
    csub_real X[3];
    for (int c = 0; c < 3; c++) X[c] = t[c] >= 0 ? s->Xr[t[c]] : 0;
    int a = (k + 1) % 3, b = (k + 2) % 3;
    out[i] += vel[k] + om[a] * X[b] - om[b] * X[a];
  }
}

static csub_index full_n(const void *self) { return ((const full_sub *)self)->n; }
static int full_alg(const void *self, csub_index i) { return ((const full_sub *)self)->alg[i]; }

static int full_pattern(const void *self, csub_index *nnz, const csub_index **colptr,
                        const csub_index **rowind)
{
  const full_sub *s = self;
  *nnz = s->nnz;
  *colptr = s->M->colptr;
  *rowind = s->M->rowind;
  return CSUB_OK;
}

/* w = v + Hξ + S(Ω)q (seed Eq. 17) and its rate acc = v̇ + Hξ̇ + S(Ω̇)q + S(Ω)v. */
static void velocities(full_sub *s, const csub_dyn_frame_state *fr, const csub_real *q,
                       const csub_real *v, const csub_real *vdot)
{
  s_apply(s, fr->omega, q, s->w);
  for (csub_index i = 0; i < s->n; i++) s->w[i] += v ? v[i] : 0;
  h_add(s, fr->v0, fr->omega, s->w);
  if (vdot == NULL) return;
  s_apply(s, fr->omega_dot, q, s->acc);
  if (v) {
    s_apply(s, fr->omega, v, s->tmp);
    for (csub_index i = 0; i < s->n; i++) s->acc[i] += s->tmp[i];
  }
  for (csub_index i = 0; i < s->n; i++) s->acc[i] += vdot[i];
  h_add(s, fr->a0, fr->omega_dot, s->acc);
}

/* Momentum (about the origin, frame components) of the momentum density p = M w:
 * P = Σ p_trans, L = ∂T/∂Ω = Σ x_p × p_p + Σ (p_rot + θ_p × p_rot) with x_p = X_p + q_p
 * (the θ × p_rot part from S(Ω) acting on the rotation triplets). With `pd` = d/dt p
 * and v = q̇ the same sums give the rates (ẋ_p × p_p and θ̇_p × p_rot added). */
static void momentum(const full_sub *s, const csub_real *q, const csub_real *v, const csub_real *p,
                     const csub_real *pd, csub_real out[6])
{
  memset(out, 0, 6 * sizeof *out);
  const csub_real *src = pd ? pd : p;
  for (csub_index i = 0; i < s->n; i++) {
    int k = s->dkind[i];
    if (k < 0) continue;
    out[k] += src[i];
    const int kk = k % 3;
    const csub_index *t = s->tr3 + 3 * i;
    csub_real x[3], e[3] = {0, 0, 0};
    for (int c = 0; c < 3; c++) x[c] = t[c] >= 0 ? (k < 3 ? s->Xr[t[c]] : 0) + q[t[c]] : 0;
    e[kk] = src[i];
    /* x × e, e along axis k */
    out[3] += x[1] * e[2] - x[2] * e[1];
    out[4] += x[2] * e[0] - x[0] * e[2];
    out[5] += x[0] * e[1] - x[1] * e[0];
    if (pd && v) {
      csub_real xd[3], f[3] = {0, 0, 0};
      for (int c = 0; c < 3; c++) xd[c] = t[c] >= 0 ? v[t[c]] : 0;
      f[kk] = p[i];
      out[3] += xd[1] * f[2] - xd[2] * f[1];
      out[4] += xd[2] * f[0] - xd[0] * f[2];
      out[5] += xd[0] * f[1] - xd[1] * f[0];
    }
  }
}

static int finite_all(const csub_real *x, csub_index n)
{
  for (csub_index i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

/* vm ← v̂: v on the massive coordinates, 0 on the algebraic ones. */
static void vhat(full_sub *s, const csub_real *v)
{
  for (csub_index i = 0; i < s->n; i++) s->vm[i] = s->alg[i] ? 0 : v[i];
}

/* A stress unknown's row (massless, not a point's dof): ∂W/∂σ = ε(u) − Hσ. */
static int is_stress(const full_sub *s, csub_index i) { return s->alg[i] && s->dkind[i] < 0; }

/* kv_r ← ε̇ = A_σu(u) v̂ on the stress rows, the rate of the element strains (Green strain of
 * moderate rotations) at the state (q, v). The stress rows of the internal force are
 * ε(u) − Hσ with ε quadratic in u (the cubic energy, docs/shell.md, docs/beam.md), so the
 * central difference [f_σ(u + h v̂) − f_σ(u − h v̂)] / 2h is exact for every h (σ cancels);
 * h v̂ of the size of u keeps the round-off of the cancelled terms at the size of the result.
 * Two internal-force evaluations, kept for the same (q, v) (the residual's forces, its
 * dissipation rate and the energies ask at one state). */
static int strain_rate(full_sub *s, const csub_real *q, const csub_real *v)
{
  const size_t nb = (size_t)s->n * sizeof *q;
  if (s->er_valid && memcmp(q, s->er_q, nb) == 0 && memcmp(v, s->er_v, nb) == 0) return CSUB_OK;
  s->er_valid = 0;
  csub_real umax = 0, vmax = 0;
  for (csub_index i = 0; i < s->n; i++)
    if (!s->alg[i]) {
      umax = fmax(umax, fabs(q[i]));
      vmax = fmax(vmax, fabs(v[i]));
    }
  for (csub_index i = 0; i < s->nkv; i++) s->kv_r[s->kv_idx[i]] = 0;
  if (vmax > 0) {
    const csub_real h = fmax(umax, 1e-6) / vmax;
    for (csub_index i = 0; i < s->n; i++) {
      csub_real dv = s->alg[i] ? 0 : h * v[i];
      s->zp[i] = q[i] + dv;
      s->zm[i] = q[i] - dv;
    }
    int rc = csub_fe_internal_force(s->fe, s->zp, s->fp);
    if (rc == CSUB_OK) rc = csub_fe_internal_force(s->fe, s->zm, s->fm);
    if (rc) return rc;
    for (csub_index i = 0; i < s->nkv; i++) {
      const csub_index j = s->kv_idx[i];
      s->kv_r[j] = (s->fp[j] - s->fm[j]) / (2 * h);
    }
  }
  memcpy(s->er_q, q, nb);
  memcpy(s->er_v, v, nb);
  s->er_valid = 1;
  return CSUB_OK;
}

/* f += α M v̂ + β A_lin,uu v̂ on the massive rows and β ε̇ on the stress rows, v̂ = v on the
 * massive coordinates (0 on stresses): Rayleigh damping on the elastic coordinates, its β
 * part on the stresses in the Kelvin–Voigt form ε(u) + βε̇ − Hσ = 0 (the mixed uu block is
 * zero but for the bending/drilling terms), which condenses to β K_lin u̇ in the linear
 * range and dissipates τᵀε̇ = β ε̇ᵀH⁻¹ε̇ ≥ 0 in the nonlinear one (docs/dynamics.md §4e). */
static int damping_add(full_sub *s, const csub_real *q, const csub_real *v, csub_real *f)
{
  vhat(s, v);
  const csub_sparse *M = s->M;
  const int kv = s->Alin && s->beta > 0;
  for (csub_index c = 0; c < s->n; c++) {
    csub_real vc = s->vm[c];
    if (vc == 0) continue;
    for (csub_index k = M->colptr[c]; k < M->colptr[c + 1]; k++) {
      const csub_index r = M->rowind[k];
      f[r] += (s->alpha * M->values[k] + (kv && !is_stress(s, r) ? s->beta * s->Alin[k] : 0)) * vc;
    }
  }
  if (!kv) return CSUB_OK;
  int rc = strain_rate(s, q, s->vm);
  if (rc) return rc;
  for (csub_index i = 0; i < s->nkv; i++) f[s->kv_idx[i]] += s->beta * s->kv_r[s->kv_idx[i]];
  return CSUB_OK;
}

/* rᵀ(−A_σσ)⁻¹ r = ε̇ᵀH⁻¹ε̇ with r = kv_r (strain_rate): β times it is the Kelvin–Voigt
 * power τᵀε̇ (β u̇ᵀK_σu̇ in the linear range, K_σ = A_uσ(−A_σσ)⁻¹A_σu the membrane/axial
 * part of K_lin). */
static csub_real kv_quadratic(full_sub *s)
{
  if (s->nblk == 0) return 0;
  const csub_real *r = s->kv_r;
  csub_real p = 0;
  for (csub_index b = 0; b < s->nblk; b++) {
    const csub_index *id = s->kv_idx + s->kv_start[b];
    const csub_index m = s->kv_start[b + 1] - s->kv_start[b];
    const csub_real *Hi = s->kv_inv + s->kv_inv_off[b];
    for (csub_index j = 0; j < m; j++) {
      csub_real t = 0;
      for (csub_index i = 0; i < m; i++) t += Hi[i + m * j] * r[id[i]];
      p += r[id[j]] * t;
    }
  }
  return p;
}

/* v̂ᵀ (α M + β A_lin,uu) v̂ + β ε̇ᵀH⁻¹ε̇: the power of the damping forces damping_add
 * applies (in the linear range v̂ᵀCv̂ of C = αM + βK_lin, K_lin = A_uu + K_σ the condensed
 * linear stiffness; docs/dynamics.md §4e). NaN when the strain rate fails. */
static csub_real full_dissipation(void *self, const csub_real *q, const csub_real *v)
{
  full_sub *s = self;
  if (!(s->alpha > 0) && !(s->beta > 0)) return 0; /* switched off (csub_dyn_damping_beta_set) */
  const csub_sparse *M = s->M;
  csub_real p = 0;
  for (csub_index c = 0; c < s->n; c++) {
    if (s->alg[c] || v[c] == 0) continue;
    for (csub_index k = M->colptr[c]; k < M->colptr[c + 1]; k++) {
      csub_index r = M->rowind[k];
      if (s->alg[r]) continue;
      p += v[r] * (s->alpha * M->values[k] + (s->Alin ? s->beta * s->Alin[k] : 0)) * v[c];
    }
  }
  if (s->Alin && s->beta > 0) {
    vhat(s, v);
    if (strain_rate(s, q, s->vm)) return NAN;
    p += s->beta * kv_quadratic(s);
  }
  return p;
}

/* Invert the m × m matrix A (column-major) in place: LU with partial pivoting in W
 * (m² values, row swaps in piv[m]), then A⁻¹ column by column; CSUB_ESINGULAR on a zero
 * pivot. m is small (one element's stress resultants). */
static int small_inverse(csub_index m, csub_real *A, csub_real *W, csub_index *piv)
{
  for (csub_index i = 0; i < m * m; i++) W[i] = A[i];
  for (csub_index k = 0; k < m; k++) {
    csub_index p = k;
    for (csub_index i = k + 1; i < m; i++)
      if (fabs(W[i + m * k]) > fabs(W[p + m * k])) p = i;
    if (W[p + m * k] == 0) return CSUB_ESINGULAR;
    piv[k] = p;
    if (p != k)
      for (csub_index j = 0; j < m; j++) {
        csub_real t = W[k + m * j];
        W[k + m * j] = W[p + m * j];
        W[p + m * j] = t;
      }
    for (csub_index i = k + 1; i < m; i++) {
      W[i + m * k] /= W[k + m * k];
      for (csub_index j = k + 1; j < m; j++) W[i + m * j] -= W[i + m * k] * W[k + m * j];
    }
  }
  for (csub_index c = 0; c < m; c++) { /* column c of A⁻¹: LU x = P e_c */
    csub_real *x = A + m * c;
    for (csub_index i = 0; i < m; i++) x[i] = i == c;
    for (csub_index k = 0; k < m; k++)
      if (piv[k] != k) {
        csub_real t = x[k];
        x[k] = x[piv[k]];
        x[piv[k]] = t;
      }
    for (csub_index i = 0; i < m; i++)
      for (csub_index k = 0; k < i; k++) x[i] -= W[i + m * k] * x[k];
    for (csub_index i = m - 1; i >= 0; i--) {
      for (csub_index k = i + 1; k < m; k++) x[i] -= W[i + m * k] * x[k];
      x[i] /= W[i + m * i];
    }
  }
  return CSUB_OK;
}

/* Blocks of the stress unknowns coupled by A_σσ (connected components of its nonzeros:
 * one element's resultants) and their (−A_σσ)⁻¹, for kv_quadratic. Set-up only. */
static int kv_setup(full_sub *s)
{
  enum { KV_MAX = 64 };
  const csub_sparse *M = s->M;
  const csub_index n = s->n;
  csub_index *blk = malloc((size_t)n * sizeof *blk), *stack = malloc((size_t)n * sizeof *stack);
  csub_real *W = malloc(KV_MAX * KV_MAX * sizeof *W);
  csub_index piv[KV_MAX];
  s->kv_r = calloc((size_t)n, sizeof *s->kv_r);
  s->er_q = calloc((size_t)n, sizeof *s->er_q);
  s->er_v = calloc((size_t)n, sizeof *s->er_v);
  s->zp = calloc((size_t)n, sizeof *s->zp);
  s->zm = calloc((size_t)n, sizeof *s->zm);
  s->fp = calloc((size_t)n, sizeof *s->fp);
  s->fm = calloc((size_t)n, sizeof *s->fm);
  s->Kv = calloc((size_t)s->nnz, sizeof *s->Kv);
  s->kv_idx = malloc((size_t)n * sizeof *s->kv_idx);
  s->kv_start = malloc(((size_t)n + 1) * sizeof *s->kv_start);
  s->kv_inv_off = malloc(((size_t)n + 1) * sizeof *s->kv_inv_off);
  int rc = CSUB_ENOMEM;
  if (!blk || !stack || !W || !s->kv_r || !s->kv_idx || !s->kv_start || !s->kv_inv_off ||
      !s->er_q || !s->er_v || !s->zp || !s->zm || !s->fp || !s->fm || !s->Kv)
    goto done;
  for (csub_index i = 0; i < n; i++) blk[i] = -1;
  size_t ninv = 0;
  s->nkv = s->nblk = 0;
  s->kv_start[0] = 0;
  for (csub_index i0 = 0; i0 < n; i0++) {
    if (blk[i0] >= 0 || !s->alg[i0] || s->dkind[i0] >= 0) continue;
    csub_index top = 0, b = s->nblk;
    stack[top++] = i0;
    blk[i0] = b;
    while (top > 0) { /* depth-first over the σσ nonzeros */
      csub_index c = stack[--top];
      s->kv_idx[s->nkv++] = c;
      for (csub_index k = M->colptr[c]; k < M->colptr[c + 1]; k++) {
        csub_index r = M->rowind[k];
        if (blk[r] >= 0 || !s->alg[r] || s->dkind[r] >= 0 || s->Alin[k] == 0) continue;
        blk[r] = b;
        stack[top++] = r;
      }
    }
    s->nblk++;
    s->kv_start[s->nblk] = s->nkv;
    csub_index m = s->kv_start[b + 1] - s->kv_start[b];
    if (m > KV_MAX) {
      rc = CSUB_ERROR(s->ctx, CSUB_EINPUT,
                      "dyn: %lld stress unknowns coupled in one block "
                      "(at most %d for the Kelvin-Voigt dissipation)",
                      (long long)m, KV_MAX);
      goto done;
    }
    s->kv_inv_off[b] = (csub_index)ninv;
    ninv += (size_t)(m * m);
  }
  s->kv_inv = malloc((ninv ? ninv : 1) * sizeof *s->kv_inv);
  if (s->kv_inv == NULL) goto done;
  for (csub_index b = 0; b < s->nblk; b++) {
    const csub_index *id = s->kv_idx + s->kv_start[b];
    const csub_index m = s->kv_start[b + 1] - s->kv_start[b];
    csub_real *A = s->kv_inv + s->kv_inv_off[b];
    for (csub_index j = 0; j < m; j++)
      for (csub_index i = 0; i < m; i++) {
        csub_index pos = csub_sparse_find(M, id[i], id[j]);
        A[i + m * j] = pos >= 0 ? -s->Alin[pos] : 0;
      }
    if (small_inverse(m, A, W, piv)) {
      rc = CSUB_ERROR(s->ctx, CSUB_ESINGULAR,
                      "dyn: singular stress block A_σσ (Kelvin-Voigt "
                      "dissipation)");
      goto done;
    }
  }
  rc = CSUB_OK;
done:
  free(blk);
  free(stack);
  free(W);
  return rc;
}

static int full_set_damping(void *self, csub_real alpha, csub_real beta)
{
  full_sub *s = self;
  s->alpha = alpha;
  s->beta = beta;
  /* called again during a run (csub_dyn_damping_beta_set): a new β on the same A_lin */
  if (s->vm == NULL && (s->vm = calloc((size_t)s->n, sizeof *s->vm)) == NULL) return CSUB_ENOMEM;
  if (!(beta > 0) || s->Alin) return CSUB_OK;
  s->Alin = malloc((size_t)s->nnz * sizeof *s->Alin);
  if (s->Alin == NULL) return CSUB_ENOMEM;
  memset(s->tmp, 0, (size_t)s->n * sizeof *s->tmp);
  int rc = csub_fe_tangent_values(s->fe, s->tmp, s->Alin);
  return rc ? rc : kv_setup(s);
}

/* f = f_int(q) + M ẏ' + S(Ω) M ẏ: the Lagrange equations (seed Eq. 24) of
 * T = ½ ẏᵀMẏ (Eq. 19) with ẏ = w; ∂T/∂q = S(Ω)ᵀ M w = −S(Ω) M w. */
static int full_forces(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                       const csub_real *v, const csub_real *vdot, csub_real *f, csub_real Ldot[6])
{
  full_sub *s = self;
  if (!finite_all(q, s->n) || (v && !finite_all(v, s->n)) || (vdot && !finite_all(vdot, s->n)))
    return CSUB_ERECOVERABLE;
  int rc = csub_fe_internal_force(s->fe, q, f);
  if (rc) return rc;
  velocities(s, fr, q, v, vdot);
  csub_sparse_matvec2(s->Mnz, s->w, s->acc, s->Mw, s->Macc);
  s_apply(s, fr->omega, s->Mw, s->tmp);
  for (csub_index i = 0; i < s->n; i++) f[i] += s->Macc[i] + s->tmp[i];
  if (Ldot) momentum(s, q, v, s->Mw, s->Macc, Ldot);
  if (v && (s->alpha > 0 || (s->Alin && s->beta > 0)) && (rc = damping_add(s, q, v, f))) return rc;
  return finite_all(f, s->n) ? CSUB_OK : CSUB_ERECOVERABLE;
}

/* Kq = K(q) + M S(Ω̇) + S(Ω) M S(Ω);  Dv = M S(Ω) + S(Ω) M + c_j M, with
 * S(Ω) = Σ ω_m S(b_m) over the precomputed directions (S(Ω)M = −(M S(Ω))ᵀ). */
static int full_jacobian(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                         const csub_real *v, csub_real c_j, csub_real *Kq, csub_real *Dv)
{
  full_sub *s = self;
  if (!finite_all(q, s->n) || (v && !finite_all(v, s->n))) return CSUB_ERECOVERABLE;
  int rc = csub_fe_tangent_values(s->fe, q, Kq);
  if (rc) return rc;
  csub_real om[3], omd[3];
  for (int m = 0; m < s->nb; m++) {
    om[m] = s->basis[m][0] * fr->omega[0] + s->basis[m][1] * fr->omega[1] +
            s->basis[m][2] * fr->omega[2];
    omd[m] = s->basis[m][0] * fr->omega_dot[0] + s->basis[m][1] * fr->omega_dot[1] +
             s->basis[m][2] * fr->omega_dot[2];
  }
  const csub_real *M = s->M->values;
  for (csub_index k = 0; k < s->nnz; k++) Dv[k] = c_j * M[k];
  for (int m = 0; m < s->nb; m++) {
    const csub_real *A = s->MS[m];
    if (omd[m] != 0)
      for (csub_index k = 0; k < s->nnz; k++) Kq[k] += omd[m] * A[k];
    if (om[m] != 0)
      for (csub_index k = 0; k < s->nnz; k++) Dv[k] += om[m] * (A[k] - A[s->tpos[k]]);
    for (int l = 0; l < s->nb; l++) {
      csub_real c = om[m] * om[l];
      if (c == 0) continue;
      const csub_real *B = s->SMS[3 * m + l];
      for (csub_index k = 0; k < s->nnz; k++) Kq[k] += c * B[k];
    }
  }
  const int kv = s->Alin && s->beta > 0;
  /* the Kelvin–Voigt rows β ε̇ = β A_σu(u) v̂: ∂/∂v = β A_σu(u), the tangent's own σu block
   * (Kq holds no inertia there); ∂/∂u = β A1(v̂)_σu = β (K_t(v̂) − A_lin)_σu, in the iteration
   * matrix only (c_j > 0): the tangent's det sign and inertia (c_j = 0) stay the elastic ones */
  const int kv_u = kv && c_j > 0 && v != NULL;
  if (kv_u) {
    vhat(s, v);
    if ((rc = csub_fe_tangent_values(s->fe, s->vm, s->Kv))) return rc;
  }
  if (s->alpha > 0 || kv) /* ∂(C v̂)/∂v on the massive columns (c_j-free) */
    for (csub_index c = 0; c < s->n; c++) {
      if (s->alg[c]) continue;
      for (csub_index k = s->M->colptr[c]; k < s->M->colptr[c + 1]; k++) {
        const csub_index r = s->M->rowind[k];
        if (kv && is_stress(s, r)) {
          Dv[k] += s->beta * Kq[k];
          if (kv_u) Kq[k] += s->beta * (s->Kv[k] - s->Alin[k]);
        } else
          Dv[k] += s->alpha * M[k] + (kv ? s->beta * s->Alin[k] : 0);
      }
    }
  return finite_all(Kq, s->nnz) ? CSUB_OK : CSUB_ERECOVERABLE;
}

static int full_energies(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                         const csub_real *v, csub_real *kinetic, csub_real *strain, csub_real L[6])
{
  full_sub *s = self;
  velocities(s, fr, q, v, NULL);
  csub_sparse_matvec(s->Mnz, s->w, s->Mw);
  if (kinetic) {
    csub_real t = 0;
    for (csub_index i = 0; i < s->n; i++) t += s->w[i] * s->Mw[i];
    *kinetic = 0.5 * t;
  }
  if (L) momentum(s, q, NULL, s->Mw, NULL, L);
  if (strain) {
    int rc = csub_fe_energy(s->fe, q, strain);
    /* With the Kelvin–Voigt stresses σ = σ_el + τ, τ = βH⁻¹ε̇, the mixed functional is
     * W(u, σ) = W(u, σ_el) − ½τᵀHτ exactly (quadratic in σ); the stored energy is
     * W(u, σ_el) = W(u, σ) + ½β² ε̇ᵀH⁻¹ε̇ (docs/dynamics.md §4e). */
    if (rc == CSUB_OK && v && s->Alin && s->beta > 0) {
      vhat(s, v);
      if ((rc = strain_rate(s, q, s->vm))) return rc;
      *strain += 0.5 * s->beta * s->beta * kv_quadratic(s);
    }
    return rc;
  }
  return CSUB_OK;
}

static int full_body_force(void *self, const csub_real g[3], csub_real *f)
{
  full_sub *s = self;
  for (csub_index i = 0; i < s->n; i++)
    s->tmp[i] = (s->dkind[i] >= 0 && s->dkind[i] < 3) ? g[s->dkind[i]] : 0;
  csub_sparse_matvec(s->Mnz, s->tmp, f);
  return CSUB_OK;
}

static int full_point_value(const void *self, const csub_real *q, csub_index point, csub_real u[6])
{
  const full_sub *s = self;
  if (point < 0 || point >= csub_fe_n_points(s->fe)) return CSUB_EINVAL;
  for (int d = 0; d < 6; d++) u[d] = csub_fe_point_value(s->fe, q, point, d);
  return CSUB_OK;
}

static void full_destroy(void *self)
{
  full_sub *s = self;
  if (s == NULL) return;
  csub_sparse_free(&s->M);
  csub_sparse_free(&s->Mnz);
  free(s->dkind);
  free(s->alg);
  free(s->tr3);
  free(s->Xr);
  for (int m = 0; m < 3; m++) free(s->MS[m]);
  for (int m = 0; m < 9; m++) free(s->SMS[m]);
  free(s->tpos);
  free(s->Alin);
  free(s->vm);
  free(s->kv_idx);
  free(s->kv_start);
  free(s->kv_inv_off);
  free(s->kv_inv);
  free(s->kv_r);
  free(s->er_q);
  free(s->er_v);
  free(s->zp);
  free(s->zm);
  free(s->fp);
  free(s->fm);
  free(s->Kv);
  free(s->w);
  free(s->acc);
  free(s->Mw);
  free(s->Macc);
  free(s->tmp);
  csub_dyn_det_free(&s->det);
  free(s);
}

/* Stability by the determinant (det_sign.c): the factorization lives in the kind. */
static int full_det_sign(void *self, const csub_dyn_tangent_env *env,
                         const csub_dyn_frame_state *fr, const csub_real *q, const csub_real *v,
                         int *sign)
{
  full_sub *s = self;
  if (s->det == NULL) {
    int rc = csub_dyn_det_create(s->ctx, &csub_dyn_sub_full, self, env, &s->det);
    if (rc) return rc;
  }
  return csub_dyn_det_eval(s->det, fr, q, v, sign);
}

static long full_det_separator(const void *self)
{
  return csub_dyn_det_separator(((const full_sub *)self)->det);
}

const csub_dyn_sub_kind csub_dyn_sub_full = {
    .name = "full",
    .n_coords = full_n,
    .algebraic = full_alg,
    .pattern = full_pattern,
    .forces = full_forces,
    .jacobian = full_jacobian,
    .energies = full_energies,
    .body_force = full_body_force,
    .point_value = full_point_value,
    .destroy = full_destroy,
    .set_damping = full_set_damping,
    .dissipation = full_dissipation,
    .det_sign = full_det_sign,
    .det_separator = full_det_separator,
};

/* Add scale·value at (row, col) of the pattern; CSUB_EINTERNAL if it is not there. */
static int add_at(const full_sub *s, csub_real *V, csub_index row, csub_index col, csub_real val)
{
  csub_index pos = csub_sparse_find(s->M, row, col);
  if (pos < 0) return CSUB_EINTERNAL;
  V[pos] += val;
  return CSUB_OK;
}

/* MS = M S(b): column tr(p,c) of MS gathers b̃_kc × column tr(p,k) of M (translation
 * and rotation triplets alike, k taken mod 3). */
static int build_ms(const full_sub *s, const csub_real bh[9], csub_real *MS)
{
  const csub_sparse *M = s->M;
  for (csub_index l = 0; l < s->n; l++) {
    int k = s->dkind[l];
    if (k < 0) continue;
    k %= 3;
    for (csub_index pos = M->colptr[l]; pos < M->colptr[l + 1]; pos++) {
      csub_real m = M->values[pos];
      if (m == 0) continue;
      for (int c = 0; c < 3; c++) {
        csub_index j = s->tr3[3 * l + c];
        if (j < 0 || bh[3 * k + c] == 0) continue;
        if (add_at(s, MS, M->rowind[pos], j, m * bh[3 * k + c])) return CSUB_EINTERNAL;
      }
    }
  }
  return CSUB_OK;
}

/* SB = S(b) B: row tr(p,k) of SB gathers b̃_kc × row tr(p,c) of B (both triplets). */
static int build_sb(const full_sub *s, const csub_real bh[9], const csub_real *B, csub_real *SB)
{
  const csub_sparse *M = s->M;
  for (csub_index j = 0; j < s->n; j++)
    for (csub_index pos = M->colptr[j]; pos < M->colptr[j + 1]; pos++) {
      csub_index r = M->rowind[pos];
      int c = s->dkind[r];
      if (c < 0 || B[pos] == 0) continue;
      c %= 3;
      for (int k = 0; k < 3; k++) {
        csub_index i = s->tr3[3 * r + k];
        if (i < 0 || bh[3 * k + c] == 0) continue;
        if (add_at(s, SB, i, j, bh[3 * k + c] * B[pos])) return CSUB_EINTERNAL;
      }
    }
  return CSUB_OK;
}

int csub_dyn_sub_full_create(csub_context *ctx, csub_fe_model *fe, const csub_real origin[3],
                             int n_axes, const csub_real axes[][3], void **self)
{
  *self = NULL;
  if (fe == NULL || n_axes < 1 || n_axes > 3) return CSUB_EINVAL;
  full_sub *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ENOMEM;
  int rc = CSUB_ENOMEM;
  s->ctx = ctx;
  s->fe = fe;
  s->n = csub_fe_n_unknowns(fe);
  if (s->n <= 0) {
    rc = CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: fe model is not finalized");
    goto fail;
  }
  rc = csub_fe_matrix_create(fe, &s->M);
  if (rc) goto fail;
  rc = csub_fe_mass(fe, s->M);
  if (rc == CSUB_OK) rc = csub_sparse_create_nonzeros(ctx, s->M, &s->Mnz);
  if (rc) goto fail;
  rc = CSUB_ENOMEM;
  s->nnz = s->M->nnz;
  size_t n = (size_t)s->n, nnz = (size_t)s->nnz;
  s->dkind = malloc(n);
  s->alg = calloc(n, 1);
  s->tr3 = malloc(3 * n * sizeof *s->tr3);
  s->Xr = calloc(n, sizeof *s->Xr);
  s->tpos = malloc(nnz * sizeof *s->tpos);
  s->w = calloc(n, sizeof *s->w);
  s->acc = calloc(n, sizeof *s->acc);
  s->Mw = calloc(n, sizeof *s->Mw);
  s->Macc = calloc(n, sizeof *s->Macc);
  s->tmp = calloc(n, sizeof *s->tmp);
  if (!s->dkind || !s->alg || !s->tr3 || !s->Xr || !s->tpos || !s->w || !s->acc || !s->Mw ||
      !s->Macc || !s->tmp)
    goto fail;
  memset(s->dkind, -1, n);
  for (size_t i = 0; i < 3 * n; i++) s->tr3[i] = -1;
  csub_index np = csub_fe_n_points(fe);
  for (csub_index p = 0; p < np; p++) {
    csub_index idx[6];
    csub_real X[3];
    csub_fe_point_coords(fe, p, X);
    for (int d = 0; d < 6; d++) {
      idx[d] = csub_fe_dof_index(fe, p, d);
      if (idx[d] >= 0) s->dkind[idx[d]] = (signed char)d;
    }
    for (int d = 0; d < 6; d++) {
      if (idx[d] < 0) continue;
      if (d < 3) s->Xr[idx[d]] = X[d] - origin[d];
      int t0 = d < 3 ? 0 : 3; /* the translation or the rotation triplet */
      for (int c = 0; c < 3; c++) s->tr3[3 * idx[d] + c] = idx[t0 + c] >= 0 ? idx[t0 + c] : -1;
    }
  }
  /* massless coordinates: an all-zero column (M is symmetric) */
  for (csub_index j = 0; j < s->n; j++) {
    int massless = 1;
    for (csub_index pos = s->M->colptr[j]; pos < s->M->colptr[j + 1]; pos++)
      if (s->M->values[pos] != 0) massless = 0;
    s->alg[j] = (unsigned char)massless;
  }
  for (csub_index j = 0; j < s->n; j++)
    for (csub_index pos = s->M->colptr[j]; pos < s->M->colptr[j + 1]; pos++) {
      s->tpos[pos] = csub_sparse_find(s->M, j, s->M->rowind[pos]);
      if (s->tpos[pos] < 0) {
        rc = CSUB_ERROR(ctx, CSUB_EINTERNAL, "dyn: fe pattern is not structurally symmetric");
        goto fail;
      }
    }
  s->nb = n_axes;
  for (int m = 0; m < n_axes; m++) {
    memcpy(s->basis[m], axes[m], sizeof s->basis[m]);
    s->MS[m] = calloc(nnz, sizeof(csub_real));
    if (s->MS[m] == NULL) goto fail;
    csub_real bh[9];
    csub_so3_hat(axes[m], bh);
    if ((rc = build_ms(s, bh, s->MS[m]))) {
      rc = CSUB_ERROR(ctx, rc, "dyn: fe pattern lacks a point-block entry of M S");
      goto fail;
    }
    rc = CSUB_ENOMEM;
  }
  for (int m = 0; m < n_axes; m++)
    for (int l = 0; l < n_axes; l++) {
      csub_real bh[9];
      csub_so3_hat(axes[m], bh);
      s->SMS[3 * m + l] = calloc(nnz, sizeof(csub_real));
      if (s->SMS[3 * m + l] == NULL) goto fail;
      if ((rc = build_sb(s, bh, s->MS[l], s->SMS[3 * m + l]))) {
        rc = CSUB_ERROR(ctx, rc, "dyn: fe pattern lacks a point-block entry of S M S");
        goto fail;
      }
      rc = CSUB_ENOMEM;
    }
  *self = s;
  return CSUB_OK;
fail:
  full_destroy(s);
  return rc;
}
