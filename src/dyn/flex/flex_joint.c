/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Joints on interfaces of flexible bodies, prescribed-angle drivers and torque laws: rows and Jacobian. */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"

/*
 * An interface I of flexible body (x, R, q) is a virtual body with the pose
 *   x_I = x + R r,  r = X_I + Φ_u q,      R_I = R E,  E = exp(θ̃_I),  θ_I = Φ_θ q,
 * and its exact velocity (v global, Ω frame axes, u = q̇)
 *   v_I = v + R (Ω × r + Φ_u u),          Ω_I = Eᵀ Ω + T(θ_I) Φ_θ u,
 * i.e. w_I = A (v, Ω, u). The rigid joint rows (rigid_joint.c) act on virtual poses;
 * their G (on w_I) becomes G A on the body's velocities and the generalized constraint
 * force Aᵀ Gᵀ λ (virtual power). All of it is evaluated in dual numbers along one
 * position direction (δx, ϑ, δq) of a side, which gives the Jacobian columns exactly.
 */

typedef struct side_kin {
  int flex; /* 1: an interface (virtual body), 0: a body frame or the ground */
  int n;
  const csub_real *Phi;  /* 6 × n */
  csub_real R[9], dR[9]; /* frame rotation and its derivative R ϑ̃ */
  csub_real r[3], dr[3];
  csub_real E[9], dE[9], T[9], dT[9];
  rigid_pose pose; /* pose and velocity (v_I, Ω_I) of the side, duals */
} side_kin;

static void cross(const csub_real a[3], const csub_real b[3], csub_real o[3])
{
  csub_real t0 = a[1] * b[2] - a[2] * b[1], t1 = a[2] * b[0] - a[0] * b[2],
            t2 = a[0] * b[1] - a[1] * b[0];
  o[0] = t0, o[1] = t1, o[2] = t2;
}

static void matmul(const csub_real A[9], const csub_real B[9], csub_real C[9])
{
  csub_so3_compose(A, B, C);
}

/* o = A x (dual): value A x.v, derivative dA x.v + A x.d. */
static void mv(const csub_real A[9], const csub_real dA[9], const rdual x[3], rdual o[3])
{
  rdual t[3];
  for (int i = 0; i < 3; i++) {
    t[i] = rd_c(0);
    for (int j = 0; j < 3; j++) {
      t[i].v += A[3 * i + j] * x[j].v;
      t[i].d += dA[3 * i + j] * x[j].v + A[3 * i + j] * x[j].d;
    }
  }
  memcpy(o, t, sizeof t);
}

/* o = Aᵀ x (dual). */
static void mtv(const csub_real A[9], const csub_real dA[9], const rdual x[3], rdual o[3])
{
  rdual t[3];
  for (int i = 0; i < 3; i++) {
    t[i] = rd_c(0);
    for (int j = 0; j < 3; j++) {
      t[i].v += A[3 * j + i] * x[j].v;
      t[i].d += dA[3 * j + i] * x[j].v + A[3 * j + i] * x[j].d;
    }
  }
  memcpy(o, t, sizeof t);
}

/* Kinematics of side sd at y along the position direction (dx, dth, dq) of this side
 * (any may be NULL). */
