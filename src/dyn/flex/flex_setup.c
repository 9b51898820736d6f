/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Set-up of flexible joints, drivers and torque laws; state layout; outputs of flexible bodies. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"

static int flex_ensure(csub_rigid *s)
{
  if (s->flex) return CSUB_OK;
  s->flex = calloc(1, sizeof *s->flex);
  return s->flex ? CSUB_OK : CSUB_ENOMEM;
}

/* Grow an array of elements of size sz to hold n + 1 entries. */
static int grow(void **arr, int *cap, int n, size_t sz)
{
  if (n < *cap) return CSUB_OK;
  int nc = *cap ? 2 * *cap : 4;
  void *p = realloc(*arr, (size_t)nc * sz);
  if (!p) return CSUB_ENOMEM;
  *arr = p;
  *cap = nc;
  return CSUB_OK;
}

static int unit_axis(const csub_real a[3], csub_real o[3])
{
  csub_real n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!(n > 0) || !isfinite(n)) return 0;
  for (int i = 0; i < 3; i++) o[i] = a[i] / n;
  return 1;
}

/* Pose of a side in the initial configuration (q0): x, R. */
static void side_pose0(const csub_rigid *s, const flex_side *sd, csub_real x[3], csub_real R[9])
{
  const rigid_body *B = &s->body[sd->body];
  memcpy(x, B->x0, 3 * sizeof *x);
  memcpy(R, B->R0, 9 * sizeof *R);
  if (sd->iface < 0) return;
  const flex_body *b = &s->flex->fb[sd->fb];
  const flex_iface *I = &b->ifc[sd->iface];
  csub_real r[3], th[3] = {0, 0, 0}, Rr[3], E[9];
  for (int i = 0; i < 3; i++) {
    r[i] = I->X[i];
    for (int j = 0; j < b->n; j++) {
      r[i] += I->Phi[(size_t)i * b->n + j] * b->q0[j];
      th[i] += I->Phi[(size_t)(3 + i) * b->n + j] * b->q0[j];
    }
  }
  csub_so3_rotate(B->R0, r, Rr);
  for (int i = 0; i < 3; i++) x[i] += Rr[i];
  csub_so3_exp(th, E);
  csub_so3_compose(B->R0, E, R);
}

static int make_side(csub_rigid *s, csub_index body, csub_index point, flex_side *sd)
{
  sd->body = body;
  sd->fb = -1;
  sd->iface = -1;
  if (body < 0) {
    if (point >= 0) return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: the ground has no interface");
    return CSUB_OK;
  }
  sd->fb = csub_flex_is_flex(s, body);
  if (point < 0) return CSUB_OK;
  if (sd->fb < 0)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: body %lld is not flexible (interface %lld)",
                      (long long)body, (long long)point);
  int rc = csub_flex_iface(s, sd->fb, point, &sd->iface);
  return rc == CSUB_ENOMEM ? CSUB_ERROR(s->ctx, rc, "rigid: out of memory") : rc;
}

/* Append a set-up joint (or driver) to the flexible system's list; its index in *id. */
static int append_joint(csub_rigid *s, const flex_joint *fj, csub_index *id)
{
  struct csub_flex *f = s->flex;
  if (grow((void **)&f->fj, &f->cap_fj, f->nfj, sizeof *f->fj))
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  f->fj[f->nfj] = *fj;
  if (id) *id = f->nfj;
  f->nfj++;
  return CSUB_OK;
}

int csub_rigid_add_flex_joint(csub_rigid *s, const csub_rigid_flex_joint_desc *d, csub_index *id)
{
  if (!s || !d) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  if (d->kind != CSUB_RIGID_CLAMP && d->kind != CSUB_RIGID_REVOLUTE &&
      d->kind != CSUB_RIGID_SPHERICAL)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: flexible joint kind %d not supported",
                      (int)d->kind);
  if (d->body_a < 0 || d->body_a >= s->nb || d->body_b < -1 || d->body_b >= s->nb ||
      (d->body_a == d->body_b && d->point_a == d->point_b))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: flexible joint sides invalid");
  for (int i = 0; i < 3; i++)
    if (!isfinite(d->point[i]) || !isfinite(d->axis[i]))
      return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: joint data not finite");
  if (flex_ensure(s)) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  flex_joint fj;
  memset(&fj, 0, sizeof fj);
  int rc = make_side(s, d->body_a, d->point_a, &fj.a);
  if (rc == CSUB_OK) rc = make_side(s, d->body_b, d->point_b, &fj.b);
  if (rc) return rc;
  /* the rigid set-up on two virtual bodies at the sides' initial poses */
  rigid_body vb[2];
  memset(vb, 0, sizeof vb);
  side_pose0(s, &fj.a, vb[0].x0, vb[0].R0);
  if (fj.b.body >= 0) side_pose0(s, &fj.b, vb[1].x0, vb[1].R0);
  csub_rigid tmp;
  memset(&tmp, 0, sizeof tmp);
  tmp.ctx = s->ctx;
  tmp.body = vb;
  tmp.nb = 2;
  csub_rigid_joint_desc jd = {.kind = d->kind, .body_a = 0, .body_b = fj.b.body >= 0 ? 1 : -1};
  memcpy(jd.point, d->point, sizeof jd.point);
  memcpy(jd.axis, d->axis, sizeof jd.axis);
  if ((rc = csub_rigid_joint_setup(&tmp, &jd, &fj.jt))) return rc;
  fj.nrows = fj.jt.nrows;
  return append_joint(s, &fj, id);
}

