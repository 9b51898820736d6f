/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced substructure kind: z = Ψ q on a frame-riding basis (seed Eqs. 20–23). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/so3.h"
#include "corosub/sparse.h"
#include "dyn/reduced_inertia.h"
#include "dyn/substructure.h"

/*
 * Coordinates q = the columns of Ψ after the frame columns (constraint modes of the
 * other interfaces, then the internal modes); q_frame = 0 (the substructure rides
 * its frame). With P = those columns (N × n), Γ the six rigid fields through the
 * frame origin in the fe unknowns (translations x, y, z; rotations about x, y, z)
 * and S_m = S(b_m) (b_m × on every point's displacement), the corotated total
 * velocity of seed Eqs. 17/22 projected on the basis is
 *
 *     w = P q̇ + Γ ξ + S(Ω) P q,          ξ = (v_0, Ω_0),  Ω = Σ ω_m b_m,
 *
 * and T = ½ wᵀ M w (Eqs. 19, 23) is the full model's kinetic energy restricted to
 * z = P q. The Lagrange equations (Eq. 24) are Pᵀ(M ẇ + S M w) + f̄_int = f̄_ext:
 *
 *   f = f̄_int(q) + M̄ q̈ + C ξ̇ + Σ ω̇_m G_m q + Σ ω_m (G_m − G_mᵀ) q̇
 *       + Σ ω_m D_m ξ + Σ ω_m ω_l E_ml q,
 *
 *   M̄ = Pᵀ M P,  G_m = Pᵀ M S_m P,  E_ml = Pᵀ S_m M S_l P,  C = Pᵀ M Γ,  D_m = Pᵀ S_m M Γ,
 *
 * all constant (precomputed once from the fe mass, O(N n²)), so a force or
 * tangent costs O(n³) (the cubic strain energy, reduce.h) plus O(n²) inertia.
 * With Ψ = identity on a clamped-frame fe model this is exactly the full kind.
 */
typedef struct red_sub {
  const csub_reduced *red; /* not owned */
  csub_reduced *rint;      /* red in the coordinates (frame columns dropped, modal V
                              applied): the internal forces at O(n³) (owned) */
  csub_fe_model *fe;       /* not owned: points for output */
  int nf, n;               /* frame columns of Ψ, coordinates n (the other columns) */
  csub_index N;
  const csub_real *P; /* N × n: Ψ's non-frame columns (view) */
  int nb;
  csub_real basis[3][3];
  csub_real *Mr, *G[3], *GA[3], *E[9]; /* n × n column-major */
  csub_real *C, *D[3];                 /* n × 6 */
  csub_real RB[36];                    /* Γᵀ M Γ */
  unsigned char *alg;                  /* [n] */
  csub_index *colptr, *rowind;         /* dense pattern */
  /* workspaces */
  csub_real *work;      /* csub_reduced_work_size of rint */
  csub_real *a, *b, *c; /* [n] */
  csub_real *W;         /* 6 × n: u_point = W q for point wpoint (red_point_value) */
  csub_index wpoint;    /* -1: W not built */
  /* optional modal coordinates (csub_dyn_sub_reduced_modal): q = V η */
  csub_real *V;  /* n × n, NULL = identity (η = q) */
  csub_real *PV; /* N × n: P V (owned; s->P points here then) */
  csub_real *Tv; /* n² */
  /* tangent eigenvalues (csub_dyn_sub_reduced_tangent_eig): dsygv workspaces */
  csub_real *eK, *eM, *ework; /* n², n², elwork */
  int elwork;
  /* Rayleigh damping C = α M̄ + β Ā_lin (sub_reduced_damping): NULL = none */
  csub_real *Cd; /* n × n */
  int n_qs;      /* quasi-static coordinates (alg set by ..._quasistatic) */
} red_sub;

static void matvec(int n, int m, const csub_real *A, const csub_real *x, csub_real s, csub_real *y)
{ /* y += s A x, A n × m column-major */
  for (int j = 0; j < m; j++) {
    csub_real xj = s * x[j];
    if (xj == 0) continue;
    const csub_real *col = A + (size_t)n * j;
    for (int i = 0; i < n; i++) y[i] += col[i] * xj;
  }
}

