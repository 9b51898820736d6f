/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Flexible bodies: a reduced substructure on a body's free frame, its constant inertia operators. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/so3.h"
#include "corosub/sparse.h"
#include "dyn/flex/flex_impl.h"
#include "dyn/reduced_inertia.h"

/*
 * The operators are those of the prescribed-frame reduced kind (src/dyn/sub_reduced.c,
 * docs/dynamics.md §4a) for the three frame axes e_x, e_y, e_z, so that a frame turning
 * about a fixed axis reproduces that kind exactly; both are built by one function
 * (dyn/reduced_inertia.c): with P the non-frame columns of Ψ, Γ the six rigid fields
 * through the frame origin and S_m = S(e_m),
 *   M̄ = PᵀMP, G_m = PᵀMS_mP, E_ml = PᵀS_mMS_lP, C = PᵀMΓ, D_m = PᵀS_mMΓ, RB = ΓᵀMΓ.
 */

static void flex_body_clear(flex_body *b)
{
  free(b->Mr);
  free(b->Cd);
  free(b->C);
  for (int m = 0; m < 3; m++) {
    free(b->G[m]);
    free(b->D[m]);
  }
  for (int m = 0; m < 9; m++) free(b->E[m]);
  free(b->q0);
  free(b->u0);
  for (int i = 0; i < b->nifc; i++) free(b->ifc[i].Phi);
  free(b->ifc);
  free(b->qf);
  free(b->ff);
  free(b->Kf);
  free(b->work);
  free(b->K);
  free(b->fint);
  free(b->hq);
  free(b->hu);
  free(b->hrho);
  free(b->hcq);
  free(b->ha);
  free(b->ht);
  memset(b, 0, sizeof *b);
}

void csub_flex_free(struct csub_flex **fp)
{
  if (!fp || !*fp) return;
  struct csub_flex *f = *fp;
  for (int k = 0; k < f->nfb; k++) flex_body_clear(&f->fb[k]);
  free(f->fb);
  free(f->fj);
  free(f->tl);
  free(f->of_body);
  free(f->L);
  free(f->dofs);
  free(f->col);
  free(f->rbuf);
  free(f);
  *fp = NULL;
}

/* The constant operators from the fe mass (O(N n²), once): the builder shared with the
 * prescribed-frame kind, for the three frame axes. */
static int operators(csub_context *ctx, flex_body *b)
{
  const int n = b->n;
  const size_t nn = (size_t)n * n;
  static const csub_real axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  csub_reduced_inertia ops = {.Mr = b->Mr, .C = b->C, .RB = b->RB};
  for (int m = 0; m < 3; m++) {
    ops.G[m] = b->G[m];
    ops.D[m] = b->D[m];
  }
  for (int m = 0; m < 9; m++) ops.E[m] = b->E[m];
  int rc = csub_reduced_inertia_build(b->fe, b->P, n, b->origin, 3, axes, &ops);
  if (rc) return rc;
  /* every coordinate must carry mass: the flexible body has no algebraic coordinates */
  csub_real mmax = 0;
  for (size_t k = 0; k < nn; k++) mmax = fmax(mmax, fabs(b->Mr[k]));
  for (int i = 0; i < n; i++)
    if (!(b->Mr[i + (size_t)n * i] > 1e-14 * mmax))
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "rigid: flexible body coordinate %d has no mass (use "
                        "CSUB_STRESS_CONDENSED bases: stress-only columns are massless)",
                        i);
  return CSUB_OK;
}