static void side_eval(const csub_rigid *s, const flex_side *sd, const csub_real *y,
                      const csub_real *dx, const csub_real *dth, const csub_real *dq, side_kin *k)
{
  memset(k, 0, sizeof *k);
  if (sd->body < 0 || sd->iface < 0) {
    csub_rigid_pose(s, sd->body, y, dx, dth, NULL, NULL, &k->pose);
    return;
  }
  const flex_body *b = &s->flex->fb[sd->fb];
  const flex_iface *I = &b->ifc[sd->iface];
  const int n = b->n;
  const csub_real *yb = y + RB_N * b->body, *q = y + b->off, *u = q + n;
  k->flex = 1;
  k->n = n;
  k->Phi = I->Phi;
  csub_real H[9], th[3] = {0, 0, 0}, dthI[3] = {0, 0, 0}, a[3] = {0, 0, 0}, pu[3] = {0, 0, 0};
  csub_rigid_rotation(s, b->body, y, k->R);
  if (dth) {
    csub_so3_hat(dth, H);
    matmul(k->R, H, k->dR);
  }
  for (int i = 0; i < 3; i++) {
    k->r[i] = I->X[i];
    for (int j = 0; j < n; j++) {
      k->r[i] += I->Phi[(size_t)i * n + j] * q[j];
      th[i] += I->Phi[(size_t)(3 + i) * n + j] * q[j];
      pu[i] += I->Phi[(size_t)i * n + j] * u[j];
      a[i] += I->Phi[(size_t)(3 + i) * n + j] * u[j];
      if (dq) {
        k->dr[i] += I->Phi[(size_t)i * n + j] * dq[j];
        dthI[i] += I->Phi[(size_t)(3 + i) * n + j] * dq[j];
      }
    }
  }
  csub_so3_exp(th, k->E);
  csub_so3_tangent(th, k->T);
  csub_real Tth[3], D[9];
  csub_so3_tangent_apply(th, dthI, Tth);
  csub_so3_hat(Tth, H);
  matmul(k->E, H, k->dE);
  for (int c = 0; c < 3; c++) { /* δT column c = ∂(T e_c)/∂θ δθ_I */
    csub_real e[3] = {0, 0, 0}, col[3];
    e[c] = 1;
    csub_so3_tangent_apply_deriv(th, e, D);
    csub_so3_rotate(D, dthI, col);
    for (int i = 0; i < 3; i++) k->dT[3 * i + c] = col[i];
  }
  /* pose */
  csub_real Rr[3], dRr[3], Rdr[3], RE[9], dRE[9], t9[9];
  csub_so3_rotate(k->R, k->r, Rr);
  csub_so3_rotate(k->dR, k->r, dRr);
  csub_so3_rotate(k->R, k->dr, Rdr);
  matmul(k->R, k->E, RE);
  matmul(k->dR, k->E, dRE);
  matmul(k->R, k->dE, t9);
  for (int i = 0; i < 3; i++)
    k->pose.x[i] = (rdual){yb[RB_X + i] + Rr[i], (dx ? dx[i] : 0) + dRr[i] + Rdr[i]};
  for (int i = 0; i < 9; i++) k->pose.R[i] = (rdual){RE[i], dRE[i] + t9[i]};
  /* velocity: v_I = v + R(Ω × r + Φ_u u), Ω_I = Eᵀ Ω + T Φ_θ u */
  const csub_real *om = yb + RB_OM;
  csub_real c1[3], dc1[3], w1[3], dw1[3], w2[3], dw2[3], Ta[3], dTa[3];
  cross(om, k->r, c1);
  cross(om, k->dr, dc1);
  for (int i = 0; i < 3; i++) c1[i] += pu[i];
  csub_so3_rotate(k->R, c1, w1);
  csub_so3_rotate(k->dR, c1, dw1);
  csub_so3_rotate(k->R, dc1, w2);
  for (int i = 0; i < 3; i++) k->pose.v[i] = (rdual){yb[RB_V + i] + w1[i], dw1[i] + w2[i]};
  csub_so3_rotate_t(k->E, om, w2);
  csub_so3_rotate_t(k->dE, om, dw2);
  csub_so3_rotate(k->T, a, Ta);
  csub_so3_rotate(k->dT, a, dTa);
  for (int i = 0; i < 3; i++) k->pose.w[i] = (rdual){w2[i] + Ta[i], dw2[i] + dTa[i]};
}

int csub_flex_side_nvel(const csub_rigid *s, const flex_side *sd)
{
  if (sd->body < 0) return 0;
  return sd->iface >= 0 ? 6 + s->flex->fb[sd->fb].n : 6; /* a frame side moves rigidly */
}