static void matvec_t(int n, int m, const csub_real *A, const csub_real *x, csub_real s,
                     csub_real *y)
{ /* y += s Aᵀ x, A n × m column-major, y has m entries */
  for (int j = 0; j < m; j++) {
    const csub_real *col = A + (size_t)n * j;
    csub_real t = 0;
    for (int i = 0; i < n; i++) t += col[i] * x[i];
    y[j] += s * t;
  }
}

static csub_real dot(int n, const csub_real *a, const csub_real *b)
{
  csub_real t = 0;
  for (int i = 0; i < n; i++) t += a[i] * b[i];
  return t;
}

static int finite_all(const csub_real *x, csub_index n)
{
  for (csub_index i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

static void axis_rates(const red_sub *s, const csub_dyn_frame_state *fr, csub_real om[3],
                       csub_real omd[3], csub_real xi[6], csub_real xid[6])
{
  for (int m = 0; m < s->nb; m++) {
    om[m] = dot(3, s->basis[m], fr->omega);
    omd[m] = dot(3, s->basis[m], fr->omega_dot);
  }
  for (int k = 0; k < 3; k++) {
    xi[k] = fr->v0[k];
    xi[3 + k] = fr->omega[k];
    if (xid) {
      xid[k] = fr->a0[k];
      xid[3 + k] = fr->omega_dot[k];
    }
  }
}

static csub_index red_n(const void *self) { return ((const red_sub *)self)->n; }
static int red_alg(const void *self, csub_index i) { return ((const red_sub *)self)->alg[i]; }

static int red_pattern(const void *self, csub_index *nnz, const csub_index **colptr,
                       const csub_index **rowind)
{
  const red_sub *s = self;
  *nnz = (csub_index)s->n * s->n;
  *colptr = s->colptr;
  *rowind = s->rowind;
  return CSUB_OK;
}

/* C = Aᵀ B (n × n column-major, A n × m, B n × k): C is m × k. */
static void mat_tn(int n, int m, int k, const csub_real *A, const csub_real *B, csub_real *C)
{
  for (int j = 0; j < k; j++)
    for (int i = 0; i < m; i++) C[i + (size_t)m * j] = dot(n, A + (size_t)n * i, B + (size_t)n * j);
}

/* X ← Vᵀ X V in place (n × n), T scratch n². */
static void congruence(int n, const csub_real *V, csub_real *X, csub_real *T)
{
  for (int j = 0; j < n; j++) { /* T = X V */
    csub_real *tj = T + (size_t)n * j;
    memset(tj, 0, (size_t)n * sizeof *tj);
    matvec(n, n, X, V + (size_t)n * j, 1, tj);
  }
  mat_tn(n, n, n, V, T, X);
}

/* f̄_int (and K̄) of the coordinates: the reduced energy transformed to them once
 * (csub_reduced_transform), f_η = Vᵀ f(Vη), K_η = Vᵀ K V with q_frame = 0. */
static int internal(red_sub *s, const csub_real *q, csub_real *f, csub_real *K)
{
  return csub_reduced_force_tangent(s->rint, q, f, K, s->work);
}

/* a = Pᵀ S_m M w = −G_mᵀ v + D_m ξ + Σ_l ω_l E_ml q (v may be NULL). */
static void psmw(const red_sub *s, int m, const csub_real *om, const csub_real *xi,
                 const csub_real *q, const csub_real *v, csub_real *a)
{
  int n = s->n;
  memset(a, 0, (size_t)n * sizeof *a);
  if (v) matvec_t(n, n, s->G[m], v, -1, a);
  matvec(n, 6, s->D[m], xi, 1, a);
  for (int l = 0; l < s->nb; l++)
    if (om[l] != 0) matvec(n, n, s->E[3 * m + l], q, om[l], a);
}

/* Γᵀ M w = Cᵀ v + RB ξ − Σ ω_l D_lᵀ q  (6 values). */
static void gmw(const red_sub *s, const csub_real *om, const csub_real *xi, const csub_real *q,
                const csub_real *v, csub_real r[6])
{
  int n = s->n;
  for (int k = 0; k < 6; k++) {
    r[k] = v ? dot(n, s->C + (size_t)n * k, v) : 0;
    for (int l = 0; l < 6; l++) r[k] += s->RB[k + 6 * l] * xi[l];
    for (int m = 0; m < s->nb; m++)
      if (om[m] != 0) r[k] -= om[m] * dot(n, s->D[m] + (size_t)n * k, q);
  }
}

static int red_forces(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                      const csub_real *v, const csub_real *vdot, csub_real *f, csub_real Ldot[6])
{
  red_sub *s = self;
  int n = s->n;
  if (!finite_all(q, n) || (v && !finite_all(v, n)) || (vdot && !finite_all(vdot, n)))
    return CSUB_ERECOVERABLE;
  int rc = internal(s, q, f, NULL);
  if (rc) return rc;
  csub_real om[3] = {0}, omd[3] = {0}, xi[6], xid[6];
  axis_rates(s, fr, om, omd, xi, xid);
  if (vdot && s->n_qs > 0) { /* quasi-static coordinates carry no relative inertia */
    for (int i = 0; i < n; i++) s->c[i] = s->alg[i] ? 0 : vdot[i];
    vdot = s->c;
  }
  if (vdot) matvec(n, n, s->Mr, vdot, 1, f);
  matvec(n, 6, s->C, xid, 1, f);
  for (int m = 0; m < s->nb; m++) {
    if (omd[m] != 0) matvec(n, n, s->G[m], q, omd[m], f);
    if (om[m] == 0) continue;
    if (v) matvec(n, n, s->GA[m], v, om[m], f);
    matvec(n, 6, s->D[m], xi, om[m], f);
    for (int l = 0; l < s->nb; l++)
      if (om[l] != 0) matvec(n, n, s->E[3 * m + l], q, om[m] * om[l], f);
  }
  if (Ldot) {
    /* Γᵀ M ẇ = Cᵀ q̈ + RB ξ̇ − Σ ω̇_m D_mᵀ q − Σ ω_m D_mᵀ q̇ */
    csub_real r[6];
    for (int k = 0; k < 6; k++) {
      r[k] = vdot ? dot(n, s->C + (size_t)n * k, vdot) : 0;
      for (int l = 0; l < 6; l++) r[k] += s->RB[k + 6 * l] * xid[l];
      for (int m = 0; m < s->nb; m++) {
        const csub_real *Dk = s->D[m] + (size_t)n * k;
        if (omd[m] != 0) r[k] -= omd[m] * dot(n, Dk, q);
        if (om[m] != 0 && v) r[k] -= om[m] * dot(n, Dk, v);
      }
    }
    Ldot[0] = r[0];
    Ldot[1] = r[1];
    Ldot[2] = r[2];
    Ldot[3] = Ldot[4] = Ldot[5] = 0;
    /* about axis b_m: L̇_m = b_m·(Γᵀ M ẇ)_rot − qᵀ Pᵀ S_m M ẇ − q̇ᵀ Pᵀ S_m M w */
    for (int m = 0; m < s->nb; m++) {
      csub_real *a = s->a;
      memset(a, 0, (size_t)n * sizeof *a);
      if (vdot) matvec_t(n, n, s->G[m], vdot, -1, a);
      matvec(n, 6, s->D[m], xid, 1, a);
      for (int l = 0; l < s->nb; l++) {
        if (omd[l] != 0) matvec(n, n, s->E[3 * m + l], q, omd[l], a);
        if (om[l] != 0 && v) matvec(n, n, s->E[3 * m + l], v, om[l], a);
      }
      csub_real Lm = dot(3, s->basis[m], r + 3) - dot(n, q, a);
      if (v) {
        psmw(s, m, om, xi, q, v, s->b);
        Lm -= dot(n, v, s->b);
      }
      for (int k = 0; k < 3; k++) Ldot[3 + k] += Lm * s->basis[m][k];
    }
  }
  if (v && s->Cd) { /* Rayleigh damping C̄ v̂ (massive coordinates only) */
    for (int i = 0; i < n; i++) s->b[i] = s->alg[i] ? 0 : v[i];
    matvec(n, n, s->Cd, s->b, 1, f);
  }
  return finite_all(f, n) ? CSUB_OK : CSUB_ERECOVERABLE;
}

/* C̄ = α M̄ + β Ā_lin in the current coordinates (Ā_lin: the tangent at q = 0, i.e. the
 * condensed linear stiffness for CONDENSED bases). */
static int red_set_damping(void *self, csub_real alpha, csub_real beta)
{
  red_sub *s = self;
  int n = s->n;
  size_t nn = (size_t)n * n;
  if (s->Cd == NULL && (s->Cd = calloc(nn, sizeof *s->Cd)) == NULL) return CSUB_ENOMEM;
  memset(s->a, 0, (size_t)n * sizeof *s->a);
  int rc = internal(s, s->a, NULL, s->Cd);
  if (rc) return rc;
  for (int j = 0; j < n; j++)
    for (int i = 0; i <= j; i++) {
      csub_real k = 0.5 * (s->Cd[i + (size_t)n * j] + s->Cd[j + (size_t)n * i]);
      csub_real c = alpha * s->Mr[i + (size_t)n * j] + beta * k;
      s->Cd[i + (size_t)n * j] = s->Cd[j + (size_t)n * i] = c;
    }
  return CSUB_OK;
}

static csub_real red_dissipation(void *self, const csub_real *q, const csub_real *v)
{
  red_sub *s = self;
  (void)q;
  if (s->Cd == NULL) return 0;
  int n = s->n;
  for (int i = 0; i < n; i++) s->b[i] = s->alg[i] ? 0 : v[i];
  memset(s->c, 0, (size_t)n * sizeof *s->c);
  matvec(n, n, s->Cd, s->b, 1, s->c);
  return dot(n, s->b, s->c);
}

/* Kq = K̄(q) + Σ ω̇_m G_m + Σ ω_m ω_l E_ml;  Dv = Σ ω_m (G_m − G_mᵀ) + c_j M̄. */
static int red_jacobian(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                        const csub_real *v, csub_real c_j, csub_real *Kq, csub_real *Dv)
{
  red_sub *s = self;
  (void)v;
  if (!finite_all(q, s->n)) return CSUB_ERECOVERABLE;
  int rc = internal(s, q, NULL, Kq);
  if (rc) return rc;
  csub_real om[3] = {0}, omd[3] = {0}, xi[6];
  axis_rates(s, fr, om, omd, xi, NULL);
  size_t nn = (size_t)s->n * s->n;
  for (size_t k = 0; k < nn; k++) Dv[k] = c_j * s->Mr[k];
  for (int m = 0; m < s->nb; m++) {
    if (omd[m] != 0)
      for (size_t k = 0; k < nn; k++) Kq[k] += omd[m] * s->G[m][k];
    if (om[m] != 0)
      for (size_t k = 0; k < nn; k++) Dv[k] += om[m] * s->GA[m][k];
    for (int l = 0; l < s->nb; l++) {
      csub_real c = om[m] * om[l];
      if (c == 0) continue;
      for (size_t k = 0; k < nn; k++) Kq[k] += c * s->E[3 * m + l][k];
    }
  }
  if (s->Cd) /* ∂(C̄ v̂)/∂v on the massive columns */
    for (int j = 0; j < s->n; j++)
      if (!s->alg[j])
        for (int i = 0; i < s->n; i++) Dv[i + (size_t)s->n * j] += s->Cd[i + (size_t)s->n * j];
  return finite_all(Kq, (csub_index)nn) ? CSUB_OK : CSUB_ERECOVERABLE;
}

/* T = ½ wᵀMw = ½ [q̇ᵀ Pᵀ M w + ξᵀ Γᵀ M w − Σ ω_m qᵀ Pᵀ S_m M w]; L from the same vectors. */
static int red_energies(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                        const csub_real *v, csub_real *kinetic, csub_real *strain, csub_real L[6])
{
  red_sub *s = self;
  int n = s->n;
  csub_real om[3] = {0}, omd[3] = {0}, xi[6], r[6];
  axis_rates(s, fr, om, omd, xi, NULL);
  gmw(s, om, xi, q, v, r);
  csub_real t2 = dot(6, xi, r);
  if (v) { /* Pᵀ M w = M̄ v + C ξ + Σ ω_l G_l q */
    csub_real *a = s->a;
    memset(a, 0, (size_t)n * sizeof *a);
    matvec(n, n, s->Mr, v, 1, a);
    matvec(n, 6, s->C, xi, 1, a);
    for (int l = 0; l < s->nb; l++)
      if (om[l] != 0) matvec(n, n, s->G[l], q, om[l], a);
    t2 += dot(n, v, a);
  }
  if (L) {
    memcpy(L, r, 3 * sizeof *L);
    L[3] = L[4] = L[5] = 0;
  }
  for (int m = 0; m < s->nb; m++) {
    psmw(s, m, om, xi, q, v, s->b);
    csub_real qa = dot(n, q, s->b);
    t2 -= om[m] * qa;
    if (L) {
      csub_real Lm = dot(3, s->basis[m], r + 3) - qa;
      for (int k = 0; k < 3; k++) L[3 + k] += Lm * s->basis[m][k];
    }
  }
  if (kinetic) *kinetic = 0.5 * t2;
  if (strain) return csub_reduced_energy(s->rint, q, strain, s->work);
  return CSUB_OK;
}

/* Pᵀ M (uniform field g) = C[:, 0..2] g. */
static int red_body_force(void *self, const csub_real g[3], csub_real *f)
{
  red_sub *s = self;
  memset(f, 0, (size_t)s->n * sizeof *f);
  matvec(s->n, 3, s->C, g, 1, f);
  return CSUB_OK;
}

/* u_point = W q, W (6 × n) = the point's six values of each basis column: the point
 * value is linear in the fe unknowns and reads a few of them (a rigid cross-section's
 * slave reads its reference node), so W costs 6 n point reads once per point instead of
 * an N × n expansion per call (the tip is read at every output and root evaluation). */
static int red_point_value(const void *self, const csub_real *q, csub_index point, csub_real u[6])
{
  red_sub *s = (red_sub *)self; /* W is a cache of the basis */
  if (point < 0 || point >= csub_fe_n_points(s->fe)) return CSUB_EINVAL;
  if (s->wpoint != point) {
    for (int j = 0; j < s->n; j++)
      for (int d = 0; d < 6; d++)
        s->W[d + 6 * j] = csub_fe_point_value(s->fe, s->P + (size_t)s->N * j, point, d);
    s->wpoint = point;
  }
  for (int d = 0; d < 6; d++) u[d] = 0;
  for (int j = 0; j < s->n; j++)
    for (int d = 0; d < 6; d++) u[d] += s->W[d + 6 * j] * q[j];
  return CSUB_OK;
}

static void red_destroy(void *self)
{
  red_sub *s = self;
  if (s == NULL) return;
  free(s->Mr);
  for (int m = 0; m < 3; m++) {
    free(s->G[m]);
    free(s->GA[m]);
    free(s->D[m]);
  }
  for (int m = 0; m < 9; m++) free(s->E[m]);
  free(s->C);
  free(s->alg);
  free(s->colptr);
  free(s->rowind);
  csub_reduced_free(&s->rint);
  free(s->work);
  free(s->a);
  free(s->b);
  free(s->c);
  free(s->W);
  free(s->V);
  free(s->PV);
  free(s->Tv);
  free(s->eK);
  free(s->eM);
  free(s->ework);
  free(s->Cd);
  free(s);
}

const csub_dyn_sub_kind csub_dyn_sub_reduced = {
    .name = "reduced",
    .n_coords = red_n,
    .algebraic = red_alg,
    .pattern = red_pattern,
    .forces = red_forces,
    .jacobian = red_jacobian,
    .energies = red_energies,
    .body_force = red_body_force,
    .point_value = red_point_value,
    .destroy = red_destroy,
    .set_damping = red_set_damping,
    .dissipation = red_dissipation,
    .tangent_setup = csub_dyn_sub_reduced_tangent_setup,
    .tangent_eig = csub_dyn_sub_reduced_tangent_eig,
    .modal = csub_dyn_sub_reduced_modal,
    .to_basis = csub_dyn_sub_reduced_to_basis,
    .quasistatic = csub_dyn_sub_reduced_quasistatic,
    .all_dynamic = csub_dyn_sub_reduced_all_dynamic,
    .modal_damping = csub_dyn_sub_reduced_modal_damping,
};

/* ----------------------------------------------------------------- set-up */

int csub_dyn_sub_reduced_create(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                                const csub_real origin[3], int n_axes, const csub_real axes[][3],
                                void **self)
{
  *self = NULL;
  if (red == NULL || fe == NULL || n_axes < 1 || n_axes > 3) return CSUB_EINVAL;
  csub_index N = csub_fe_n_unknowns(fe);
  if (N <= 0 || csub_reduced_n_full(red) != N)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "dyn: reduced basis has %lld rows, the fe model %lld unknowns",
                      (long long)csub_reduced_n_full(red), (long long)N);
  int ntot = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  if (ntot - nf < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "dyn: reduced basis has no elastic columns");
  red_sub *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ENOMEM;
  int rc = CSUB_ENOMEM;
  s->red = red;
  s->fe = fe;
  s->nf = nf;
  s->n = ntot - nf;
  s->N = N;
  s->P = csub_reduced_basis(red) + (size_t)N * nf;
  s->nb = n_axes;
  for (int m = 0; m < n_axes; m++) memcpy(s->basis[m], axes[m], sizeof s->basis[m]);
  int n = s->n;
  size_t nn = (size_t)n * n;
  s->Mr = calloc(nn, sizeof *s->Mr);
  s->C = calloc(6 * (size_t)n, sizeof *s->C);
  s->alg = calloc((size_t)n, 1);
  s->colptr = malloc(((size_t)n + 1) * sizeof *s->colptr);
  s->rowind = malloc(nn * sizeof *s->rowind);
  if ((rc = csub_reduced_transform(ctx, red, nf, 0, NULL, &s->rint))) goto fail;
  rc = CSUB_ENOMEM;
  s->work = calloc((size_t)csub_reduced_work_size(s->rint), sizeof *s->work);
  s->a = calloc((size_t)n, sizeof *s->a);
  s->b = calloc((size_t)n, sizeof *s->b);
  s->c = calloc((size_t)n, sizeof *s->c);
  s->W = calloc((size_t)6 * (size_t)n + 1, sizeof *s->W);
  s->wpoint = -1;
  if (!s->Mr || !s->C || !s->alg || !s->colptr || !s->rowind || !s->work || !s->a || !s->b ||
      !s->c || !s->W)
    goto fail;
  for (int m = 0; m < n_axes; m++) {
    s->G[m] = calloc(nn, sizeof(csub_real));
    s->GA[m] = calloc(nn, sizeof(csub_real));
    s->D[m] = calloc(6 * (size_t)n, sizeof(csub_real));
    if (!s->G[m] || !s->GA[m] || !s->D[m]) goto fail;
    for (int l = 0; l < n_axes; l++)
      if ((s->E[3 * m + l] = calloc(nn, sizeof(csub_real))) == NULL) goto fail;
  }
  for (int j = 0; j <= n; j++) s->colptr[j] = (csub_index)j * n;
  for (size_t k = 0; k < nn; k++) s->rowind[k] = (csub_index)(k % (size_t)n);
  /* M̄, G, E, C, D, RB: the builder shared with the free-frame flexible body */
  csub_reduced_inertia ops = {.Mr = s->Mr, .C = s->C, .RB = s->RB};
  for (int m = 0; m < n_axes; m++) {
    ops.G[m] = s->G[m];
    ops.D[m] = s->D[m];
    for (int l = 0; l < n_axes; l++) ops.E[3 * m + l] = s->E[3 * m + l];
  }
  if ((rc = csub_reduced_inertia_build(fe, s->P, n, origin, n_axes, axes, &ops))) goto fail;
  for (int m = 0; m < n_axes; m++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        s->GA[m][i + (size_t)n * j] = s->G[m][i + (size_t)n * j] - s->G[m][j + (size_t)n * i];
  /* massless coordinates (stress-only columns): zero row of M̄ */
  csub_real mmax = 0;
  for (size_t k = 0; k < nn; k++) mmax = fmax(mmax, fabs(s->Mr[k]));
  for (int i = 0; i < n; i++) {
    csub_real r = 0;
    for (int j = 0; j < n; j++) r = fmax(r, fabs(s->Mr[i + (size_t)n * j]));
    s->alg[i] = r <= 1e-14 * mmax;
  }
  rc = CSUB_OK;
fail:
  if (rc) {
    red_destroy(s);
    return rc;
  }
  *self = s;
  return CSUB_OK;
}

/*
 * Modal coordinates: the generalized eigenvectors of the reduced pencil
 * (Ā_lin, M̄), Ā_lin φ = ω² M̄ φ, φᵀ M̄ φ = 1, become the coordinates, q = V η.
 * The subspace and so the equations are unchanged (every constant matrix is
 * transformed by congruence, the energy tensors once by csub_reduced_transform); the reduced
 * frequencies ω_i are now attached to single coordinates, so the integrator can
 * treat the stiff ones (the static modes' 4–20 kHz on the tube) apart.
 * omega2[n] receives ω² in ascending order [rad²/s²]. Massless coordinates
 * (SPLIT stress columns) make M̄ singular: CSUB_EINPUT, nothing changed.
 */
int csub_dyn_sub_reduced_modal(csub_context *ctx, void *self, csub_real *omega2)
{
  red_sub *s = self;
  int n = s->n;
  size_t nn = (size_t)n * n;
  if (s->V) return CSUB_EINVAL;
  for (int i = 0; i < n; i++)
    if (s->alg[i])
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "dyn: modal coordinates need a mass on every "
                        "coordinate (SPLIT stress columns are massless)");
  csub_real *A = malloc(nn * sizeof *A), *B = malloc(nn * sizeof *B);
  csub_real *PV = malloc((size_t)s->N * n * sizeof *PV);
  s->Tv = calloc(nn, sizeof *s->Tv);
  csub_reduced *rv = NULL;
  int rc = CSUB_ENOMEM;
  if (!A || !B || !PV || !s->Tv) goto fail;
  memset(s->a, 0, (size_t)n * sizeof *s->a);
  if ((rc = internal(s, s->a, NULL, A))) goto fail;
  for (int j = 0; j < n; j++) /* symmetrize (the tangent of an energy, up to round-off) */
    for (int i = 0; i < j; i++) {
      csub_real m = 0.5 * (A[i + (size_t)n * j] + A[j + (size_t)n * i]);
      A[i + (size_t)n * j] = A[j + (size_t)n * i] = m;
    }
  memcpy(B, s->Mr, nn * sizeof *B);
  lapack_int info = LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'U', n, A, n, B, n, omega2);
  if (info != 0) {
    rc = CSUB_ERROR(ctx, CSUB_ESINGULAR,
                    "dyn: reduced pencil (A_lin, M) eigen-decomposition "
                    "failed (LAPACK dsygv info %d)",
                    (int)info);
    goto fail;
  }
  /* A holds V. Transform the energy (rv), and the constant operators: M̄, G, GA, E by
   * congruence; C, D by Vᵀ. */
  if ((rc = csub_reduced_transform(ctx, s->red, s->nf, n, A, &rv))) goto fail;
  csub_reduced_free(&s->rint);
  s->rint = rv;
  congruence(n, A, s->Mr, s->Tv);
  for (int m = 0; m < s->nb; m++) {
    congruence(n, A, s->G[m], s->Tv);
    congruence(n, A, s->GA[m], s->Tv);
    for (int l = 0; l < s->nb; l++) congruence(n, A, s->E[3 * m + l], s->Tv);
    memcpy(B, s->D[m], 6 * (size_t)n * sizeof *B);
    mat_tn(n, n, 6, A, B, s->D[m]);
  }
  memcpy(B, s->C, 6 * (size_t)n * sizeof *B);
  mat_tn(n, n, 6, A, B, s->C);
  if (s->Cd) congruence(n, A, s->Cd, s->Tv);
  /* P V for the output (point values) */
  memset(PV, 0, (size_t)s->N * n * sizeof *PV);
  for (int j = 0; j < n; j++)
    matvec((int)s->N, n, s->P, A + (size_t)n * j, 1, PV + (size_t)s->N * j);
  s->V = A;
  s->PV = PV;
  s->P = PV;
  s->wpoint = -1; /* W was built on the old columns */
  free(B);
  return CSUB_OK;
fail:
  free(A);
  free(B);
  free(PV);
  return rc;
}

