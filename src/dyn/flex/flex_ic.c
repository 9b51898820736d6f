/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Consistent initial conditions of a system with flexible bodies: dense projections, accelerations, λ. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"

/*
 * As rigid_ic.c, on the generalized velocities s = (v, Ω [, u]) of every body (a
 * flexible body's u = q̇ after its frame's (v, Ω)): (1) positions onto g = 0 by
 * minimum-norm Gauss–Newton steps Δ = Gᵀ(GGᵀ)⁻¹(−g); (2) velocities onto G s + g_t = 0
 * with the kinetic-energy metric, [M Gᵀ; G 0](Δs, ν) = (0, −(G s + g_t));
 * (3) accelerations and λ from [M Gᵀ; G 0](ṡ, λ) = (−F_dyn(ṡ = 0, λ = 0), −γ) with
 * γ = d/dt(G s + g_t) at fixed s. M is the exact ∂F_dyn/∂ṡ (rigid: m, J; flexible:
 * csub_flex_mass_matrix). The systems are small (tens of unknowns): dense LAPACK.
 */
typedef struct ic {
  int nv, nc;
  int *vo;                /* [nb] first velocity index of each body */
  csub_real *G;           /* nc × nv, column-major */
  csub_real *g, *gw, *gd; /* [nc] */
  csub_real *M;           /* nv × nv */
  csub_real *K, *rhs;     /* (nv + nc)², nv + nc */
  lapack_int *piv;
} ic;

static csub_index vel_index(const csub_rigid *s, csub_index b, int j)
{
  if (j < 6) return RB_N * b + RB_V + j;
  const flex_body *fb = &s->flex->fb[csub_flex_is_flex(s, b)];
  return fb->off + fb->n + (j - 6);
}

static int body_nv(const csub_rigid *s, csub_index b)
{
  int k = csub_flex_is_flex(s, b);
  return k < 0 ? 6 : 6 + s->flex->fb[k].n;
}

/* G, g, G s + g_t and (rates = 1) γ of all rows at the current state. */
static int constraints(const csub_rigid *s, ic *w, csub_real t, int rates)
{
  memset(w->G, 0, sizeof(csub_real) * (size_t)w->nc * w->nv);
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  for (csub_index j = 0; j < s->nj; j++) {
    const rigid_joint *jt = &s->joint[j];
    const csub_real *ya = s->y + RB_N * jt->a, *yb = jt->b >= 0 ? s->y + RB_N * jt->b : NULL;
    csub_rigid_pose(s, jt->a, s->y, rates ? ya + RB_V : NULL, rates ? ya + RB_OM : NULL, NULL, NULL,
                    &pa);
    csub_rigid_pose(s, jt->b, s->y, rates && yb ? yb + RB_V : NULL, rates && yb ? yb + RB_OM : NULL,
                    NULL, NULL, &pb);
    csub_rigid_joint_rows(jt, &pa, &pb, g, G);
    for (int r = 0; r < jt->nrows; r++) {
      int row = (int)(jt->row0 + r);
      csub_real gw = 0, gd = 0;
      for (int k = 0; k < 3; k++) {
        const rdual *Gr = G + 12 * r;
        gw += Gr[k].v * pa.v[k].v + Gr[3 + k].v * pa.w[k].v + Gr[6 + k].v * pb.v[k].v +
              Gr[9 + k].v * pb.w[k].v;
        gd += Gr[k].d * pa.v[k].v + Gr[3 + k].d * pa.w[k].v + Gr[6 + k].d * pb.v[k].v +
              Gr[9 + k].d * pb.w[k].v;
      }
      w->g[row] = g[r].v;
      w->gw[row] = gw;
      w->gd[row] = gd;
      for (int k = 0; k < 6; k++) {
        w->G[row + (size_t)w->nc * (w->vo[jt->a] + k)] += G[12 * r + k].v;
        if (jt->b >= 0) w->G[row + (size_t)w->nc * (w->vo[jt->b] + k)] += G[12 * r + 6 + k].v;
      }
    }
  }
  const struct csub_flex *f = s->flex;
  for (int j = 0; j < f->nfj; j++) {
    const flex_joint *fj = &f->fj[j];
    int na = csub_flex_side_nvel(s, &fj->a), nb = csub_flex_side_nvel(s, &fj->b);
    csub_real *ga = malloc(sizeof(csub_real) * (size_t)fj->nrows * (na + nb + 1));
    if (!ga) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
    csub_flex_joint_G(s, fj, t, s->y, ga, ga + (size_t)fj->nrows * na);
    csub_real gg[RIGID_MAX_ROWS], gw[RIGID_MAX_ROWS], gd[RIGID_MAX_ROWS];
    csub_flex_joint_values(s, fj, t, s->y, gg, gw, rates ? gd : NULL);
    for (int r = 0; r < fj->nrows; r++) {
      int row = (int)(fj->row0 + r);
      w->g[row] = gg[r];
      w->gw[row] = gw[r];
      w->gd[row] = rates ? gd[r] : 0;
      for (int k = 0; k < na; k++)
        w->G[row + (size_t)w->nc * (w->vo[fj->a.body] + k)] += ga[(size_t)r * na + k];
      if (fj->b.body >= 0)
        for (int k = 0; k < nb; k++)
          w->G[row + (size_t)w->nc * (w->vo[fj->b.body] + k)] +=
              ga[(size_t)fj->nrows * na + (size_t)r * nb + k];
    }
    free(ga);
  }
  return CSUB_OK;
}

