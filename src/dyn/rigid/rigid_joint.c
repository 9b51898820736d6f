/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Joint kinematics: body poses as duals, constraint rows g and their velocity matrix G. */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/rigid/rigid_impl.h"

void csub_rigid_rotation(const csub_rigid *s, csub_index b, const csub_real *y, csub_real R[9])
{
  csub_so3_compose_exp(s->body[b].Rref, y + RB_N * b + RB_TH, R);
}

/* Pose of body b with the directional derivative: δx = dx, δR = R hat(dth) (the
 * left-invariant increment ϑ: R exp(ϑ̃) to first order), δv = dv, δΩ = dw. */
void csub_rigid_pose(const csub_rigid *s, csub_index b, const csub_real *y, const csub_real *dx,
                     const csub_real *dth, const csub_real *dv, const csub_real *dw, rigid_pose *p)
{
  if (b < 0) { /* the ground: fixed identity pose */
    for (int i = 0; i < 3; i++) p->x[i] = p->v[i] = p->w[i] = rd_c(0);
    for (int i = 0; i < 9; i++) p->R[i] = rd_c(i % 4 == 0 ? 1.0 : 0.0);
    return;
  }
  const csub_real *yb = y + RB_N * b;
  csub_real R[9], dR[9] = {0}, H[9];
  csub_rigid_rotation(s, b, y, R);
  if (dth) {
    csub_so3_hat(dth, H);
    csub_so3_compose(R, H, dR);
  }
  for (int i = 0; i < 3; i++) {
    p->x[i] = (rdual){yb[RB_X + i], dx ? dx[i] : 0};
    p->v[i] = (rdual){yb[RB_V + i], dv ? dv[i] : 0};
    p->w[i] = (rdual){yb[RB_OM + i], dw ? dw[i] : 0};
  }
  for (int i = 0; i < 9; i++) p->R[i] = (rdual){R[i], dR[i]};
}

static void rd_const3(const csub_real a[3], rdual o[3])
{
  for (int i = 0; i < 3; i++) o[i] = rd_c(a[i]);
}

/* Three point-coincidence rows d = x_a + R_a s_a − x_b − R_b s_b (global):
 * ḋ = v_a − R_a s̃_a Ω_a − v_b + R_b s̃_b Ω_b. */
static void point_rows(const rigid_joint *jt, const rigid_pose *pa, const rigid_pose *pb, rdual *g,
                       rdual *G)
{
  rdual ra[3], rb[3];
  rd_rot(pa->R, jt->sa, ra);
  rd_rot(pb->R, jt->sb, rb);
  for (int i = 0; i < 3; i++) g[i] = rd_sub(rd_add(pa->x[i], ra[i]), rd_add(pb->x[i], rb[i]));
  for (int k = 0; k < 3; k++) {
    /* column k of R s̃ is R (s × e_k) */
    csub_real e[3] = {0, 0, 0}, ca[3], cb[3];
    e[k] = 1;
    ca[0] = jt->sa[1] * e[2] - jt->sa[2] * e[1];
    ca[1] = jt->sa[2] * e[0] - jt->sa[0] * e[2];
    ca[2] = jt->sa[0] * e[1] - jt->sa[1] * e[0];
    cb[0] = jt->sb[1] * e[2] - jt->sb[2] * e[1];
    cb[1] = jt->sb[2] * e[0] - jt->sb[0] * e[2];
    cb[2] = jt->sb[0] * e[1] - jt->sb[1] * e[0];
    rdual Ma[3], Mb[3];
    rd_rot(pa->R, ca, Ma);
    rd_rot(pb->R, cb, Mb);
    for (int i = 0; i < 3; i++) {
      rdual *Gi = G + 12 * i;
      Gi[k] = rd_c(i == k ? 1.0 : 0.0);
      Gi[3 + k] = rd_scale(-1.0, Ma[i]);
      Gi[6 + k] = rd_c(i == k ? -1.0 : 0.0);
      Gi[9 + k] = Mb[i];
    }
  }
}

