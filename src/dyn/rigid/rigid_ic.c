/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Consistent initial conditions: projections onto g = 0 and G w = 0, then accelerations and λ. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"
#include "dyn/rigid/rigid_impl.h"

/* The saddle-point matrix K = [W Gᵀ; G 0] over (w = (v, Ω) per body, one row per
 * constraint), W = I (position projection) or the mass matrix M. */
typedef struct ic_work {
  csub_index nw; /* 6 nb + nc */
  csub_sparse *K;
  csub_klu *klu;
  csub_real *rhs; /* [nw] */
} ic_work;

static int ic_dofs(const csub_rigid *s, const rigid_joint *jt, csub_index *dofs)
{
  for (int k = 0; k < 6; k++) {
    dofs[k] = 6 * jt->a + k;
    dofs[6 + k] = jt->b >= 0 ? 6 * jt->b + k : -1;
  }
  for (int r = 0; r < jt->nrows; r++) dofs[12 + r] = 6 * s->nb + jt->row0 + r;
  return 12 + jt->nrows;
}

static int ic_pattern(csub_rigid *s, ic_work *w)
{
  csub_sparse_pattern *p = NULL;
  csub_index dofs[12 + RIGID_MAX_ROWS];
  int rc = csub_sparse_pattern_create(s->ctx, w->nw, w->nw, &p);
  for (csub_index b = 0; rc == CSUB_OK && b < s->nb; b++) {
    for (int k = 0; k < 6; k++) dofs[k] = 6 * b + k;
    rc = csub_sparse_pattern_add_block(p, 6, dofs);
  }
  for (csub_index j = 0; rc == CSUB_OK && j < s->nj; j++)
    rc = csub_sparse_pattern_add_block(p, ic_dofs(s, &s->joint[j], dofs), dofs);
  if (rc == CSUB_OK) {
    csub_sparse_pattern_add_diagonal(p);
    rc = csub_sparse_pattern_finalize(p, &w->K);
  }
  csub_sparse_pattern_free(&p);
  if (rc == CSUB_OK) rc = csub_klu_create(s->ctx, w->K, &w->klu);
  if (rc == CSUB_OK && !(w->rhs = calloc((size_t)w->nw, sizeof *w->rhs))) rc = CSUB_ENOMEM;
  return rc;
}

/* Fill K with W = identity (mass = 0) or the mass matrix (mass = 1) and factor it. */
static int ic_factor(csub_rigid *s, ic_work *w, int mass)
{
  csub_real L[(12 + RIGID_MAX_ROWS) * (12 + RIGID_MAX_ROWS)];
  csub_index dofs[12 + RIGID_MAX_ROWS];
  csub_sparse_zero(w->K);
  for (csub_index b = 0; b < s->nb; b++) {
    memset(L, 0, sizeof(csub_real) * 36);
    for (int i = 0; i < 3; i++) {
      L[i + 6 * i] = mass ? s->body[b].m : 1.0;
      for (int j = 0; j < 3; j++)
        L[(3 + i) + 6 * (3 + j)] = mass ? s->body[b].J[3 * i + j] : (i == j);
    }
    for (int k = 0; k < 6; k++) dofs[k] = 6 * b + k;
    csub_sparse_add_block(w->K, 6, dofs, L, 1.0);
  }
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  for (csub_index j = 0; j < s->nj; j++) {
    const rigid_joint *jt = &s->joint[j];
    int n = ic_dofs(s, jt, dofs);
    memset(L, 0, sizeof(csub_real) * (size_t)(n * n));
    csub_rigid_pose(s, jt->a, s->y, NULL, NULL, NULL, NULL, &pa);
    csub_rigid_pose(s, jt->b, s->y, NULL, NULL, NULL, NULL, &pb);
    csub_rigid_joint_rows(jt, &pa, &pb, g, G);
    for (int r = 0; r < jt->nrows; r++)
      for (int k = 0; k < 12; k++) {
        L[(12 + r) + n * k] = G[12 * r + k].v;
        L[k + n * (12 + r)] = G[12 * r + k].v;
      }
    csub_sparse_add_block(w->K, n, dofs, L, 1.0);
  }
  int rc = csub_klu_factor(w->klu, w->K);
  if (rc == CSUB_ESINGULAR)
    return CSUB_ERROR(s->ctx, CSUB_ESINGULAR,
                      "rigid: constraint matrix G has no full row rank (redundant joints?)");
  return rc;
}