int csub_rigid_add_driver(csub_rigid *s, csub_index body, const csub_real axis[3],
                          csub_rigid_law_fn law, void *user, csub_index *id)
{
  if (!s || !axis) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  flex_joint fj;
  memset(&fj, 0, sizeof fj);
  if (body < 0 || body >= s->nb || !law || !unit_axis(axis, fj.axis))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: driver body, axis or law invalid");
  if (flex_ensure(s)) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  fj.driver = 1;
  fj.nrows = 1;
  fj.law = law;
  fj.user = user;
  fj.a = (flex_side){body, csub_flex_is_flex(s, body), -1};
  fj.b = (flex_side){-1, -1, -1};
  /* e1 ⟂ axis (global), u = R0ᵀ e1 in the body, w0 = axis × e1: g = sin(φ − ψ) */
  const csub_real *a = fj.axis;
  int k = fabs(a[0]) <= fabs(a[1]) ? (fabs(a[0]) <= fabs(a[2]) ? 0 : 2)
                                   : (fabs(a[1]) <= fabs(a[2]) ? 1 : 2);
  csub_real t[3] = {0, 0, 0}, e1[3];
  t[k] = 1;
  e1[0] = a[1] * t[2] - a[2] * t[1];
  e1[1] = a[2] * t[0] - a[0] * t[2];
  e1[2] = a[0] * t[1] - a[1] * t[0];
  unit_axis(e1, e1);
  csub_so3_rotate_t(s->body[body].R0, e1, fj.u);
  fj.w0[0] = a[1] * e1[2] - a[2] * e1[1];
  fj.w0[1] = a[2] * e1[0] - a[0] * e1[2];
  fj.w0[2] = a[0] * e1[1] - a[1] * e1[0];
  return append_joint(s, &fj, id);
}

int csub_rigid_add_torque_law(csub_rigid *s, csub_index body, const csub_real axis[3],
                              csub_rigid_law_fn law, void *user)
{
  if (!s || !axis) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  flex_torque tl = {.body = body, .law = law, .user = user};
  if (body < 0 || body >= s->nb || !law || !unit_axis(axis, tl.axis))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: torque law body, axis or law invalid");
  if (flex_ensure(s)) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  struct csub_flex *f = s->flex;
  if (grow((void **)&f->tl, &f->cap_tl, f->ntl, sizeof *f->tl))
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  f->tl[f->ntl++] = tl;
  return CSUB_OK;
}

int csub_flex_layout(csub_rigid *s)
{
  struct csub_flex *f = s->flex;
  f->of_body = malloc((size_t)(s->nb > 0 ? s->nb : 1) * sizeof *f->of_body);
  if (!f->of_body) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  for (csub_index b = 0; b < s->nb; b++) f->of_body[b] = -1;
  csub_index off = RB_N * s->nb;
  int nmax = 0, nloc = 0;
  for (int k = 0; k < f->nfb; k++) {
    flex_body *b = &f->fb[k];
    f->of_body[b->body] = k;
    b->off = off;
    off += 2 * b->n;
    if (b->n > nmax) nmax = b->n;
    if (RB_N + 2 * b->n > nloc) nloc = RB_N + 2 * b->n;
  }
  f->n_flex_dofs = off - RB_N * s->nb;
  f->nc_rigid = s->nc;
  for (int j = 0; j < f->nfj; j++) {
    flex_joint *fj = &f->fj[j];
    fj->row0 = s->nc;
    s->nc += fj->nrows;
    int m = 2 * fj->nrows;
    const flex_side *sd[2] = {&fj->a, &fj->b};
    for (int q = 0; q < 2; q++)
      if (sd[q]->body >= 0) m += RB_N + (sd[q]->iface >= 0 ? 2 * f->fb[sd[q]->fb].n : 0);
    if (m > nloc) nloc = m;
  }
  f->nloc_max = nloc;
  f->L = malloc((size_t)nloc * nloc * sizeof *f->L);
  f->dofs = malloc((size_t)nloc * sizeof *f->dofs);
  f->col = malloc((3 * (size_t)nloc + 3 * (6 + (size_t)nmax)) * sizeof *f->col);
  f->rbuf = malloc((6 + (size_t)nmax) * sizeof *f->rbuf);
  if (!f->L || !f->dofs || !f->col || !f->rbuf)
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  return CSUB_OK;
}