/* Ψ's coordinates q (n) of the state's coordinates η: q = V η (a copy without modal coordinates). */
void csub_dyn_sub_reduced_to_basis(const void *self, const csub_real *eta, csub_real *q)
{
  const red_sub *s = self;
  if (s->V == NULL) {
    memcpy(q, eta, (size_t)s->n * sizeof *q);
    return;
  }
  memset(q, 0, (size_t)s->n * sizeof *q);
  matvec(s->n, s->n, s->V, eta, 1, q);
}

/*
 * Eigenvalues of the reduced tangent pencil at the state q, ascending [1/s²]:
 *     sym(K̄(q) + Σ ω_m ω_l E_ml) φ = λ M̄ φ,
 * K̄(q) the tangent of the reduced strain energy, E the centrifugal softening
 * (Pᵀ S M S P ≤ 0), the Euler term ω̇ G (not symmetric, not a stiffness) left out.
 * λ_1 < 0 means the instantaneous state in the spinning frame is unstable (seed
 * Fig. 9: a bifurcation passed). dsygv on preallocated workspaces (no allocation
 * after the first call's workspace query, which runs at creation).
 */
int csub_dyn_sub_reduced_tangent_eig(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                                     csub_real *lambda)
{
  red_sub *s = self;
  int n = s->n;
  size_t nn = (size_t)n * n;
  if (s->ework == NULL) return CSUB_EINVAL;
  if (!finite_all(q, n)) return CSUB_ERECOVERABLE;
  int rc = internal(s, q, NULL, s->eK);
  if (rc) return rc;
  csub_real om[3] = {0}, omd[3] = {0}, xi[6];
  axis_rates(s, fr, om, omd, xi, NULL);
  for (int m = 0; m < s->nb; m++)
    for (int l = 0; l < s->nb; l++) {
      csub_real c = om[m] * om[l];
      if (c != 0)
        for (size_t k = 0; k < nn; k++) s->eK[k] += c * s->E[3 * m + l][k];
    }
  for (int j = 0; j < n; j++)
    for (int i = 0; i < j; i++) {
      csub_real a = 0.5 * (s->eK[i + (size_t)n * j] + s->eK[j + (size_t)n * i]);
      s->eK[i + (size_t)n * j] = s->eK[j + (size_t)n * i] = a;
    }
  memcpy(s->eM, s->Mr, nn * sizeof *s->eM);
  lapack_int info = LAPACKE_dsygv_work(LAPACK_COL_MAJOR, 1, 'N', 'U', n, s->eK, n, s->eM, n, lambda,
                                       s->ework, s->elwork);
  return info == 0 ? CSUB_OK : CSUB_ESINGULAR;
}

