/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigid multibody system: creation, bodies, joints, springs, state layout and init. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"
#include "dyn/rigid/rigid_impl.h"

int csub_rigid_create(csub_context *ctx, const csub_rigid_options *opts, csub_rigid **out)
{
  if (!out) return CSUB_ERROR(ctx, CSUB_EINVAL, "rigid: out is NULL");
  *out = NULL;
  csub_rigid_options o = {0};
  if (opts) o = *opts;
  if (o.rtol < 0 || o.atol < 0 || o.rebase_angle < 0 || o.rebase_angle > 3 || o.max_step < 0 ||
      o.max_steps < 0 || o.max_order < 0 || o.max_order > 5 || o.ic_tol < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "rigid: invalid options");
  if (o.rtol == 0) o.rtol = 1e-8;
  if (o.atol == 0) o.atol = 1e-10;
  if (o.rebase_angle == 0) o.rebase_angle = 1.0;
  if (o.max_steps == 0) o.max_steps = 1000000;
  if (o.max_order == 0) o.max_order = 5;
  if (o.ic_tol == 0) o.ic_tol = 1e-13;
  csub_rigid *s = calloc(1, sizeof *s);
  if (!s) return CSUB_ERROR(ctx, CSUB_ENOMEM, "rigid: out of memory");
  s->ctx = ctx;
  s->opts = o;
  *out = s;
  return CSUB_OK;
}

void csub_rigid_free(csub_rigid **sys)
{
  if (!sys || !*sys) return;
  csub_rigid *s = *sys;
  csub_rigid_ida_free(s);
  csub_flex_free(&s->flex);
  csub_sparse_free(&s->J);
  free(s->body);
  free(s->joint);
  free(s->spring);
  free(s);
  *sys = NULL;
}

/* Grow an array of elements of size sz to hold n + 1 entries. */
static int grow(void **arr, csub_index *cap, csub_index n, size_t sz)
{
  if (n < *cap) return CSUB_OK;
  csub_index nc = *cap ? 2 * *cap : 8;
  void *p = realloc(*arr, (size_t)nc * sz);
  if (!p) return CSUB_ENOMEM;
  *arr = p;
  *cap = nc;
  return CSUB_OK;
}

static int all_finite(const csub_real *a, int n)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

/* Symmetric positive definite 3×3 by Cholesky (and symmetry to 1e-12 relative). */
static int spd3(const csub_real *J)
{
  csub_real mx = 0;
  for (int i = 0; i < 9; i++) mx = fmax(mx, fabs(J[i]));
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < i; j++)
      if (fabs(J[3 * i + j] - J[3 * j + i]) > 1e-12 * mx) return 0;
  csub_real l11 = J[0];
  if (!(l11 > 0)) return 0;
  l11 = sqrt(l11);
  csub_real l21 = J[3] / l11, l31 = J[6] / l11, d2 = J[4] - l21 * l21;
  if (!(d2 > 0)) return 0;
  csub_real l22 = sqrt(d2), l32 = (J[7] - l31 * l21) / l22, d3 = J[8] - l31 * l31 - l32 * l32;
  return d3 > 0;
}

int csub_rigid_add_body(csub_rigid *s, const csub_rigid_body_desc *d, csub_index *id)
{
  if (!s || !d) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  const csub_real *arrs[] = {d->inertia, d->position, d->rotation,      d->velocity,
                             d->omega,   d->force,    d->torque_global, d->torque_body};
  const int lens[] = {9, 3, 9, 3, 3, 3, 3, 3};
  for (int k = 0; k < 8; k++)
    if (!all_finite(arrs[k], lens[k]))
      return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: body data not finite");
  if (!(d->mass > 0) || !isfinite(d->mass))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: body mass %g must be > 0", d->mass);
  if (!spd3(d->inertia))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: inertia tensor not symmetric positive definite");
  csub_real RtR[9];
  csub_so3_compose_tn(d->rotation, d->rotation, RtR);
  for (int i = 0; i < 9; i++)
    if (fabs(RtR[i] - (i % 4 == 0)) > 1e-6)
      return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: body rotation not orthogonal");
  if (grow((void **)&s->body, &s->cap_b, s->nb, sizeof *s->body))
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  rigid_body *B = &s->body[s->nb];
  memset(B, 0, sizeof *B);
  B->m = d->mass;
  memcpy(B->J, d->inertia, sizeof B->J);
  /* exact orthonormalization through the logarithm (det 1 checked implicitly above) */
  csub_real th[3];
  csub_so3_log(d->rotation, th);
  csub_so3_exp(th, B->R0);
  memcpy(B->Rref, B->R0, sizeof B->R0);
  memcpy(B->x0, d->position, sizeof B->x0);
  memcpy(B->v0, d->velocity, sizeof B->v0);
  memcpy(B->w0, d->omega, sizeof B->w0);
  memcpy(B->f, d->force, sizeof B->f);
  memcpy(B->tg, d->torque_global, sizeof B->tg);
  memcpy(B->tb, d->torque_body, sizeof B->tb);
  if (id) *id = s->nb;
  s->nb++;
  return CSUB_OK;
}