/* Generalized force (v, Ω [, u]) of a force f = (f_v global, f_Ω side axes), duals: Aᵀ f. */
static void side_force(const side_kin *k, const rdual f[6], rdual *out)
{
  if (!k->flex) {
    memcpy(out, f, 6 * sizeof *out);
    return;
  }
  rdual g[3], rd[3], rg[3], ef[3], tf[3];
  mtv(k->R, k->dR, f, g); /* Rᵀ f_v */
  for (int i = 0; i < 3; i++) rd[i] = (rdual){k->r[i], k->dr[i]};
  rd_cross(rd, g, rg);
  mv(k->E, k->dE, f + 3, ef);
  mtv(k->T, k->dT, f + 3, tf);
  for (int i = 0; i < 3; i++) {
    out[i] = f[i];
    out[3 + i] = rd_add(rg[i], ef[i]);
  }
  for (int j = 0; j < k->n; j++) {
    rdual t = rd_c(0);
    for (int i = 0; i < 3; i++) {
      csub_real pu = k->Phi[(size_t)i * k->n + j], pt = k->Phi[(size_t)(3 + i) * k->n + j];
      t.v += pu * g[i].v + pt * tf[i].v;
      t.d += pu * g[i].d + pt * tf[i].d;
    }
    out[6 + j] = t;
  }
}

/* Column j of A (values): the side's (v_I, Ω_I) for the unit velocity j. */
static void side_acol(const side_kin *k, int j, csub_real o[6])
{
  memset(o, 0, 6 * sizeof *o);
  if (!k->flex) {
    o[j] = 1;
    return;
  }
  if (j < 3) {
    o[j] = 1;
  } else if (j < 6) {
    csub_real e[3] = {0, 0, 0}, c[3];
    e[j - 3] = 1;
    cross(e, k->r, c);
    csub_so3_rotate(k->R, c, o);
    for (int i = 0; i < 3; i++) o[3 + i] = k->E[3 * (j - 3) + i]; /* Eᵀ e_m = row m of E */
  } else {
    csub_real pu[3], pt[3];
    for (int i = 0; i < 3; i++) {
      pu[i] = k->Phi[(size_t)i * k->n + (j - 6)];
      pt[i] = k->Phi[(size_t)(3 + i) * k->n + (j - 6)];
    }
    csub_so3_rotate(k->R, pu, o);
    csub_so3_rotate(k->T, pt, o + 3);
  }
}

/* Rows of joint fj at the kinematics ka, kb: g, G (12 per row on (w_a, w_b)) and g_t
 * (explicit time rate, drivers). tdir = 1 adds the explicit time derivative to .d. */
static int joint_rows(const flex_joint *fj, const side_kin *ka, const side_kin *kb, csub_real t,
                      int tdir, rdual *g, rdual *G, rdual *gt)
{
  if (!fj->driver) {
    csub_rigid_joint_rows(&fj->jt, &ka->pose, &kb->pose, g, G);
    for (int r = 0; r < fj->nrows; r++) gt[r] = rd_c(0);
    return CSUB_OK;
  }
  csub_real psi[3];
  if (fj->law(fj->user, t, psi)) return CSUB_ERECOVERABLE;
  csub_real R[9], w[3], aw[3], aaw[3];
  csub_so3_exp((csub_real[3]){psi[0] * fj->axis[0], psi[0] * fj->axis[1], psi[0] * fj->axis[2]}, R);
  csub_so3_rotate(R, fj->w0, w);
  cross(fj->axis, w, aw);
  cross(fj->axis, aw, aaw);
  rdual wd[3], awd[3], ru[3], rtw[3], ud[3], Gw[3];
  for (int i = 0; i < 3; i++) {
    wd[i] = (rdual){w[i], tdir * psi[1] * aw[i]};
    awd[i] = (rdual){aw[i], tdir * psi[1] * aaw[i]};
    ud[i] = rd_c(fj->u[i]);
  }
  rd_rot(ka->pose.R, fj->u, ru);
  g[0] = rd_dot(ru, wd);
  rd_rot_t(ka->pose.R, wd, rtw);
  rd_cross(ud, rtw, Gw);
  for (int c = 0; c < 12; c++) G[c] = rd_c(0);
  for (int i = 0; i < 3; i++) G[3 + i] = Gw[i];
  gt[0] = rd_mul(rd_dot(ru, awd), (rdual){psi[1], tdir * psi[2]});
  return CSUB_OK;
}