/* Workspace of csub_dyn_sub_reduced_tangent_eig (LAPACK's query); CSUB_EINPUT when a
 * coordinate is massless (M̄ singular: SPLIT stresses). */
int csub_dyn_sub_reduced_tangent_setup(csub_context *ctx, void *self)
{
  red_sub *s = self;
  int n = s->n;
  for (int i = 0; i < n && s->V == NULL; i++) /* modal coordinates all have a mass */
    if (s->alg[i])
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "dyn: tangent eigenvalues need a mass on every "
                        "coordinate (SPLIT stress columns are massless)");
  if (s->ework) return CSUB_OK;
  size_t nn = (size_t)n * n;
  s->eK = calloc(nn, sizeof *s->eK);
  s->eM = calloc(nn, sizeof *s->eM);
  if (!s->eK || !s->eM) return CSUB_ENOMEM;
  csub_real wq = 0, lam = 0;
  lapack_int info =
      LAPACKE_dsygv_work(LAPACK_COL_MAJOR, 1, 'N', 'U', n, s->eK, n, s->eM, n, &lam, &wq, -1);
  s->elwork = info == 0 && wq >= 3 * n ? (int)wq : 3 * n + 1;
  s->ework = malloc((size_t)s->elwork * sizeof *s->ework);
  return s->ework ? CSUB_OK : CSUB_ENOMEM;
}

