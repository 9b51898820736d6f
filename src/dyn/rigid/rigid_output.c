/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Outputs of the rigid system: body states, joint reactions, energy, momentum, drift. */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"
#include "dyn/rigid/rigid_impl.h"

int csub_rigid_body_state(const csub_rigid *s, csub_index b, csub_real x[3], csub_real R[9],
                          csub_real v[3], csub_real omega[3])
{
  if (!s || b < 0 || b >= s->nb) return CSUB_EINVAL;
  const rigid_body *B = &s->body[b];
  if (!s->initialized) { /* the state given at add */
    if (x) memcpy(x, B->x0, 3 * sizeof *x);
    if (R) memcpy(R, B->R0, 9 * sizeof *R);
    if (v) memcpy(v, B->v0, 3 * sizeof *v);
    if (omega) memcpy(omega, B->w0, 3 * sizeof *omega);
    return CSUB_OK;
  }
  const csub_real *yb = s->y + RB_N * b;
  if (x) memcpy(x, yb + RB_X, 3 * sizeof *x);
  if (R) csub_rigid_rotation(s, b, s->y, R);
  if (v) memcpy(v, yb + RB_V, 3 * sizeof *v);
  if (omega) memcpy(omega, yb + RB_OM, 3 * sizeof *omega);
  return CSUB_OK;
}

/* The constraint forces on body a are −G_aᵀλ: a force −G_vᵀλ (global) and a moment
 * −G_Ωᵀλ about the COM in body axes (virtual power F·v + τ·Ω). */
int csub_rigid_joint_reaction(const csub_rigid *s, csub_index j, csub_real F[3], csub_real M[3])
{
  if (!s || !s->initialized || j < 0 || j >= s->nj) return CSUB_EINVAL;
  const rigid_joint *jt = &s->joint[j];
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  csub_rigid_pose(s, jt->a, s->y, NULL, NULL, NULL, NULL, &pa);
  csub_rigid_pose(s, jt->b, s->y, NULL, NULL, NULL, NULL, &pb);
  csub_rigid_joint_rows(jt, &pa, &pb, g, G);
  const csub_real *lam = s->y + s->off_lam + jt->row0;
  csub_real f[3] = {0, 0, 0}, tb[3] = {0, 0, 0}, R[9], tc[3], r[3], rxf[3];
  for (int q = 0; q < jt->nrows; q++)
    for (int i = 0; i < 3; i++) {
      f[i] -= G[12 * q + i].v * lam[q];
      tb[i] -= G[12 * q + 3 + i].v * lam[q];
    }
  csub_rigid_rotation(s, jt->a, s->y, R);
  csub_so3_rotate(R, tb, tc);
  csub_so3_rotate(R, jt->sa, r); /* joint point − COM */
  rxf[0] = r[1] * f[2] - r[2] * f[1];
  rxf[1] = r[2] * f[0] - r[0] * f[2];
  rxf[2] = r[0] * f[1] - r[1] * f[0];
  for (int i = 0; i < 3; i++) {
    if (F) F[i] = f[i];
    if (M) M[i] = tc[i] - rxf[i]; /* moment about the joint point */
  }
  return CSUB_OK;
}

void csub_rigid_energy(const csub_rigid *s, csub_real *kinetic, csub_real *potential)
{
  csub_real T = 0, V = 0;
  if (s && s->initialized) {
    for (csub_index b = 0; b < s->nb; b++) {
      const rigid_body *B = &s->body[b];
      const csub_real *yb = s->y + RB_N * b, *w = yb + RB_OM;
      int fk = csub_flex_is_flex(s, b);
      if (fk >= 0) { /* flexible body: ½wᵀMw and the strain energy (flex_inertia.c) */
        csub_real Tf = 0, Wf = 0;
        csub_flex_energy(s, fk, s->y, &Tf, &Wf);
        T += Tf;
        V += Wf + csub_flex_gravity_potential(s, fk, s->y);
        for (int i = 0; i < 3; i++) V -= B->f[i] * yb[RB_X + i];
        continue;
      }
      for (int i = 0; i < 3; i++) {
        T += 0.5 * B->m * yb[RB_V + i] * yb[RB_V + i];
        for (int j = 0; j < 3; j++) T += 0.5 * w[i] * B->J[3 * i + j] * w[j];
        V -= (B->m * s->opts.gravity[i] + B->f[i]) * yb[RB_X + i];
      }
    }
    for (csub_index k = 0; k < s->ns; k++) {
      const rigid_spring *sp = &s->spring[k];
      rigid_pose pa, pb;
      csub_rigid_pose(s, sp->a, s->y, NULL, NULL, NULL, NULL, &pa);
      csub_rigid_pose(s, sp->b, s->y, NULL, NULL, NULL, NULL, &pb);
      rdual ra[3], rb[3];
      rd_rot(pa.R, sp->sa, ra);
      rd_rot(pb.R, sp->sb, rb);
      csub_real L2 = 0;
      for (int i = 0; i < 3; i++) {
        csub_real d = pa.x[i].v + ra[i].v - pb.x[i].v - rb[i].v;
        L2 += d * d;
      }
      csub_real e = sqrt(L2) - sp->L0;
      V += 0.5 * sp->k * e * e;
    }
  }
  if (kinetic) *kinetic = T;
  if (potential) *potential = V;
}