/* G w + g_t of every row (duals: derivative from the poses' and velocities' parts). */
static void rows_gw(const flex_joint *fj, const side_kin *ka, const side_kin *kb, const rdual *G,
                    const rdual *gt, rdual *gw)
{
  for (int r = 0; r < fj->nrows; r++) {
    rdual t = gt[r];
    for (int i = 0; i < 3; i++) {
      t = rd_add(t, rd_mul(G[12 * r + i], ka->pose.v[i]));
      t = rd_add(t, rd_mul(G[12 * r + 3 + i], ka->pose.w[i]));
      t = rd_add(t, rd_mul(G[12 * r + 6 + i], kb->pose.v[i]));
      t = rd_add(t, rd_mul(G[12 * r + 9 + i], kb->pose.w[i]));
    }
    gw[r] = t;
  }
}

enum { FJ_MAXR = RIGID_MAX_ROWS };

void csub_flex_joint_values(const csub_rigid *s, const flex_joint *fj, csub_real t,
                            const csub_real *y, csub_real *g, csub_real *gw, csub_real *gdot)
{
  side_kin ka, kb;
  const flex_side *sd[2] = {&fj->a, &fj->b};
  side_kin *kk[2] = {&ka, &kb};
  for (int q = 0; q < 2; q++) {
    const flex_side *x = sd[q];
    const csub_real *dx = NULL, *dth = NULL, *dq = NULL;
    if (gdot && x->body >= 0) { /* positions moving with the velocities */
      dx = y + RB_N * x->body + RB_V;
      dth = y + RB_N * x->body + RB_OM;
      if (x->fb >= 0) dq = y + s->flex->fb[x->fb].off + s->flex->fb[x->fb].n;
    }
    side_eval(s, x, y, dx, dth, dq, kk[q]);
  }
  rdual gr[FJ_MAXR], G[12 * FJ_MAXR], gt[FJ_MAXR], gwr[FJ_MAXR];
  joint_rows(fj, &ka, &kb, t, gdot != NULL, gr, G, gt);
  rows_gw(fj, &ka, &kb, G, gt, gwr);
  for (int r = 0; r < fj->nrows; r++) {
    if (g) g[r] = gr[r].v;
    if (gw) gw[r] = gwr[r].v;
    if (gdot) gdot[r] = gwr[r].d;
  }
}

void csub_flex_joint_G(const csub_rigid *s, const flex_joint *fj, csub_real t, const csub_real *y,
                       csub_real *Ga, csub_real *Gb)
{
  side_kin ka, kb;
  side_eval(s, &fj->a, y, NULL, NULL, NULL, &ka);
  side_eval(s, &fj->b, y, NULL, NULL, NULL, &kb);
  rdual gr[FJ_MAXR], G[12 * FJ_MAXR], gt[FJ_MAXR];
  joint_rows(fj, &ka, &kb, t, 0, gr, G, gt);
  const side_kin *kk[2] = {&ka, &kb};
  csub_real *out[2] = {Ga, Gb};
  for (int q = 0; q < 2; q++) {
    int nv = csub_flex_side_nvel(s, q ? &fj->b : &fj->a);
    for (int j = 0; j < nv; j++) {
      csub_real c[6];
      side_acol(kk[q], j, c);
      for (int r = 0; r < fj->nrows; r++) {
        csub_real v = 0;
        for (int i = 0; i < 6; i++) v += G[12 * r + 6 * q + i].v * c[i];
        out[q][(size_t)r * nv + j] = v;
      }
    }
  }
}

/* State index of position p / velocity j of a side (−1: ground). */
static csub_index side_pos(const csub_rigid *s, const flex_side *sd, int p)
{
  if (sd->body < 0) return -1;
  if (p < 6) return RB_N * sd->body + p;
  return s->flex->fb[sd->fb].off + (p - 6);
}
static csub_index side_vel(const csub_rigid *s, const flex_side *sd, int j)
{
  if (sd->body < 0) return -1;
  if (j < 6) return RB_N * sd->body + RB_V + j;
  const flex_body *b = &s->flex->fb[sd->fb];
  return b->off + b->n + (j - 6);
}

