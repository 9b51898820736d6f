/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The DAE residual F(t, y, y') of the rigid multibody system and its Jacobian dF/dy + c_j dF/dy'. */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"
#include "dyn/rigid/rigid_impl.h"

/* Largest local block: two bodies and the rows of a clamp (λ and μ). */
enum { LB_MAX = 2 * RB_N + 2 * RIGID_MAX_ROWS };

/* Dofs of the local block of a joint (or spring: nr = 0): body a, body b (−1 = ground), λ, μ. */
static int local_dofs(const csub_rigid *s, csub_index a, csub_index b, const rigid_joint *jt,
                      csub_index *dofs)
{
  for (int k = 0; k < RB_N; k++) {
    dofs[k] = RB_N * a + k;
    dofs[RB_N + k] = b >= 0 ? RB_N * b + k : -1;
  }
  int nr = jt ? jt->nrows : 0;
  for (int r = 0; r < nr; r++) {
    dofs[2 * RB_N + r] = s->off_lam + jt->row0 + r;
    dofs[2 * RB_N + nr + r] = s->off_mu + jt->row0 + r;
  }
  return 2 * RB_N + 2 * nr;
}

int csub_rigid_build_pattern(csub_rigid *s)
{
  csub_sparse_pattern *p = NULL;
  csub_index dofs[LB_MAX];
  int rc = csub_sparse_pattern_create(s->ctx, s->ny, s->ny, &p);
  for (csub_index b = 0; rc == CSUB_OK && b < s->nb; b++) {
    for (int k = 0; k < RB_N; k++) dofs[k] = RB_N * b + k;
    rc = csub_sparse_pattern_add_block(p, RB_N, dofs);
  }
  for (csub_index j = 0; rc == CSUB_OK && j < s->nj; j++) {
    const rigid_joint *jt = &s->joint[j];
    int n = local_dofs(s, jt->a, jt->b, jt, dofs);
    rc = csub_sparse_pattern_add_block(p, n, dofs);
  }
  for (csub_index k = 0; rc == CSUB_OK && k < s->ns; k++) {
    int n = local_dofs(s, s->spring[k].a, s->spring[k].b, NULL, dofs);
    rc = csub_sparse_pattern_add_block(p, n, dofs);
  }
  if (rc == CSUB_OK && s->flex) rc = csub_flex_constraints_pattern(s, p);
  if (rc == CSUB_OK) {
    csub_sparse_pattern_add_diagonal(p);
    rc = csub_sparse_pattern_finalize(p, &s->J);
  }
  csub_sparse_pattern_free(&p);
  return rc;
}

/* Body rows (Newton–Euler, kinematics without the constraint terms):
 *   x' − v,   T(θ)θ' − Ω,   m v' − f − m g,   J Ω' + Ω × JΩ − τ_b − Rᵀτ_g. */
static void body_residual(const csub_rigid *s, csub_index b, const csub_real *y,
                          const csub_real *yp, csub_real *F)
{
  const rigid_body *B = &s->body[b];
  const csub_real *yb = y + RB_N * b, *ypb = yp + RB_N * b;
  csub_real *Fb = F + RB_N * b, Tt[3], JW[3], JWd[3], R[9], tg[3];
  csub_so3_tangent_apply(yb + RB_TH, ypb + RB_TH, Tt);
  const csub_real *w = yb + RB_OM;
  for (int i = 0; i < 3; i++) {
    JW[i] = B->J[3 * i] * w[0] + B->J[3 * i + 1] * w[1] + B->J[3 * i + 2] * w[2];
    JWd[i] = B->J[3 * i] * ypb[RB_OM] + B->J[3 * i + 1] * ypb[RB_OM + 1] +
             B->J[3 * i + 2] * ypb[RB_OM + 2];
  }
  csub_rigid_rotation(s, b, y, R);
  csub_so3_rotate_t(R, B->tg, tg);
  csub_real gyro[3] = {w[1] * JW[2] - w[2] * JW[1], w[2] * JW[0] - w[0] * JW[2],
                       w[0] * JW[1] - w[1] * JW[0]};
  for (int i = 0; i < 3; i++) {
    Fb[RB_X + i] = ypb[RB_X + i] - yb[RB_V + i];
    Fb[RB_TH + i] = Tt[i] - w[i];
    Fb[RB_V + i] = B->m * ypb[RB_V + i] - B->f[i] - B->m * s->opts.gravity[i];
    Fb[RB_OM + i] = JWd[i] + gyro[i] - B->tb[i] - tg[i];
  }
}

/* Add Gᵀλ (dynamic rows) and Gᵀμ (kinematic rows) of one body side (G columns c0..c0+5). */
static void add_gt(csub_real *Fb, const rdual *G, int nr, int c0, const csub_real *lam,
                   const csub_real *mu)
{
  for (int r = 0; r < nr; r++)
    for (int i = 0; i < 3; i++) {
      Fb[RB_V + i] += G[12 * r + c0 + i].v * lam[r];
      Fb[RB_OM + i] += G[12 * r + c0 + 3 + i].v * lam[r];
      Fb[RB_X + i] += G[12 * r + c0 + i].v * mu[r];
      Fb[RB_TH + i] += G[12 * r + c0 + 3 + i].v * mu[r];
    }
}

int csub_rigid_residual(csub_rigid *s, csub_real t, const csub_real *y, const csub_real *yp,
                        csub_real *F)
{
  (void)t;
  if (!s || !s->initialized) return CSUB_EINVAL;
  for (csub_index b = 0; b < s->nb; b++) {
    int fk = csub_flex_is_flex(s, b); /* a flexible body writes its own rows (flex_inertia.c) */
    if (fk < 0)
      body_residual(s, b, y, yp, F);
    else if (csub_flex_body_residual(s, fk, t, y, yp, F))
      return CSUB_ERECOVERABLE;
  }
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  for (csub_index j = 0; j < s->nj; j++) {
    const rigid_joint *jt = &s->joint[j];
    csub_rigid_pose(s, jt->a, y, NULL, NULL, NULL, NULL, &pa);
    csub_rigid_pose(s, jt->b, y, NULL, NULL, NULL, NULL, &pb);
    csub_rigid_joint_rows(jt, &pa, &pb, g, G);
    const csub_real *lam = y + s->off_lam + jt->row0, *mu = y + s->off_mu + jt->row0;
    for (int r = 0; r < jt->nrows; r++) {
      csub_real gw = 0;
      for (int k = 0; k < 3; k++)
        gw += G[12 * r + k].v * pa.v[k].v + G[12 * r + 3 + k].v * pa.w[k].v +
              G[12 * r + 6 + k].v * pb.v[k].v + G[12 * r + 9 + k].v * pb.w[k].v;
      F[s->off_lam + jt->row0 + r] = g[r].v;
      F[s->off_mu + jt->row0 + r] = gw;
    }
    add_gt(F + RB_N * jt->a, G, jt->nrows, 0, lam, mu);
    if (jt->b >= 0) add_gt(F + RB_N * jt->b, G, jt->nrows, 6, lam, mu);
  }
  for (csub_index k = 0; k < s->ns; k++) {
    const rigid_spring *sp = &s->spring[k];
    rdual Q[12];
    csub_rigid_pose(s, sp->a, y, NULL, NULL, NULL, NULL, &pa);
    csub_rigid_pose(s, sp->b, y, NULL, NULL, NULL, NULL, &pb);
    if (csub_rigid_spring_force(sp, &pa, &pb, Q)) return CSUB_ERECOVERABLE;
    for (int i = 0; i < 3; i++) {
      F[RB_N * sp->a + RB_V + i] -= Q[i].v;
      F[RB_N * sp->a + RB_OM + i] -= Q[3 + i].v;
      if (sp->b >= 0) {
        F[RB_N * sp->b + RB_V + i] -= Q[6 + i].v;
        F[RB_N * sp->b + RB_OM + i] -= Q[9 + i].v;
      }
    }
  }
  if (s->flex && csub_flex_constraints_residual(s, t, y, F)) return CSUB_ERECOVERABLE;
  for (csub_index i = 0; i < s->ny; i++)
    if (!isfinite(F[i])) return CSUB_ERECOVERABLE;
  return CSUB_OK;
}

/* Diagonal block of body b (12 × 12, column-major into L). */
static void body_block(const csub_rigid *s, csub_index b, const csub_real *y, const csub_real *yp,
                       csub_real cj, csub_real *L)
{
  const rigid_body *B = &s->body[b];
  const csub_real *yb = y + RB_N * b, *ypb = yp + RB_N * b, *w = yb + RB_OM;
  memset(L, 0, sizeof(csub_real) * RB_N * RB_N);
#define AT(i, j) L[(i) + RB_N * (j)]
  csub_real T[9], D[9], R[9], tg[3], JW[3];
  csub_so3_tangent(yb + RB_TH, T);
  csub_so3_tangent_apply_deriv(yb + RB_TH, ypb + RB_TH, D);
  csub_rigid_rotation(s, b, y, R);
  csub_so3_rotate_t(R, B->tg, tg);
  for (int i = 0; i < 3; i++)
    JW[i] = B->J[3 * i] * w[0] + B->J[3 * i + 1] * w[1] + B->J[3 * i + 2] * w[2];
  csub_real Wh[9], JWh[9], tgh[9];
  csub_so3_hat(w, Wh);
  csub_so3_hat(JW, JWh);
  csub_so3_hat(tg, tgh);
  for (int i = 0; i < 3; i++) {
    AT(RB_X + i, RB_X + i) = cj;
    AT(RB_X + i, RB_V + i) = -1;
    AT(RB_TH + i, RB_OM + i) = -1;
    AT(RB_V + i, RB_V + i) = cj * B->m;
    for (int j = 0; j < 3; j++) {
      AT(RB_TH + i, RB_TH + j) = D[3 * i + j] + cj * T[3 * i + j];
      csub_real WJ = 0, tT = 0;
      for (int k = 0; k < 3; k++) {
        WJ += Wh[3 * i + k] * B->J[3 * k + j];
        tT += tgh[3 * i + k] * T[3 * k + j];
      }
      /* ∂(Ω × JΩ)/∂Ω = Ω̃J − (JΩ)~;  ∂(Rᵀτ_g)/∂ϑ = (Rᵀτ_g)~, ∂ϑ/∂θ = T(θ) */
      AT(RB_OM + i, RB_OM + j) = cj * B->J[3 * i + j] + WJ - JWh[3 * i + j];
      AT(RB_OM + i, RB_TH + j) = -tT;
    }
  }
#undef AT
}

/* Convert the 6 position columns (x, ϑ) of one body in ϑ-form to (x, θ): col_θj = Σ_i col_ϑi T_ij. */
static void theta_columns(const csub_real T[9], const csub_real *colth, int n, csub_real *L, int c0)
{
  for (int j = 0; j < 3; j++) {
    csub_real *dst = L + (size_t)n * (c0 + RB_TH + j);
    for (int r = 0; r < n; r++)
      dst[r] = colth[r] * T[j] + colth[n + r] * T[3 + j] + colth[2 * n + r] * T[6 + j];
  }
}

/* Local block of joint j: rows and columns [a (12), b (12), λ (nr), μ (nr)]. */
static void joint_block(const csub_rigid *s, const rigid_joint *jt, const csub_real *y, int n,
                        csub_real *L)
{
  memset(L, 0, sizeof(csub_real) * (size_t)n * (size_t)n);
  int nr = jt->nrows, cl = 2 * RB_N, cm = 2 * RB_N + nr, nside = jt->b >= 0 ? 2 : 1;
  const csub_real *lam = y + s->off_lam + jt->row0, *mu = y + s->off_mu + jt->row0;
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  csub_real colth[3 * LB_MAX], wloc[12];
  /* velocity and multiplier columns: G itself */
  csub_rigid_pose(s, jt->a, y, NULL, NULL, NULL, NULL, &pa);
  csub_rigid_pose(s, jt->b, y, NULL, NULL, NULL, NULL, &pb);
  csub_rigid_joint_rows(jt, &pa, &pb, g, G);
  for (int k = 0; k < 3; k++) {
    wloc[k] = pa.v[k].v, wloc[3 + k] = pa.w[k].v;
    wloc[6 + k] = pb.v[k].v, wloc[9 + k] = pb.w[k].v;
  }
  for (int side = 0; side < nside; side++) {
    int o = RB_N * side, c0 = 6 * side;
    for (int r = 0; r < nr; r++)
      for (int i = 0; i < 3; i++) {
        csub_real Gv = G[12 * r + c0 + i].v, Gw = G[12 * r + c0 + 3 + i].v;
        L[(cm + r) + n * (o + RB_V + i)] = Gv;  /* ∂(Gw)/∂v */
        L[(cm + r) + n * (o + RB_OM + i)] = Gw; /* ∂(Gw)/∂Ω */
        L[(o + RB_V + i) + n * (cl + r)] = Gv;  /* ∂(Gᵀλ)/∂λ */
        L[(o + RB_OM + i) + n * (cl + r)] = Gw;
        L[(o + RB_X + i) + n * (cm + r)] = Gv; /* ∂(Gᵀμ)/∂μ */
        L[(o + RB_TH + i) + n * (cm + r)] = Gw;
      }
  }
  /* position columns: one dual evaluation per direction (x_k or ϑ_k of a side) */
  for (int side = 0; side < nside; side++) {
    csub_index body = side ? jt->b : jt->a;
    for (int dir = 0; dir < 6; dir++) {
      csub_real e[3] = {0, 0, 0};
      e[dir % 3] = 1;
      const csub_real *dx = dir < 3 ? e : NULL, *dth = dir < 3 ? NULL : e;
      csub_rigid_pose(s, jt->a, y, side == 0 ? dx : NULL, side == 0 ? dth : NULL, NULL, NULL, &pa);
      csub_rigid_pose(s, jt->b, y, side == 1 ? dx : NULL, side == 1 ? dth : NULL, NULL, NULL, &pb);
      csub_rigid_joint_rows(jt, &pa, &pb, g, G);
      csub_real *col =
          dir < 3 ? L + (size_t)n * (RB_N * side + RB_X + dir) : colth + (size_t)n * (dir - 3);
      if (dir >= 3) memset(col, 0, sizeof(csub_real) * (size_t)n);
      for (int r = 0; r < nr; r++) {
        csub_real dgw = 0;
        for (int k = 0; k < 12; k++) dgw += G[12 * r + k].d * wloc[k];
        col[cl + r] = g[r].d;
        col[cm + r] = dgw;
        for (int sd = 0; sd < nside; sd++)
          for (int i = 0; i < 3; i++) {
            csub_real dGv = G[12 * r + 6 * sd + i].d, dGw = G[12 * r + 6 * sd + 3 + i].d;
            col[RB_N * sd + RB_V + i] += dGv * lam[r];
            col[RB_N * sd + RB_OM + i] += dGw * lam[r];
            col[RB_N * sd + RB_X + i] += dGv * mu[r];
            col[RB_N * sd + RB_TH + i] += dGw * mu[r];
          }
      }
    }
    csub_real T[9];
    csub_so3_tangent(y + RB_N * body + RB_TH, T);
    theta_columns(T, colth, n, L, RB_N * side);
  }
}

/* Local block of a spring: rows and columns [a (12), b (12)]; residual rows carry −Q. */
static int spring_block(const csub_rigid *s, const rigid_spring *sp, const csub_real *y,
                        csub_real *L)
{
  const int n = 2 * RB_N;
  int nside = sp->b >= 0 ? 2 : 1;
  memset(L, 0, sizeof(csub_real) * n * n);
  rigid_pose pa, pb;
  rdual Q[12];
  csub_real colth[3 * 2 * RB_N];
  for (int side = 0; side < nside; side++) {
    csub_index body = side ? sp->b : sp->a;
    memset(colth, 0, sizeof colth);
    for (int dir = 0; dir < 12; dir++) {
      csub_real e[3] = {0, 0, 0};
      e[dir % 3] = 1;
      const csub_real *d4[4] = {NULL, NULL, NULL, NULL};
      d4[dir / 3] = e; /* x, ϑ, v, Ω */
      csub_rigid_pose(s, sp->a, y, side == 0 ? d4[0] : NULL, side == 0 ? d4[1] : NULL,
                      side == 0 ? d4[2] : NULL, side == 0 ? d4[3] : NULL, &pa);
      csub_rigid_pose(s, sp->b, y, side == 1 ? d4[0] : NULL, side == 1 ? d4[1] : NULL,
                      side == 1 ? d4[2] : NULL, side == 1 ? d4[3] : NULL, &pb);
      if (csub_rigid_spring_force(sp, &pa, &pb, Q)) return CSUB_ERECOVERABLE;
      csub_real *col = (dir >= 3 && dir < 6) ? colth + (size_t)n * (dir - 3)
                                             : L + (size_t)n * (RB_N * side + dir);
      for (int sd = 0; sd < nside; sd++)
        for (int i = 0; i < 3; i++) {
          col[RB_N * sd + RB_V + i] = -Q[6 * sd + i].d;
          col[RB_N * sd + RB_OM + i] = -Q[6 * sd + 3 + i].d;
        }
    }
    csub_real T[9];
    csub_so3_tangent(y + RB_N * body + RB_TH, T);
    theta_columns(T, colth, n, L, RB_N * side);
  }
  return CSUB_OK;
}

int csub_rigid_jacobian(csub_rigid *s, csub_real t, const csub_real *y, const csub_real *yp,
                        csub_real c_j, const csub_sparse **J)
{
  (void)t;
  if (!s || !s->initialized) return CSUB_EINVAL;
  csub_real L[LB_MAX * LB_MAX];
  csub_index dofs[LB_MAX];
  int rc = CSUB_OK;
  csub_sparse_zero(s->J);
  for (csub_index b = 0; b < s->nb && rc == CSUB_OK; b++) {
    int fk = csub_flex_is_flex(s, b);
    if (fk >= 0) { /* flexible body: block over [body 12 | q | u] (flex_inertia.c) */
      const flex_body *fb = &s->flex->fb[fk];
      int m = RB_N + 2 * fb->n;
      csub_index *fd = s->flex->dofs;
      for (int k = 0; k < RB_N; k++) fd[k] = RB_N * b + k;
      for (int k = 0; k < 2 * fb->n; k++) fd[RB_N + k] = fb->off + k;
      rc = csub_flex_body_block(s, fk, y, yp, c_j, s->flex->L, m);
      if (rc == CSUB_OK) rc = csub_sparse_add_block(s->J, m, fd, s->flex->L, 1.0);
      continue;
    }
    for (int k = 0; k < RB_N; k++) dofs[k] = RB_N * b + k;
    body_block(s, b, y, yp, c_j, L);
    rc = csub_sparse_add_block(s->J, RB_N, dofs, L, 1.0);
  }
  for (csub_index j = 0; j < s->nj && rc == CSUB_OK; j++) {
    const rigid_joint *jt = &s->joint[j];
    int n = local_dofs(s, jt->a, jt->b, jt, dofs);
    joint_block(s, jt, y, n, L);
    rc = csub_sparse_add_block(s->J, n, dofs, L, 1.0);
  }
  for (csub_index k = 0; k < s->ns && rc == CSUB_OK; k++) {
    const rigid_spring *sp = &s->spring[k];
    int n = local_dofs(s, sp->a, sp->b, NULL, dofs);
    rc = spring_block(s, sp, y, L);
    if (rc == CSUB_OK) rc = csub_sparse_add_block(s->J, n, dofs, L, 1.0);
  }
  if (rc == CSUB_OK && s->flex) rc = csub_flex_constraints_jacobian(s, t, y, c_j);
  if (rc != CSUB_OK && rc != CSUB_ERECOVERABLE) rc = CSUB_EINTERNAL;
  for (csub_index k = 0; rc == CSUB_OK && k < s->J->nnz; k++)
    if (!isfinite(s->J->values[k])) rc = CSUB_ERECOVERABLE;
  if (J) *J = s->J;
  return rc;
}