void csub_rigid_momentum(const csub_rigid *s, csub_real p[3], csub_real L[3])
{
  csub_real P[3] = {0, 0, 0}, A[3] = {0, 0, 0};
  if (s && s->initialized)
    for (csub_index b = 0; b < s->nb; b++) {
      const rigid_body *B = &s->body[b];
      const csub_real *yb = s->y + RB_N * b, *x = yb + RB_X, *v = yb + RB_V, *w = yb + RB_OM;
      csub_real R[9], Jw[3], h[3];
      int fk = csub_flex_is_flex(s, b);
      if (fk >= 0) {
        csub_real pf[3], Lf[3];
        csub_flex_momentum(s, fk, s->y, pf, Lf);
        for (int i = 0; i < 3; i++) P[i] += pf[i], A[i] += Lf[i];
        continue;
      }
      csub_rigid_rotation(s, b, s->y, R);
      for (int i = 0; i < 3; i++)
        Jw[i] = B->J[3 * i] * w[0] + B->J[3 * i + 1] * w[1] + B->J[3 * i + 2] * w[2];
      csub_so3_rotate(R, Jw, h);
      A[0] += B->m * (x[1] * v[2] - x[2] * v[1]) + h[0];
      A[1] += B->m * (x[2] * v[0] - x[0] * v[2]) + h[1];
      A[2] += B->m * (x[0] * v[1] - x[1] * v[0]) + h[2];
      for (int i = 0; i < 3; i++) P[i] += B->m * v[i];
    }
  if (p) memcpy(p, P, sizeof P);
  if (L) memcpy(L, A, sizeof A);
}

void csub_rigid_constraint_error(const csub_rigid *s, csub_real *g_max, csub_real *gv_max)
{
  csub_real gm = 0, vm = 0;
  if (s && s->initialized)
    for (csub_index j = 0; j < s->nj; j++) {
      const rigid_joint *jt = &s->joint[j];
      rigid_pose pa, pb;
      rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
      csub_rigid_pose(s, jt->a, s->y, NULL, NULL, NULL, NULL, &pa);
      csub_rigid_pose(s, jt->b, s->y, NULL, NULL, NULL, NULL, &pb);
      csub_rigid_joint_rows(jt, &pa, &pb, g, G);
      for (int r = 0; r < jt->nrows; r++) {
        csub_real gw = 0;
        for (int k = 0; k < 3; k++)
          gw += G[12 * r + k].v * pa.v[k].v + G[12 * r + 3 + k].v * pa.w[k].v +
                G[12 * r + 6 + k].v * pb.v[k].v + G[12 * r + 9 + k].v * pb.w[k].v;
        gm = fmax(gm, fabs(g[r].v));
        vm = fmax(vm, fabs(gw));
      }
    }
  if (s && s->initialized && s->flex)
    for (int j = 0; j < s->flex->nfj; j++) {
      const flex_joint *fj = &s->flex->fj[j];
      csub_real g[RIGID_MAX_ROWS], gw[RIGID_MAX_ROWS];
      csub_flex_joint_values(s, fj, s->t, s->y, g, gw, NULL);
      for (int r = 0; r < fj->nrows; r++) {
        gm = fmax(gm, fabs(g[r]));
        vm = fmax(vm, fabs(gw[r]));
      }
    }
  if (g_max) *g_max = gm;
  if (gv_max) *gv_max = vm;
}