int csub_rigid_add_joint(csub_rigid *s, const csub_rigid_joint_desc *d, csub_index *id)
{
  if (!s || !d) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  if (!all_finite(d->point, 3) || !all_finite(d->axis, 3))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: joint data not finite");
  rigid_joint jt;
  int rc = csub_rigid_joint_setup(s, d, &jt);
  if (rc) return rc;
  if (grow((void **)&s->joint, &s->cap_j, s->nj, sizeof *s->joint))
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  s->joint[s->nj] = jt;
  if (id) *id = s->nj;
  s->nj++;
  return CSUB_OK;
}

int csub_rigid_add_spring(csub_rigid *s, const csub_rigid_spring_desc *d, csub_index *id)
{
  if (!s || !d) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  if (d->body_a < 0 || d->body_a >= s->nb || d->body_b < -1 || d->body_b >= s->nb ||
      d->body_a == d->body_b)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: spring bodies invalid");
  if (!(d->stiffness >= 0) || !(d->damping >= 0) || !isfinite(d->stiffness) ||
      !isfinite(d->damping) || !isfinite(d->rest_length) || !all_finite(d->point_a, 3) ||
      !all_finite(d->point_b, 3))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: spring data invalid");
  rigid_spring sp = {.a = d->body_a, .b = d->body_b, .k = d->stiffness, .c = d->damping};
  const rigid_body *A = &s->body[sp.a];
  csub_real r[3], L2 = 0;
  for (int i = 0; i < 3; i++) {
    r[i] = d->point_a[i] - A->x0[i];
    L2 += (d->point_a[i] - d->point_b[i]) * (d->point_a[i] - d->point_b[i]);
  }
  csub_so3_rotate_t(A->R0, r, sp.sa);
  if (sp.b >= 0) {
    for (int i = 0; i < 3; i++) r[i] = d->point_b[i] - s->body[sp.b].x0[i];
    csub_so3_rotate_t(s->body[sp.b].R0, r, sp.sb);
  } else {
    memcpy(sp.sb, d->point_b, sizeof sp.sb);
  }
  sp.L0 = d->rest_length >= 0 ? d->rest_length : sqrt(L2);
  if (!(L2 > 0)) return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: spring end points coincide");
  if (grow((void **)&s->spring, &s->cap_s, s->ns, sizeof *s->spring))
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  s->spring[s->ns] = sp;
  if (id) *id = s->ns;
  s->ns++;
  return CSUB_OK;
}

int csub_rigid_init(csub_rigid *s, csub_real t0)
{
  if (!s) return CSUB_EINVAL;
  if (s->initialized || s->sun) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: init called twice");
  if (s->nb == 0) return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: no body");
  s->nc = 0;
  for (csub_index j = 0; j < s->nj; j++) {
    s->joint[j].row0 = s->nc;
    s->nc += s->joint[j].nrows;
  }
  csub_index nfd = 0; /* flexible bodies' q, q̇ (flex_setup.c) and their joints' rows */
  if (s->flex) {
    int rcf = csub_flex_layout(s);
    if (rcf) return rcf;
    nfd = s->flex->n_flex_dofs;
  }
  s->ny = RB_N * s->nb + nfd + 2 * s->nc;
  s->off_lam = RB_N * s->nb + nfd;
  s->off_mu = s->off_lam + s->nc;
  int rc = csub_rigid_build_pattern(s);
  if (rc == CSUB_OK) rc = csub_rigid_ida_setup(s, t0); /* vectors first: y lives in them */
  if (rc) return rc;
  for (csub_index b = 0; b < s->nb; b++) {
    csub_real *yb = s->y + RB_N * b;
    memcpy(s->body[b].Rref, s->body[b].R0, sizeof s->body[b].R0);
    for (int i = 0; i < 3; i++) {
      yb[RB_X + i] = s->body[b].x0[i];
      yb[RB_TH + i] = 0;
      yb[RB_V + i] = s->body[b].v0[i];
      yb[RB_OM + i] = s->body[b].w0[i];
    }
  }
  if (s->flex) csub_flex_initial_state(s);
  s->initialized = 1; /* the residual is usable from here */
  rc = csub_rigid_consistent_ic(s, t0);
  if (rc == CSUB_OK) rc = csub_rigid_ida_start(s, t0);
  if (rc) s->initialized = 0;
  s->t = t0;
  return rc;
}

csub_real csub_rigid_time(const csub_rigid *s) { return s ? s->t : 0; }
csub_index csub_rigid_num_bodies(const csub_rigid *s) { return s ? s->nb : 0; }
csub_index csub_rigid_num_joints(const csub_rigid *s) { return s ? s->nj : 0; }
csub_index csub_rigid_state_size(const csub_rigid *s) { return s && s->initialized ? s->ny : 0; }

int csub_rigid_get_state(const csub_rigid *s, csub_real *y, csub_real *yp)
{
  if (!s || !s->initialized) return CSUB_EINVAL;
  if (y) memcpy(y, s->y, sizeof(csub_real) * (size_t)s->ny);
  if (yp) memcpy(yp, s->yp, sizeof(csub_real) * (size_t)s->ny);
  return CSUB_OK;
}