/* Apply a torque law: −Rᵀ(τ a) on the Ω rows. */
static int torque_laws(csub_rigid *s, csub_real t, const csub_real *y, csub_real *F)
{
  struct csub_flex *f = s->flex;
  for (int k = 0; k < f->ntl; k++) {
    const flex_torque *L = &f->tl[k];
    csub_real out[3], R[9], tau[3], tb[3];
    if (L->law(L->user, t, out) || !isfinite(out[0])) return CSUB_ERECOVERABLE;
    csub_rigid_rotation(s, L->body, y, R);
    for (int i = 0; i < 3; i++) tau[i] = out[0] * L->axis[i];
    csub_so3_rotate_t(R, tau, tb);
    for (int i = 0; i < 3; i++) F[RB_N * L->body + RB_OM + i] -= tb[i];
  }
  return CSUB_OK;
}

int csub_flex_constraints_residual(csub_rigid *s, csub_real t, const csub_real *y, csub_real *F)
{
  struct csub_flex *f = s->flex;
  for (int j = 0; j < f->nfj; j++) {
    const flex_joint *fj = &f->fj[j];
    side_kin ka, kb;
    side_eval(s, &fj->a, y, NULL, NULL, NULL, &ka);
    side_eval(s, &fj->b, y, NULL, NULL, NULL, &kb);
    rdual g[FJ_MAXR], G[12 * FJ_MAXR], gt[FJ_MAXR], gw[FJ_MAXR];
    if (joint_rows(fj, &ka, &kb, t, 0, g, G, gt)) return CSUB_ERECOVERABLE;
    rows_gw(fj, &ka, &kb, G, gt, gw);
    const csub_real *lam = y + s->off_lam + fj->row0, *mu = y + s->off_mu + fj->row0;
    for (int r = 0; r < fj->nrows; r++) {
      F[s->off_lam + fj->row0 + r] = g[r].v;
      F[s->off_mu + fj->row0 + r] = gw[r].v;
    }
    const side_kin *kk[2] = {&ka, &kb};
    for (int q = 0; q < 2; q++) {
      const flex_side *sd = q ? &fj->b : &fj->a;
      if (sd->body < 0) continue;
      rdual fl[6], fm[6], *ob = f->rbuf;
      int nv = csub_flex_side_nvel(s, sd);
      for (int i = 0; i < 6; i++) {
        fl[i] = fm[i] = rd_c(0);
        for (int r = 0; r < fj->nrows; r++) {
          fl[i].v += G[12 * r + 6 * q + i].v * lam[r];
          fm[i].v += G[12 * r + 6 * q + i].v * mu[r];
        }
      }
      side_force(kk[q], fl, ob);
      for (int jv = 0; jv < nv; jv++) F[side_vel(s, sd, jv)] += ob[jv].v;
      side_force(kk[q], fm, ob);
      for (int jv = 0; jv < nv; jv++) F[side_pos(s, sd, jv)] += ob[jv].v;
    }
  }
  return torque_laws(s, t, y, F);
}

/* Local dofs of joint fj: [side a: body 12, q, u | side b | λ | μ]; returns the count. */
static int joint_dofs(const csub_rigid *s, const flex_joint *fj, csub_index *dofs, int base[4])
{
  int m = 0;
  const flex_side *sd[2] = {&fj->a, &fj->b};
  for (int q = 0; q < 2; q++) {
    base[q] = m;
    if (sd[q]->body < 0) continue;
    for (int k = 0; k < RB_N; k++) dofs[m++] = RB_N * sd[q]->body + k;
    if (sd[q]->iface >= 0) {
      const flex_body *b = &s->flex->fb[sd[q]->fb];
      for (int k = 0; k < 2 * b->n; k++) dofs[m++] = b->off + k;
    }
  }
  base[2] = m;
  for (int r = 0; r < fj->nrows; r++) dofs[m++] = s->off_lam + fj->row0 + r;
  base[3] = m;
  for (int r = 0; r < fj->nrows; r++) dofs[m++] = s->off_mu + fj->row0 + r;
  return m;
}