/* Make modal coordinate i quasi-static: an algebraic variable without relative inertia
 * (its row keeps the stiffness, the rigid-body, centrifugal and Coriolis loads).
 * Needs modal coordinates (M̄ = I, so no inertia couples it to the others). */
int csub_dyn_sub_reduced_quasistatic(void *self, csub_index i)
{
  red_sub *s = self;
  if (s->V == NULL || i < 0 || i >= s->n) return CSUB_EINVAL;
  if (!s->alg[i]) s->n_qs++;
  s->alg[i] = 1;
  return CSUB_OK;
}

/* Add c [1/s] to the damping matrix's diagonal entry of modal coordinate i (M̄ = I: a
 * modal damping ratio c / 2ω_i); the matrix is created (zero) if there is none. */
int csub_dyn_sub_reduced_modal_damping(void *self, csub_index i, csub_real c)
{
  red_sub *s = self;
  int n = s->n;
  if (s->V == NULL || i < 0 || i >= n || !(c >= 0)) return CSUB_EINVAL;
  if (s->Cd == NULL && (s->Cd = calloc((size_t)n * n, sizeof *s->Cd)) == NULL) return CSUB_ENOMEM;
  s->Cd[i + (size_t)n * i] += c;
  return CSUB_OK;
}

/* All quasi-static coordinates dynamic again (csub_dyn_modal_dynamic); returns how many. */
int csub_dyn_sub_reduced_all_dynamic(void *self)
{
  red_sub *s = self;
  int k = s->n_qs;
  if (k == 0) return 0;
  for (int i = 0; i < s->n; i++) s->alg[i] = 0; /* modal: no massless coordinates */
  s->n_qs = 0;
  return k;
}