static int alloc_body(flex_body *b)
{
  const int n = b->n, nt = b->ntot;
  const size_t nn = (size_t)n * n;
  b->Mr = calloc(nn, sizeof(csub_real));
  b->C = calloc(6 * (size_t)n, sizeof(csub_real));
  for (int m = 0; m < 3; m++) {
    b->G[m] = calloc(nn, sizeof(csub_real));
    b->D[m] = calloc(6 * (size_t)n, sizeof(csub_real));
    if (!b->G[m] || !b->D[m]) return CSUB_ENOMEM;
  }
  for (int m = 0; m < 9; m++)
    if (!(b->E[m] = calloc(nn, sizeof(csub_real)))) return CSUB_ENOMEM;
  b->q0 = calloc((size_t)n, sizeof(csub_real));
  b->u0 = calloc((size_t)n, sizeof(csub_real));
  b->qf = calloc((size_t)nt, sizeof(csub_real));
  b->ff = calloc((size_t)nt, sizeof(csub_real));
  b->Kf = calloc((size_t)nt * nt, sizeof(csub_real));
  csub_index wsz = csub_reduced_work_size(b->red);
  if (wsz < (csub_index)nt * nt) wsz = (csub_index)nt * nt;
  b->work = calloc((size_t)wsz, sizeof(csub_real));
  b->K = calloc(nn, sizeof(csub_real));
  b->fint = calloc((size_t)n, sizeof(csub_real));
  b->hq = calloc(4 * (size_t)n, sizeof(csub_real));
  b->hu = calloc(4 * (size_t)n, sizeof(csub_real));
  b->hrho = calloc(4 * (size_t)n, sizeof(csub_real));
  b->hcq = calloc(4 * (size_t)n, sizeof(csub_real));
  b->ha = calloc(12 * (size_t)n, sizeof(csub_real));
  b->ht = calloc(4 * (size_t)n, sizeof(csub_real));
  if (!b->Mr || !b->C || !b->q0 || !b->u0 || !b->qf || !b->ff || !b->Kf || !b->work || !b->K ||
      !b->fint || !b->hq || !b->hu || !b->hrho || !b->hcq || !b->ha || !b->ht)
    return CSUB_ENOMEM;
  return CSUB_OK;
}

static int flex_ensure(csub_rigid *s)
{
  if (s->flex) return CSUB_OK;
  s->flex = calloc(1, sizeof *s->flex);
  return s->flex ? CSUB_OK : CSUB_ENOMEM;
}

static int finite_n(const csub_real *a, int n)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

