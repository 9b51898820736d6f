/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linear spring–dampers between body points: generalized forces in dual arithmetic. */
#include <math.h>

#include "dyn/rigid/rigid_impl.h"

/* o = R u for a dual matrix and a dual vector. */
static void rot_dual(const rdual R[9], const rdual u[3], rdual o[3])
{
  rdual t[3];
  for (int i = 0; i < 3; i++)
    t[i] = rd_add(rd_add(rd_mul(R[3 * i], u[0]), rd_mul(R[3 * i + 1], u[1])),
                  rd_mul(R[3 * i + 2], u[2]));
  o[0] = t[0], o[1] = t[1], o[2] = t[2];
}

/* Point p = x + R s and its velocity ṗ = v + R (Ω × s). */
static void point_state(const rigid_pose *p, const csub_real s[3], rdual x[3], rdual xd[3])
{
  rdual sd[3] = {rd_c(s[0]), rd_c(s[1]), rd_c(s[2])}, ws[3], r[3], rv[3];
  rd_rot(p->R, s, r);
  rd_cross(p->w, sd, ws);
  rot_dual(p->R, ws, rv);
  for (int i = 0; i < 3; i++) {
    x[i] = rd_add(p->x[i], r[i]);
    xd[i] = rd_add(p->v[i], rv[i]);
  }
}

/* f = k (L − L0) + c L̇ along e = d/L, d = p_a − p_b: F_a = −f e, F_b = f e;
 * body torques τ = s × (Rᵀ F) (virtual power F·δp = F·δx + (s × RᵀF)·δϑ). */
int csub_rigid_spring_force(const rigid_spring *sp, const rigid_pose *pa, const rigid_pose *pb,
                            rdual Q[12])
{
  rdual xa[3], va[3], xb[3], vb[3], d[3], dd[3];
  point_state(pa, sp->sa, xa, va);
  point_state(pb, sp->sb, xb, vb);
  for (int i = 0; i < 3; i++) {
    d[i] = rd_sub(xa[i], xb[i]);
    dd[i] = rd_sub(va[i], vb[i]);
  }
  rdual L2 = rd_dot(d, d);
  if (!(L2.v > 1e-300) || !isfinite(L2.v)) return CSUB_ERECOVERABLE;
  rdual L = rd_sqrt(L2);
  rdual Ld = rd_div(rd_dot(d, dd), L);
  rdual f = rd_add(rd_scale(sp->k, rd_sub(L, rd_c(sp->L0))), rd_scale(sp->c, Ld));
  rdual q = rd_div(f, L);
  rdual Fa[3], Fb[3], ta[3], tb[3], sa[3], sb[3];
  for (int i = 0; i < 3; i++) {
    Fa[i] = rd_scale(-1.0, rd_mul(q, d[i]));
    Fb[i] = rd_mul(q, d[i]);
    sa[i] = rd_c(sp->sa[i]);
    sb[i] = rd_c(sp->sb[i]);
  }
  rd_rot_t(pa->R, Fa, ta);
  rd_rot_t(pb->R, Fb, tb);
  rd_cross(sa, ta, ta);
  rd_cross(sb, tb, tb);
  for (int i = 0; i < 3; i++) {
    Q[i] = Fa[i];
    Q[3 + i] = ta[i];
    Q[6 + i] = Fb[i];
    Q[9 + i] = tb[i];
  }
  return CSUB_OK;
}