void csub_flex_initial_state(csub_rigid *s)
{
  for (int k = 0; k < s->flex->nfb; k++) {
    const flex_body *b = &s->flex->fb[k];
    memcpy(s->y + b->off, b->q0, (size_t)b->n * sizeof *s->y);
    memcpy(s->y + b->off + b->n, b->u0, (size_t)b->n * sizeof *s->y);
  }
}

/* ------------------------------------------------------------------ outputs */

int csub_rigid_flex_size(const csub_rigid *s, csub_index body)
{
  if (!s || body < 0 || body >= s->nb) return 0;
  int k = csub_flex_is_flex(s, body);
  return k < 0 ? 0 : s->flex->fb[k].n;
}

int csub_rigid_flex_coords(const csub_rigid *s, csub_index body, csub_real *q, csub_real *qdot)
{
  if (!s || body < 0 || body >= s->nb) return CSUB_EINVAL;
  int k = csub_flex_is_flex(s, body);
  if (k < 0) return CSUB_EINVAL;
  const flex_body *b = &s->flex->fb[k];
  const csub_real *q0 = s->initialized ? s->y + b->off : b->q0;
  const csub_real *u0 = s->initialized ? s->y + b->off + b->n : b->u0;
  if (q) memcpy(q, q0, (size_t)b->n * sizeof *q);
  if (qdot) memcpy(qdot, u0, (size_t)b->n * sizeof *qdot);
  return CSUB_OK;
}

int csub_rigid_flex_point(const csub_rigid *s, csub_index body, csub_index point, csub_real u[6])
{
  if (!s || !u || body < 0 || body >= s->nb) return CSUB_EINVAL;
  int k = csub_flex_is_flex(s, body);
  if (k < 0) return CSUB_EINVAL;
  const flex_body *b = &s->flex->fb[k];
  if (point < 0 || point >= csub_fe_n_points(b->fe)) return CSUB_EINVAL;
  const csub_real *q = s->initialized ? s->y + b->off : b->q0;
  for (int d = 0; d < 6; d++) {
    csub_index r = csub_fe_dof_index(b->fe, point, d);
    u[d] = 0;
    if (r == CSUB_FE_SLAVE) return CSUB_EINVAL;
    if (r < 0) continue;
    for (int j = 0; j < b->n; j++) u[d] += b->P[r + (size_t)b->N * j] * q[j];
  }
  return CSUB_OK;
}

csub_real csub_rigid_flex_strain(const csub_rigid *s)
{
  csub_real W = 0;
  if (!s || !s->flex || !s->initialized) return 0;
  for (int k = 0; k < s->flex->nfb; k++) {
    csub_real w = 0;
    csub_flex_energy(s, k, s->y, NULL, &w);
    W += w;
  }
  return W;
}

int csub_rigid_driver_torque(const csub_rigid *s, csub_index id, csub_real *tau)
{
  if (!s || !tau || !s->initialized || !s->flex || id < 0 || id >= s->flex->nfj ||
      !s->flex->fj[id].driver)
    return CSUB_EINVAL;
  const flex_joint *fj = &s->flex->fj[id];
  int nv = csub_flex_side_nvel(s, &fj->a);
  csub_real *Ga = s->flex->col, Gb[1];
  csub_flex_joint_G(s, fj, s->t, s->y, Ga, Gb);
  /* the joint's moment on the body is −G_Ωᵀλ (frame axes); about the global axis */
  csub_real lam = s->y[s->off_lam + fj->row0], m[3], R[9], mg[3];
  for (int i = 0; i < 3; i++) m[i] = -Ga[3 + i] * lam;
  (void)nv;
  csub_rigid_rotation(s, fj->a.body, s->y, R);
  csub_so3_rotate(R, m, mg);
  *tau = mg[0] * fj->axis[0] + mg[1] * fj->axis[1] + mg[2] * fj->axis[2];
  return CSUB_OK;
}