/* One row g = (R_a u)·(R_b w): ġ = Ω_a·(u × R_aᵀR_b w) + Ω_b·(w × R_bᵀR_a u). */
static void dot_row(const csub_real u[3], const csub_real w[3], const rigid_pose *pa,
                    const rigid_pose *pb, rdual *g, rdual *G)
{
  rdual ca[3], cb[3], ta[3], tb[3], ud[3], wd[3], Ga[3], Gb[3];
  rd_rot(pa->R, u, ca);
  rd_rot(pb->R, w, cb);
  *g = rd_dot(ca, cb);
  rd_rot_t(pa->R, cb, ta);
  rd_rot_t(pb->R, ca, tb);
  rd_const3(u, ud);
  rd_const3(w, wd);
  rd_cross(ud, ta, Ga);
  rd_cross(wd, tb, Gb);
  for (int k = 0; k < 3; k++) {
    G[k] = G[6 + k] = rd_c(0);
    G[3 + k] = Ga[k];
    G[9 + k] = Gb[k];
  }
}

/* One planar row g = (R_a u)·d, d as in point_rows:
 * ġ = c·v_a + Ω_a·(u × R_aᵀ(x_a − p_b)) − c·v_b + Ω_b·((R_bᵀc) × s_b),  c = R_a u. */
static void planar_row(const rigid_joint *jt, const csub_real u[3], const rigid_pose *pa,
                       const rigid_pose *pb, rdual *g, rdual *G)
{
  rdual c[3], rb[3], ra[3], pbx[3], d[3], e[3], t[3], ud[3], Ga[3], ctb[3], sbd[3], Gb[3];
  rd_rot(pa->R, u, c);
  rd_rot(pa->R, jt->sa, ra);
  rd_rot(pb->R, jt->sb, rb);
  for (int i = 0; i < 3; i++) {
    pbx[i] = rd_add(pb->x[i], rb[i]);
    d[i] = rd_sub(rd_add(pa->x[i], ra[i]), pbx[i]);
    e[i] = rd_sub(pa->x[i], pbx[i]);
  }
  *g = rd_dot(c, d);
  rd_rot_t(pa->R, e, t);
  rd_const3(u, ud);
  rd_cross(ud, t, Ga);
  rd_rot_t(pb->R, c, ctb);
  rd_const3(jt->sb, sbd);
  rd_cross(ctb, sbd, Gb);
  for (int k = 0; k < 3; k++) {
    G[k] = c[k];
    G[3 + k] = Ga[k];
    G[6 + k] = rd_scale(-1.0, c[k]);
    G[9 + k] = Gb[k];
  }
}

void csub_rigid_joint_rows(const rigid_joint *jt, const rigid_pose *pa, const rigid_pose *pb,
                           rdual *g, rdual *G)
{
  switch (jt->kind) {
  case CSUB_RIGID_SPHERICAL:
    point_rows(jt, pa, pb, g, G);
    break;
  case CSUB_RIGID_REVOLUTE:
    point_rows(jt, pa, pb, g, G);
    for (int r = 0; r < 2; r++) dot_row(jt->ua[r], jt->wb[r], pa, pb, g + 3 + r, G + 12 * (3 + r));
    break;
  case CSUB_RIGID_CLAMP:
    point_rows(jt, pa, pb, g, G);
    for (int r = 0; r < 3; r++) dot_row(jt->ua[r], jt->wb[r], pa, pb, g + 3 + r, G + 12 * (3 + r));
    break;
  case CSUB_RIGID_PLANAR_REVOLUTE:
    for (int r = 0; r < 2; r++) planar_row(jt, jt->ua[r], pa, pb, g + r, G + 12 * r);
    break;
  }
}