/* Local index of position p / velocity j of side q. */
static int loc_pos(const csub_rigid *s, const flex_side *sd, int base, int p)
{
  (void)s, (void)sd;
  return p < 6 ? base + p : base + RB_N + (p - 6);
}
static int loc_vel(const csub_rigid *s, const flex_side *sd, int base, int j)
{
  if (j < 6) return base + RB_V + j;
  return base + RB_N + s->flex->fb[sd->fb].n + (j - 6);
}

int csub_flex_constraints_pattern(csub_rigid *s, csub_sparse_pattern *p)
{
  struct csub_flex *f = s->flex;
  int rc = CSUB_OK, base[4];
  for (int k = 0; rc == CSUB_OK && k < f->nfb; k++) {
    const flex_body *b = &f->fb[k];
    int m = 0;
    for (int i = 0; i < RB_N; i++) f->dofs[m++] = RB_N * b->body + i;
    for (int i = 0; i < 2 * b->n; i++) f->dofs[m++] = b->off + i;
    rc = csub_sparse_pattern_add_block(p, m, f->dofs);
  }
  for (int j = 0; rc == CSUB_OK && j < f->nfj; j++) {
    int m = joint_dofs(s, &f->fj[j], f->dofs, base);
    rc = csub_sparse_pattern_add_block(p, m, f->dofs);
  }
  return rc;
}

/* Local block of joint fj (m × m, column-major into L). */
static int joint_block(csub_rigid *s, const flex_joint *fj, csub_real t, const csub_real *y, int m,
                       const int base[4], csub_real *L)
{
  memset(L, 0, sizeof(csub_real) * (size_t)m * m);
  const int nr = fj->nrows;
  const csub_real *lam = y + s->off_lam + fj->row0, *mu = y + s->off_mu + fj->row0;
  const flex_side *sd[2] = {&fj->a, &fj->b};
  side_kin k0[2];
  side_eval(s, sd[0], y, NULL, NULL, NULL, &k0[0]);
  side_eval(s, sd[1], y, NULL, NULL, NULL, &k0[1]);
  rdual g[FJ_MAXR], G[12 * FJ_MAXR], gt[FJ_MAXR], gw[FJ_MAXR];
  if (joint_rows(fj, &k0[0], &k0[1], t, 0, g, G, gt)) return CSUB_ERECOVERABLE;
  /* velocity and multiplier columns: (G A)_rj */
  for (int q = 0; q < 2; q++) {
    int nv = csub_flex_side_nvel(s, sd[q]);
    for (int j = 0; j < nv; j++) {
      csub_real c[6];
      side_acol(&k0[q], j, c);
      int lv = loc_vel(s, sd[q], base[q], j), lp = loc_pos(s, sd[q], base[q], j);
      for (int r = 0; r < nr; r++) {
        csub_real v = 0;
        for (int i = 0; i < 6; i++) v += G[12 * r + 6 * q + i].v * c[i];
        L[(base[3] + r) + (size_t)m * lv] = v; /* ∂(G w)/∂s */
        L[lv + (size_t)m * (base[2] + r)] = v; /* ∂(Aᵀ Gᵀ λ)/∂λ */
        L[lp + (size_t)m * (base[3] + r)] = v; /* ∂(Aᵀ Gᵀ μ)/∂μ */
      }
    }
  }
  /* position columns: one dual evaluation per direction; ϑ columns mapped by T(θ) */
  csub_real *colth = s->flex->col;
  for (int q = 0; q < 2; q++) {
    if (sd[q]->body < 0) continue;
    int np = csub_flex_side_nvel(s, sd[q]), nq = np - 6;
    memset(colth, 0, 3 * (size_t)m * sizeof *colth);
    for (int p = 0; p < np; p++) {
      csub_real e3[3] = {0, 0, 0};
      const csub_real *dx = NULL, *dth = NULL, *dq = NULL;
      csub_real *eq = s->flex->col + 3 * (size_t)m; /* unit vector of q (nq ≤ scratch) */
      if (p < 3)
        e3[p] = 1, dx = e3;
      else if (p < 6)
        e3[p - 3] = 1, dth = e3;
      else {
        memset(eq, 0, (size_t)nq * sizeof *eq);
        eq[p - 6] = 1;
        dq = eq;
      }
      side_kin kk[2];
      for (int w = 0; w < 2; w++) {
        if (w == q)
          side_eval(s, sd[w], y, dx, dth, dq, &kk[w]);
        else
          kk[w] = k0[w];
      }
      joint_rows(fj, &kk[0], &kk[1], t, 0, g, G, gt);
      rows_gw(fj, &kk[0], &kk[1], G, gt, gw);
      csub_real *col = (p >= 3 && p < 6) ? colth + (size_t)m * (p - 3)
                                         : L + (size_t)m * loc_pos(s, sd[q], base[q], p);
      for (int r = 0; r < nr; r++) {
        col[base[2] + r] += g[r].d;
        col[base[3] + r] += gw[r].d;
      }
      for (int w = 0; w < 2; w++) {
        if (sd[w]->body < 0) continue;
        rdual fl[6], fm[6], *out = s->flex->rbuf;
        int nv = csub_flex_side_nvel(s, sd[w]);
        for (int i = 0; i < 6; i++) {
          fl[i] = fm[i] = rd_c(0);
          for (int r = 0; r < nr; r++) {
            rdual Gi = G[12 * r + 6 * w + i];
            fl[i] = rd_add(fl[i], rd_scale(lam[r], Gi));
            fm[i] = rd_add(fm[i], rd_scale(mu[r], Gi));
          }
        }
        side_force(&kk[w], fl, out);
        for (int jv = 0; jv < nv; jv++) col[loc_vel(s, sd[w], base[w], jv)] += out[jv].d;
        side_force(&kk[w], fm, out);
        for (int jv = 0; jv < nv; jv++) col[loc_pos(s, sd[w], base[w], jv)] += out[jv].d;
      }
    }
    csub_real T[9];
    csub_so3_tangent(y + RB_N * sd[q]->body + RB_TH, T);
    for (int j = 0; j < 3; j++) {
      csub_real *dst = L + (size_t)m * (base[q] + RB_TH + j);
      for (int r = 0; r < m; r++)
        dst[r] += colth[r] * T[j] + colth[m + r] * T[3 + j] + colth[2 * (size_t)m + r] * T[6 + j];
    }
  }
  return CSUB_OK;
}