/* rhs constraint part: values of g (what = 0), of G w (what = 1) or of the
 * acceleration term Ġ w = d(G w)/dq · q̇ (what = 2); returns max |value|. */
static csub_real ic_constraints(const csub_rigid *s, csub_real *out, int what)
{
  rigid_pose pa, pb;
  rdual g[RIGID_MAX_ROWS], G[12 * RIGID_MAX_ROWS];
  csub_real mx = 0;
  for (csub_index j = 0; j < s->nj; j++) {
    const rigid_joint *jt = &s->joint[j];
    const csub_real *ya = s->y + RB_N * jt->a, *yb = jt->b >= 0 ? s->y + RB_N * jt->b : NULL;
    csub_rigid_pose(s, jt->a, s->y, what == 2 ? ya + RB_V : NULL, what == 2 ? ya + RB_OM : NULL,
                    NULL, NULL, &pa);
    csub_rigid_pose(s, jt->b, s->y, what == 2 && yb ? yb + RB_V : NULL,
                    what == 2 && yb ? yb + RB_OM : NULL, NULL, NULL, &pb);
    csub_rigid_joint_rows(jt, &pa, &pb, g, G);
    for (int r = 0; r < jt->nrows; r++) {
      csub_real val = g[r].v;
      if (what) {
        val = 0;
        for (int k = 0; k < 3; k++) {
          const rdual *Gr = G + 12 * r;
          int d = what == 2;
          csub_real wa[6] = {pa.v[0].v, pa.v[1].v, pa.v[2].v, pa.w[0].v, pa.w[1].v, pa.w[2].v};
          csub_real wb[6] = {pb.v[0].v, pb.v[1].v, pb.v[2].v, pb.w[0].v, pb.w[1].v, pb.w[2].v};
          val += (d ? Gr[k].d : Gr[k].v) * wa[k] + (d ? Gr[3 + k].d : Gr[3 + k].v) * wa[3 + k] +
                 (d ? Gr[6 + k].d : Gr[6 + k].v) * wb[k] +
                 (d ? Gr[9 + k].d : Gr[9 + k].v) * wb[3 + k];
        }
      }
      out[jt->row0 + r] = val;
      if (fabs(val) > mx) mx = fabs(val);
    }
  }
  return mx;
}

/* Re-base every chart at θ = 0 (R_ref ← R). */
static void rebase_all(csub_rigid *s)
{
  for (csub_index b = 0; b < s->nb; b++) {
    csub_real R[9];
    csub_rigid_rotation(s, b, s->y, R);
    memcpy(s->body[b].Rref, R, sizeof R);
    for (int i = 0; i < 3; i++) s->y[RB_N * b + RB_TH + i] = 0;
  }
}

static int positions(csub_rigid *s, ic_work *w)
{
  csub_real tol = s->opts.ic_tol;
  for (int it = 0; it < 30; it++) {
    memset(w->rhs, 0, sizeof(csub_real) * (size_t)w->nw);
    csub_real gmax = ic_constraints(s, w->rhs + 6 * s->nb, 0);
    if (gmax <= tol) return CSUB_OK;
    if (!isfinite(gmax)) break;
    for (csub_index r = 0; r < s->nc; r++) w->rhs[6 * s->nb + r] *= -1;
    int rc = ic_factor(s, w, 0);
    if (rc == CSUB_OK) rc = csub_klu_solve(w->klu, w->rhs, 1);
    if (rc) return rc;
    s->ic_iters++;
    for (csub_index b = 0; b < s->nb; b++) { /* x += Δx, R ← R exp(Δϑ) */
      csub_real R[9];
      csub_rigid_rotation(s, b, s->y, R);
      csub_so3_compose_exp(R, w->rhs + 6 * b + 3, s->body[b].Rref);
      for (int i = 0; i < 3; i++) {
        s->y[RB_N * b + RB_X + i] += w->rhs[6 * b + i];
        s->y[RB_N * b + RB_TH + i] = 0;
      }
    }
  }
  return CSUB_ERROR(s->ctx, CSUB_ECONV,
                    "rigid: initial position projection did not reach "
                    "|g| <= %g",
                    tol);
}