/* Mass matrix in the generalized velocities. */
static int mass(csub_rigid *s, ic *w)
{
  memset(w->M, 0, sizeof(csub_real) * (size_t)w->nv * w->nv);
  for (csub_index b = 0; b < s->nb; b++) {
    int k = csub_flex_is_flex(s, b), o = w->vo[b], m = body_nv(s, b);
    if (k >= 0) {
      csub_real *Mt = malloc(sizeof(csub_real) * (size_t)m * m);
      if (!Mt) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
      csub_flex_mass_matrix(s, k, s->y, Mt);
      for (int j = 0; j < m; j++)
        for (int i = 0; i < m; i++) w->M[(o + i) + (size_t)w->nv * (o + j)] = Mt[i + (size_t)m * j];
      free(Mt);
      continue;
    }
    const rigid_body *B = &s->body[b];
    for (int i = 0; i < 3; i++) {
      w->M[(o + i) + (size_t)w->nv * (o + i)] = B->m;
      for (int j = 0; j < 3; j++) w->M[(o + 3 + i) + (size_t)w->nv * (o + 3 + j)] = B->J[3 * i + j];
    }
  }
  return CSUB_OK;
}

/* Solve [W Gᵀ; G 0] x = rhs in place (W = M or the identity). */
static int saddle(csub_rigid *s, ic *w, int use_mass)
{
  int n = w->nv + w->nc;
  memset(w->K, 0, sizeof(csub_real) * (size_t)n * n);
  for (int j = 0; j < w->nv; j++) {
    for (int i = 0; i < w->nv; i++)
      w->K[i + (size_t)n * j] = use_mass ? w->M[i + (size_t)w->nv * j] : (i == j);
    for (int r = 0; r < w->nc; r++) {
      csub_real g = w->G[r + (size_t)w->nc * j];
      w->K[(w->nv + r) + (size_t)n * j] = g;
      w->K[j + (size_t)n * (w->nv + r)] = g;
    }
  }
  lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, w->K, n, w->piv, w->rhs, n);
  if (info != 0)
    return CSUB_ERROR(s->ctx, CSUB_ESINGULAR,
                      "rigid: initial saddle-point matrix singular "
                      "(redundant joints?), LAPACK info %d",
                      (int)info);
  return CSUB_OK;
}

static csub_real max_abs(const csub_real *x, int n)
{
  csub_real m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(x[i]));
  return m;
}

static int positions(csub_rigid *s, ic *w, csub_real t0)
{
  for (int it = 0; it < 30; it++) {
    int rc = constraints(s, w, t0, 0);
    if (rc) return rc;
    csub_real gmax = max_abs(w->g, w->nc);
    if (gmax <= s->opts.ic_tol) return CSUB_OK;
    if (!isfinite(gmax)) break;
    memset(w->rhs, 0, sizeof(csub_real) * (size_t)(w->nv + w->nc));
    for (int r = 0; r < w->nc; r++) w->rhs[w->nv + r] = -w->g[r];
    rc = saddle(s, w, 0);
    if (rc) return rc;
    s->ic_iters++;
    for (csub_index b = 0; b < s->nb; b++) { /* x += Δx, R ← R exp(Δϑ), q += Δq */
      const csub_real *d = w->rhs + w->vo[b];
      csub_real R[9];
      csub_rigid_rotation(s, b, s->y, R);
      csub_so3_compose_exp(R, d + 3, s->body[b].Rref);
      for (int i = 0; i < 3; i++) {
        s->y[RB_N * b + RB_X + i] += d[i];
        s->y[RB_N * b + RB_TH + i] = 0;
      }
      int k = csub_flex_is_flex(s, b);
      if (k >= 0)
        for (int i = 0; i < s->flex->fb[k].n; i++) s->y[s->flex->fb[k].off + i] += d[6 + i];
    }
  }
  return CSUB_ERROR(s->ctx, CSUB_ECONV,
                    "rigid: initial position projection did not reach "
                    "|g| <= %g",
                    s->opts.ic_tol);
}