int csub_rigid_add_flex_body(csub_rigid *s, const csub_rigid_flex_desc *d, csub_index *id)
{
  if (!s || !d) return CSUB_EINVAL;
  if (s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: system already initialised");
  if (!d->reduced || !d->fe)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: flexible body without basis or fe model");
  const csub_reduced *red = d->reduced;
  csub_index N = csub_fe_n_unknowns(d->fe);
  int ntot = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  if (N <= 0 || csub_reduced_n_full(red) != N)
    return CSUB_ERROR(s->ctx, CSUB_EINPUT,
                      "rigid: basis has %lld rows, the fe model %lld "
                      "unknowns",
                      (long long)csub_reduced_n_full(red), (long long)N);
  if (ntot - nf < 1) return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: basis has no elastic column");
  if (nf != 6) /* the body carries all six rigid motions of the frame */
    return CSUB_ERROR(s->ctx, CSUB_EINPUT,
                      "rigid: the basis has %d frame columns; a free frame "
                      "needs 6 (the frame interface free in every dof: no symmetry half "
                      "model)",
                      nf);
  if (!finite_n(d->origin, 3) || !finite_n(d->hub_inertia, 9) || !(d->hub_mass >= 0) ||
      !isfinite(d->hub_mass) || !(d->damping_alpha >= 0) || !(d->damping_beta >= 0) ||
      !isfinite(d->damping_alpha) || !isfinite(d->damping_beta))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: flexible body data invalid");
  /* the frame is a body: reuse the rigid checks (rotation, finiteness) with unit inertia,
   * which the flexible rows never use */
  csub_rigid_body_desc bd = {.mass = 1, .inertia = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  memcpy(bd.position, d->position, sizeof bd.position);
  memcpy(bd.rotation, d->rotation, sizeof bd.rotation);
  memcpy(bd.velocity, d->velocity, sizeof bd.velocity);
  memcpy(bd.omega, d->omega, sizeof bd.omega);
  memcpy(bd.force, d->force, sizeof bd.force);
  memcpy(bd.torque_global, d->torque_global, sizeof bd.torque_global);
  memcpy(bd.torque_body, d->torque_body, sizeof bd.torque_body);
  if (flex_ensure(s)) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  struct csub_flex *f = s->flex;
  if (f->nfb == f->cap_fb) {
    int nc = f->cap_fb ? 2 * f->cap_fb : 4;
    flex_body *p = realloc(f->fb, (size_t)nc * sizeof *p);
    if (!p) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
    f->fb = p;
    f->cap_fb = nc;
  }
  flex_body *b = &f->fb[f->nfb];
  memset(b, 0, sizeof *b);
  b->red = red;
  b->fe = d->fe;
  b->ntot = ntot;
  b->nf = nf;
  b->n = ntot - nf;
  b->N = N;
  b->P = csub_reduced_basis(red) + (size_t)N * nf;
  memcpy(b->origin, d->origin, sizeof b->origin);
  int rc = alloc_body(b);
  if (rc == CSUB_OK) rc = operators(s->ctx, b);
  if (rc == CSUB_OK &&
      ((d->q0 && !finite_n(d->q0, b->n)) || (d->qdot0 && !finite_n(d->qdot0, b->n))))
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: flexible body initial coordinates not finite");
  if (rc == CSUB_OK && (d->damping_alpha > 0 || d->damping_beta > 0)) {
    const int n = b->n;
    const csub_real *A = csub_reduced_linear(red);
    if ((b->Cd = malloc((size_t)n * n * sizeof *b->Cd)) == NULL) rc = CSUB_ENOMEM;
    for (int j = 0; b->Cd && j < n; j++)
      for (int i = 0; i < n; i++)
        b->Cd[i + (size_t)n * j] = d->damping_alpha * b->Mr[i + (size_t)n * j] +
                                   d->damping_beta * A[(nf + i) + (size_t)ntot * (nf + j)];
  }
  csub_index bid = -1;
  if (rc == CSUB_OK) rc = csub_rigid_add_body(s, &bd, &bid);
  if (rc != CSUB_OK) {
    flex_body_clear(b);
    return rc == CSUB_ENOMEM ? CSUB_ERROR(s->ctx, rc, "rigid: out of memory") : rc;
  }
  b->body = bid;
  if (d->q0) memcpy(b->q0, d->q0, (size_t)b->n * sizeof *b->q0);
  if (d->qdot0) memcpy(b->u0, d->qdot0, (size_t)b->n * sizeof *b->u0);
  for (int i = 0; i < 3; i++) {
    b->RB[i + 6 * i] += d->hub_mass;
    for (int j = 0; j < 3; j++) b->RB[(3 + i) + 6 * (3 + j)] += d->hub_inertia[3 * i + j];
  }
  f->nfb++;
  if (id) *id = bid;
  return CSUB_OK;
}

int csub_flex_is_flex(const csub_rigid *s, csub_index b)
{
  if (!s->flex || b < 0) return -1;
  if (s->flex->of_body && s->initialized) return s->flex->of_body[b];
  for (int k = 0; k < s->flex->nfb; k++)
    if (s->flex->fb[k].body == b) return k;
  return -1;
}

/* Interface of flexible body k at fe point p (created on first use). */
int csub_flex_iface(csub_rigid *s, int k, csub_index p, int *out)
{
  flex_body *b = &s->flex->fb[k];
  for (int i = 0; i < b->nifc; i++)
    if (b->ifc[i].point == p) {
      *out = i;
      return CSUB_OK;
    }
  if (p < 0 || p >= csub_fe_n_points(b->fe))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: interface point %lld out of range",
                      (long long)p);
  for (int dof = 0; dof < 6; dof++)
    if (csub_fe_dof_index(b->fe, p, dof) == CSUB_FE_SLAVE)
      return CSUB_ERROR(s->ctx, CSUB_EINPUT,
                        "rigid: interface point %lld follows a rigid "
                        "section: use its reference node",
                        (long long)p);
  if (b->nifc == b->cap_ifc) {
    int nc = b->cap_ifc ? 2 * b->cap_ifc : 4;
    flex_iface *q = realloc(b->ifc, (size_t)nc * sizeof *q);
    if (!q) return CSUB_ENOMEM;
    b->ifc = q;
    b->cap_ifc = nc;
  }
  flex_iface *I = &b->ifc[b->nifc];
  I->point = p;
  I->Phi = calloc(6 * (size_t)b->n, sizeof *I->Phi);
  if (!I->Phi) return CSUB_ENOMEM;
  csub_real X[3];
  csub_fe_point_coords(b->fe, p, X);
  for (int i = 0; i < 3; i++) I->X[i] = X[i] - b->origin[i];
  for (int dof = 0; dof < 6; dof++) {
    csub_index r = csub_fe_dof_index(b->fe, p, dof);
    if (r < 0) continue; /* eliminated: held at zero */
    for (int j = 0; j < b->n; j++) I->Phi[(size_t)dof * b->n + j] = b->P[r + (size_t)b->N * j];
  }
  *out = b->nifc++;
  return CSUB_OK;
}