/* Two unit vectors completing the unit vector a to a right-handed orthonormal triad. */
static void perpendicular(const csub_real a[3], csub_real e1[3], csub_real e2[3])
{
  int k = fabs(a[0]) <= fabs(a[1]) ? (fabs(a[0]) <= fabs(a[2]) ? 0 : 2)
                                   : (fabs(a[1]) <= fabs(a[2]) ? 1 : 2);
  csub_real t[3] = {0, 0, 0};
  t[k] = 1;
  e1[0] = a[1] * t[2] - a[2] * t[1];
  e1[1] = a[2] * t[0] - a[0] * t[2];
  e1[2] = a[0] * t[1] - a[1] * t[0];
  csub_real n = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (int i = 0; i < 3; i++) e1[i] /= n;
  e2[0] = a[1] * e1[2] - a[2] * e1[1];
  e2[1] = a[2] * e1[0] - a[0] * e1[2];
  e2[2] = a[0] * e1[1] - a[1] * e1[0];
}

/* Body-fixed joint data from the global description in the bodies' poses at add time. */
int csub_rigid_joint_setup(csub_rigid *s, const csub_rigid_joint_desc *d, rigid_joint *jt)
{
  static const int rows[] = {6, 5, 3, 2};
  if ((int)d->kind < 0 || (int)d->kind > 3)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: unknown joint kind %d", (int)d->kind);
  if (d->body_a < 0 || d->body_a >= s->nb || d->body_b >= s->nb || d->body_b < -1 ||
      d->body_a == d->body_b)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: joint bodies %lld, %lld invalid",
                      (long long)d->body_a, (long long)d->body_b);
  memset(jt, 0, sizeof *jt);
  jt->kind = d->kind;
  jt->a = d->body_a;
  jt->b = d->body_b;
  jt->nrows = rows[d->kind];
  const rigid_body *A = &s->body[jt->a];
  const rigid_body *B = jt->b >= 0 ? &s->body[jt->b] : NULL;
  csub_real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const csub_real *RA = A->R0, *RB = B ? B->R0 : I;
  csub_real r[3];
  for (int i = 0; i < 3; i++) r[i] = d->point[i] - A->x0[i];
  csub_so3_rotate_t(RA, r, jt->sa);
  for (int i = 0; i < 3; i++) r[i] = d->point[i] - (B ? B->x0[i] : 0);
  csub_so3_rotate_t(RB, r, jt->sb);
  csub_real ax[3], e1[3], e2[3];
  csub_real n = sqrt(d->axis[0] * d->axis[0] + d->axis[1] * d->axis[1] + d->axis[2] * d->axis[2]);
  if (jt->kind == CSUB_RIGID_REVOLUTE || jt->kind == CSUB_RIGID_PLANAR_REVOLUTE) {
    if (!(n > 0) || !isfinite(n))
      return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: joint axis is zero or not finite");
    for (int i = 0; i < 3; i++) ax[i] = d->axis[i] / n;
    perpendicular(ax, e1, e2);
  }
  if (jt->kind == CSUB_RIGID_REVOLUTE) { /* axis of a stays normal to e1, e2 of b */
    csub_so3_rotate_t(RA, ax, jt->ua[0]);
    csub_so3_rotate_t(RA, ax, jt->ua[1]);
    csub_so3_rotate_t(RB, e1, jt->wb[0]);
    csub_so3_rotate_t(RB, e2, jt->wb[1]);
  } else if (jt->kind == CSUB_RIGID_CLAMP) { /* pairs (c2, c3), (c3, c1), (c1, c2) */
    for (int k = 0; k < 3; k++) {
      csub_real cu[3] = {0, 0, 0}, cw[3] = {0, 0, 0};
      cu[(k + 1) % 3] = 1;
      cw[(k + 2) % 3] = 1;
      csub_so3_rotate_t(RA, cu, jt->ua[k]);
      csub_so3_rotate_t(RB, cw, jt->wb[k]);
    }
  } else if (jt->kind == CSUB_RIGID_PLANAR_REVOLUTE) {
    csub_so3_rotate_t(RA, e1, jt->ua[0]);
    csub_so3_rotate_t(RA, e2, jt->ua[1]);
  }
  return CSUB_OK;
}