static int velocities_and_accelerations(csub_rigid *s, ic *w, csub_real t0)
{
  const int n = w->nv + w->nc;
  int rc = mass(s, w);
  if (rc == CSUB_OK) rc = constraints(s, w, t0, 0);
  if (rc) return rc;
  if (max_abs(w->gw, w->nc) > 0) {
    memset(w->rhs, 0, sizeof(csub_real) * (size_t)n);
    for (int r = 0; r < w->nc; r++) w->rhs[w->nv + r] = -w->gw[r];
    rc = saddle(s, w, 1);
    if (rc) return rc;
    for (csub_index b = 0; b < s->nb; b++)
      for (int j = 0; j < body_nv(s, b); j++) s->y[vel_index(s, b, j)] += w->rhs[w->vo[b] + j];
  }
  /* accelerations and λ */
  for (csub_index i = 0; i < s->ny; i++) s->yp[i] = 0;
  for (csub_index i = s->off_lam; i < s->ny; i++) s->y[i] = 0;
  for (csub_index b = 0; b < s->nb; b++) {
    for (int i = 0; i < 3; i++) {
      s->yp[RB_N * b + RB_X + i] = s->y[RB_N * b + RB_V + i];
      s->yp[RB_N * b + RB_TH + i] = s->y[RB_N * b + RB_OM + i]; /* T(0) = I */
    }
    int k = csub_flex_is_flex(s, b);
    if (k >= 0) {
      const flex_body *fb = &s->flex->fb[k];
      for (int i = 0; i < fb->n; i++) s->yp[fb->off + i] = s->y[fb->off + fb->n + i];
    }
  }
  csub_real *F = malloc(sizeof(csub_real) * (size_t)s->ny);
  if (!F) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  rc = csub_rigid_residual(s, t0, s->y, s->yp, F);
  if (rc == CSUB_OK) {
    rc = mass(s, w);
    if (rc == CSUB_OK) rc = constraints(s, w, t0, 1);
  } else {
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: initial state is degenerate");
  }
  if (rc == CSUB_OK) {
    memset(w->rhs, 0, sizeof(csub_real) * (size_t)n);
    for (csub_index b = 0; b < s->nb; b++)
      for (int j = 0; j < body_nv(s, b); j++) w->rhs[w->vo[b] + j] = -F[vel_index(s, b, j)];
    for (int r = 0; r < w->nc; r++) w->rhs[w->nv + r] = -w->gd[r];
    rc = saddle(s, w, 1);
  }
  free(F);
  if (rc) return rc;
  for (csub_index b = 0; b < s->nb; b++)
    for (int j = 0; j < body_nv(s, b); j++) s->yp[vel_index(s, b, j)] = w->rhs[w->vo[b] + j];
  for (int r = 0; r < w->nc; r++) s->y[s->off_lam + r] = w->rhs[w->nv + r];
  return CSUB_OK;
}

int csub_flex_consistent_ic(csub_rigid *s, csub_real t0)
{
  ic w = {.nc = (int)s->nc};
  for (csub_index b = 0; b < s->nb; b++) { /* every chart at θ = 0 */
    csub_real R[9];
    csub_rigid_rotation(s, b, s->y, R);
    memcpy(s->body[b].Rref, R, sizeof R);
    for (int i = 0; i < 3; i++) s->y[RB_N * b + RB_TH + i] = 0;
  }
  w.vo = malloc(sizeof(int) * (size_t)s->nb);
  if (!w.vo) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  for (csub_index b = 0; b < s->nb; b++) {
    w.vo[b] = w.nv;
    w.nv += body_nv(s, b);
  }
  int n = w.nv + w.nc, rc = CSUB_OK;
  w.G = malloc(sizeof(csub_real) * ((size_t)w.nc * w.nv + 1));
  w.g = malloc(sizeof(csub_real) * ((size_t)w.nc + 1));
  w.gw = malloc(sizeof(csub_real) * ((size_t)w.nc + 1));
  w.gd = malloc(sizeof(csub_real) * ((size_t)w.nc + 1));
  w.M = malloc(sizeof(csub_real) * (size_t)w.nv * w.nv);
  w.K = malloc(sizeof(csub_real) * (size_t)n * n);
  w.rhs = malloc(sizeof(csub_real) * (size_t)n);
  w.piv = malloc(sizeof(lapack_int) * (size_t)n);
  if (!w.G || !w.g || !w.gw || !w.gd || !w.M || !w.K || !w.rhs || !w.piv)
    rc = CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: out of memory");
  if (rc == CSUB_OK && w.nc > 0) rc = positions(s, &w, t0);
  if (rc == CSUB_OK) rc = velocities_and_accelerations(s, &w, t0);
  free(w.vo);
  free(w.G);
  free(w.g);
  free(w.gw);
  free(w.gd);
  free(w.M);
  free(w.K);
  free(w.rhs);
  free(w.piv);
  return rc;
}