int csub_flex_constraints_jacobian(csub_rigid *s, csub_real t, const csub_real *y, csub_real cj)
{
  (void)cj;
  struct csub_flex *f = s->flex;
  int rc = CSUB_OK, base[4];
  for (int j = 0; rc == CSUB_OK && j < f->nfj; j++) {
    int m = joint_dofs(s, &f->fj[j], f->dofs, base);
    rc = joint_block(s, &f->fj[j], t, y, m, base, f->L);
    if (rc == CSUB_OK) rc = csub_sparse_add_block(s->J, m, f->dofs, f->L, 1.0);
  }
  for (int k = 0; rc == CSUB_OK && k < f->ntl; k++) { /* ∂(−Rᵀτ)/∂θ = −(Rᵀτ)~ T */
    const flex_torque *tl = &f->tl[k];
    csub_real out[3], R[9], tau[3], tb[3], T[9], H[9], B[9];
    if (tl->law(tl->user, t, out)) return CSUB_ERECOVERABLE;
    csub_rigid_rotation(s, tl->body, y, R);
    for (int i = 0; i < 3; i++) tau[i] = out[0] * tl->axis[i];
    csub_so3_rotate_t(R, tau, tb);
    csub_so3_hat(tb, H);
    csub_so3_tangent(y + RB_N * tl->body + RB_TH, T);
    csub_so3_compose(H, T, B);
    csub_real dense[9];
    csub_index rows[3], cols[3];
    for (int i = 0; i < 3; i++) {
      rows[i] = RB_N * tl->body + RB_OM + i;
      cols[i] = RB_N * tl->body + RB_TH + i;
      for (int jj = 0; jj < 3; jj++) dense[i + 3 * jj] = -B[3 * i + jj];
    }
    rc = csub_sparse_add_block_rect(s->J, 3, rows, 3, cols, dense, 1.0);
  }
  return rc;
}