static int velocities_and_accelerations(csub_rigid *s, ic_work *w)
{
  int rc = ic_factor(s, w, 1);
  if (rc) return rc;
  /* velocities: [M Gᵀ; G 0](Δw, ν) = (0, −G w), the kinetic-energy-minimal correction */
  memset(w->rhs, 0, sizeof(csub_real) * (size_t)w->nw);
  csub_real gv = ic_constraints(s, w->rhs + 6 * s->nb, 1);
  if (gv > 0) {
    for (csub_index r = 0; r < s->nc; r++) w->rhs[6 * s->nb + r] *= -1;
    if ((rc = csub_klu_solve(w->klu, w->rhs, 1))) return rc;
    for (csub_index b = 0; b < s->nb; b++)
      for (int i = 0; i < 3; i++) {
        s->y[RB_N * b + RB_V + i] += w->rhs[6 * b + i];
        s->y[RB_N * b + RB_OM + i] += w->rhs[6 * b + 3 + i];
      }
  }
  /* accelerations and λ: M ẇ + Gᵀλ = f − Ω×JΩ (with springs), G ẇ = −Ġ w.
   * The body rows of the residual at ẇ = 0, λ = μ = 0 give −(f − Ω×JΩ). */
  for (csub_index i = 0; i < s->ny; i++) s->yp[i] = 0;
  for (csub_index i = 2 * s->nc; i > 0; i--) s->y[s->off_lam + i - 1] = 0;
  for (csub_index b = 0; b < s->nb; b++)
    for (int i = 0; i < 3; i++) {
      s->yp[RB_N * b + RB_X + i] = s->y[RB_N * b + RB_V + i];
      s->yp[RB_N * b + RB_TH + i] = s->y[RB_N * b + RB_OM + i]; /* T(0) = I */
    }
  csub_real *F = malloc(sizeof(csub_real) * (size_t)s->ny);
  if (!F) return CSUB_ENOMEM;
  rc = csub_rigid_residual(s, 0.0, s->y, s->yp, F);
  if (rc == CSUB_OK) {
    memset(w->rhs, 0, sizeof(csub_real) * (size_t)w->nw);
    for (csub_index b = 0; b < s->nb; b++)
      for (int i = 0; i < 3; i++) {
        w->rhs[6 * b + i] = -F[RB_N * b + RB_V + i];
        w->rhs[6 * b + 3 + i] = -F[RB_N * b + RB_OM + i];
      }
    ic_constraints(s, w->rhs + 6 * s->nb, 2);
    for (csub_index r = 0; r < s->nc; r++) w->rhs[6 * s->nb + r] *= -1;
    rc = csub_klu_solve(w->klu, w->rhs, 1);
  } else {
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: initial state is degenerate (spring length 0?)");
  }
  free(F);
  if (rc) return rc;
  for (csub_index b = 0; b < s->nb; b++)
    for (int i = 0; i < 3; i++) {
      s->yp[RB_N * b + RB_V + i] = w->rhs[6 * b + i];
      s->yp[RB_N * b + RB_OM + i] = w->rhs[6 * b + 3 + i];
    }
  for (csub_index r = 0; r < s->nc; r++) s->y[s->off_lam + r] = w->rhs[6 * s->nb + r];
  return CSUB_OK;
}

int csub_rigid_consistent_ic(csub_rigid *s, csub_real t0)
{
  if (s->flex) return csub_flex_consistent_ic(s, t0); /* dense, with the elastic rates */
  ic_work w = {.nw = 6 * s->nb + s->nc};
  rebase_all(s);
  int rc = ic_pattern(s, &w);
  if (rc == CSUB_OK && s->nc > 0) rc = positions(s, &w);
  if (rc == CSUB_OK) rc = velocities_and_accelerations(s, &w);
  csub_klu_free(&w.klu);
  csub_sparse_free(&w.K);
  free(w.rhs);
  return rc;
}
