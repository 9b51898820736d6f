/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A SUNDIALS linear solver over csub_factor (KLU) or csub_klu_dd on the velocity-eliminated
 * n × n iteration matrix. */
#include <stdlib.h>
#include <string.h>

#include "dyn/dyn_impl.h"
#include "la/klu_dd_worker.h"
#include "la/sunls_custom.h"

/* Why not SUNLinSol_KLU alone: after each klu_refactor it estimates rcond =
 * min|U_ii|/max|U_ii| and, below uround^(2/3) ≈ 4e-11, runs klu_condest and a
 * fresh klu_factor. The DAE iteration matrix mixes units (c_j, stiffness ~1e8,
 * shell compliance ~1e-8), so that test fires at every setup: on the tube a fresh
 * factorization (plus condest) dominated the run. csub_klu refactors with the
 * old pivots and falls back to a fresh factorization only when rcond drops
 * below 1e-12 × the rcond of the last fresh factorization (sparse.h).
 *
 * Velocity elimination: the kinematic rows c_j x_q − x_v = b_q give x_v = c_j x_q
 * − b_q, so the (2n+1)-system reduces to R x_q = b̂ with R = Kq + c_j Dv on massive
 * rows (Kq on algebraic rows) — the Newmark-like "effective stiffness", in the fe
 * pattern — and a factor with a quarter of the fill of the full matrix. */

/* R = Kq + c_j Dv (massive rows and columns), Kq elsewhere; values in the kind's pattern. */
static void reduced_values(csub_dyn *d)
{
  csub_real *R = d->R->values;
  for (csub_index c = 0; c < d->n; c++)
    for (csub_index k = d->Pcol[c]; k < d->Pcol[c + 1]; k++) {
      csub_index r = d->Prow[k];
      /* algebraic rows see Dv only under Kelvin–Voigt damping (stress rows ∝ u̇) */
      R[k] = d->Kq[k] + ((d->alg[c] || (d->alg[r] && d->mapTR[k] < 0)) ? 0 : d->cj * d->Dv[k]);
    }
}

/* The couplings b̂_r += ±Dv_rc b_c of the velocity elimination (ls_solve), gathered once
 * per set-up: Dv is fixed between set-ups, and it is nonzero on the mass pattern only, a
 * fraction of the kind's pattern that ls_solve would otherwise scan on every Newton
 * iteration. Sign −1 for algebraic columns, whose b̂ term is −b_{n+c}. */
static void gather_velocity_couplings(csub_dyn *d)
{
  csub_index m = 0;
  for (csub_index c = 0; c < d->n; c++)
    for (csub_index k = d->Pcol[c]; k < d->Pcol[c + 1]; k++) {
      csub_index r = d->Prow[k];
      if (d->Dv[k] == 0 || !(!d->alg[r] || (!d->alg[c] && d->mapTR[k] >= 0))) continue;
      d->ve_row[m] = r;
      d->ve_col[m] = c;
      d->ve_val[m++] = d->alg[c] ? -d->Dv[k] : d->Dv[k];
    }
  d->ve_n = m;
}

/* condense LOCAL condenses the element stress blocks before KLU (csub_klu_schur) when
 * the algebraic unknowns form at least two separate blocks of at most this many unknowns
 * (5 membrane stresses per shell element, 1 axial force per beam element). */
#define SCHUR_MAX_BLOCK 32

/* The options of an unsymmetric factorization of R by `backend` with `ordering`. */
static void unsymmetric_options(csub_factor_backend backend, csub_factor_ordering ordering,
                                csub_factor_options *o)
{
  csub_factor_options_default(o);
  o->backend = backend;
  o->kind = CSUB_FACTOR_UNSYMMETRIC;
  o->ordering = ordering;
}

/* KLU on R with AMD (ordering AUTO or AMD, the default; with threads ≥ 2 as two
 * substructures on two threads when R is large and a thin separator splits it: csub_klu_dd,
 * docs/la.md), COLAMD (ordering COLAMD), or on R with its local algebraic blocks condensed
 * (condense LOCAL, when they form at least two blocks of at most SCHUR_MAX_BLOCK), or
 * MUMPS's LU (linear_solver mumps): the csub_factor of la, so another backend is a file
 * there. Why AMD and the stresses kept: on the 20×40 half tube AMD gives 1.12 M entries in L+U and 0.12 Gflop per factorization
 * against COLAMD's 2.59 M and 0.41 Gflop, and the 0–3 s maneuver runs in 88 s (6 395
 * steps). Condensing the stresses cuts that to 0.90 M / 0.11 Gflop, but the
 * displacement-only Schur complement of a thin shell is ill-conditioned (membrane
 * stiffness ≫ bending + c_j M): on the same run IDA's error test then failed on every
 * second step after 2.15 s (12 878 steps, 870 s). docs/dynamics.md. */
static int create_factorization(csub_dyn *d)
{
  csub_index largest = 0, blocks = 0;
  int rc = CSUB_OK;
  if (d->opts.condense == CSUB_FACTOR_CONDENSE_LOCAL)
    rc = csub_klu_schur_largest_block(d->R, d->alg, &largest, &blocks);
  if (rc) return rc;
  csub_factor_options o;
  unsymmetric_options(d->opts.linear_solver == CSUB_DYN_LINSOL_MUMPS ? CSUB_FACTOR_MUMPS
                                                                     : CSUB_FACTOR_KLU,
                      d->opts.ordering == CSUB_FACTOR_ORDERING_COLAMD ? CSUB_FACTOR_ORDERING_COLAMD
                                                                      : CSUB_FACTOR_ORDERING_AMD,
                      &o);
  if (o.backend == CSUB_FACTOR_MUMPS) return csub_factor_create(d->ctx, d->R, &o, &d->fac);
  if (blocks >= 2 && largest <= SCHUR_MAX_BLOCK) {
    o.condense = CSUB_FACTOR_CONDENSE_LOCAL;
    o.local = d->alg;
    o.max_block = SCHUR_MAX_BLOCK;
    return csub_factor_create(d->ctx, d->R, &o, &d->fac);
  }
  if (csub_dyn_linsol_splits(&d->opts) && d->opts.threads >= 2) {
    /* on the element loop's worker when there is one (one thread per run) */
    rc = csub_klu_dd_create(d->ctx, d->R, d->worker ? 1 : d->opts.threads,
                            CSUB_DYN_THREADS_MIN_SIZE, &d->dd);
    if (rc == CSUB_OK && d->dd && d->worker) csub_klu_dd_set_worker(d->dd, d->worker);
    if (rc || d->dd) return rc; /* else: no useful split, one KLU */
  }
  return csub_factor_create(d->ctx, d->R, &o, &d->fac);
}

/* One KLU with AMD instead of the two substructures (their border was crossed). */
static int drop_split(csub_dyn *d)
{
  csub_klu_dd_free(&d->dd);
  d->split_dropped = 1;
  csub_factor_options o;
  unsymmetric_options(CSUB_FACTOR_KLU, CSUB_FACTOR_ORDERING_AMD, &o);
  return csub_factor_create(d->ctx, d->R, &o, &d->fac);
}

/* Factor R with its values (d->cj, evaluated at time t_at, state y_at): two substructures,
 * falling back to one KLU when a block's pivots cross its border, or the one KLU /
 * condensed factorization. When the factorization was a fresh one (new pivots), its state
 * is kept (d->t_fresh, d->y_fresh, d->cj_pivots): a checkpoint carries it, so that the
 * resumed process chooses the same pivots (csub_dyn_linsol_replay). */
static int factor_R(csub_dyn *d, const csub_real *y_at, csub_real t_at)
{
  int rc = CSUB_OK;
  csub_klu_stats before, after;
  csub_dyn_klu_stats(d, &before);
  if (d->dd) {
    int crossed = 0;
    rc = csub_klu_dd_factor(d->dd, d->R, &crossed);
    if (crossed) { /* a block's pivots crossed its border: one KLU from now on */
      if (drop_split(d)) return CSUB_ENOMEM;
      before.n_factor = -1;
    }
  }
  if (!d->dd) rc = csub_factor_factor(d->fac, d->R);
  csub_dyn_klu_stats(d, &after);
  if (rc == CSUB_OK && after.n_factor != before.n_factor) {
    d->cj_pivots = d->cj;
    d->t_fresh = t_at;
    if (y_at != d->y_fresh) memcpy(d->y_fresh, y_at, (size_t)d->ny * sizeof *y_at);
  }
  return rc;
}

/* The reduced matrix, its workspaces and its factorization object, once. */
static int linsol_alloc(csub_dyn *d)
{
  if (d->R) return CSUB_OK;
  int rc = csub_sparse_create_csc(d->ctx, d->n, d->n, d->Pcol, d->Prow, NULL, &d->R);
  size_t nnz = (size_t)d->nnzP;
  d->xr = rc == CSUB_OK ? malloc((size_t)d->n * sizeof *d->xr) : NULL;
  d->ve_row = rc == CSUB_OK ? malloc(nnz * sizeof *d->ve_row) : NULL;
  d->ve_col = rc == CSUB_OK ? malloc(nnz * sizeof *d->ve_col) : NULL;
  d->ve_val = rc == CSUB_OK ? malloc(nnz * sizeof *d->ve_val) : NULL;
  if (rc == CSUB_OK && (!d->xr || !d->ve_row || !d->ve_col || !d->ve_val)) rc = CSUB_ENOMEM;
  if (rc == CSUB_OK) rc = create_factorization(d);
  return rc;
}

int csub_dyn_linsol_replay(csub_dyn *d, csub_real cj_fresh, csub_real t_setup, csub_real cj_setup)
{
  if (d->opts.linear_solver == CSUB_DYN_LINSOL_SUNDIALS_KLU || d->R) return CSUB_EUNAVAIL;
  int rc = linsol_alloc(d);
  /* the fresh factorization: the same matrix, so the same pivots (and the same crossing
   * of the substructures' border, or none) */
  if (rc == CSUB_OK) rc = csub_dyn_eval_blocks(d, d->t_fresh, d->y_fresh, cj_fresh);
  if (rc == CSUB_OK) {
    reduced_values(d);
    rc = factor_R(d, d->y_fresh, d->t_fresh);
  }
  /* the last set-up: refactored with those pivots, the iteration matrix IDA had */
  if (rc == CSUB_OK) rc = csub_dyn_eval_blocks(d, t_setup, d->y_setup, cj_setup);
  if (rc == CSUB_OK) {
    reduced_values(d);
    gather_velocity_couplings(d);
    rc = factor_R(d, d->y_setup, t_setup);
  }
  d->t_setup = t_setup;
  d->cj_pivots_pending = 0;
  return rc;
}

/* The values are already in d->J (the Jacobian callback fills it, and d->y_setup). */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
  (void)A;
  csub_dyn *d = S->content;
  int rc = CSUB_OK;
  if (d->R == NULL) {
    if (linsol_alloc(d)) return SUNLS_MEM_FAIL;
    if (d->cj_pivots_pending > 0) {
      /* a resumed run of a format-3 checkpoint: pivots chosen at the c_j of the
       * interrupted run's first factorization (at the resume's state), then the
       * refactorization below at this step's. Chosen at the resume's own c_j they made
       * every refactorization 4x dearer on the 4 x 6 tube; on the 12 x 24 tube they
       * crossed the two substructures' border, and the rest ran on one KLU at 5x the
       * cost per refactorization. Format 4 replays the factorizations themselves. */
      csub_real cj = d->cj;
      d->cj = d->cj_pivots_pending;
      reduced_values(d);
      rc = factor_R(d, d->y_setup, d->t_setup);
      d->cj = cj;
      if (rc == CSUB_ENOMEM) return SUNLS_MEM_FAIL;
      if (rc) return rc == CSUB_ESINGULAR ? SUNLS_PACKAGE_FAIL_REC : SUNLS_PACKAGE_FAIL_UNREC;
    }
  }
  d->cj_pivots_pending = 0;
  reduced_values(d);
  gather_velocity_couplings(d);
  rc = factor_R(d, d->y_setup, d->t_setup);
  if (rc == CSUB_ENOMEM) return SUNLS_MEM_FAIL;
  if (rc == CSUB_ESINGULAR) return SUNLS_PACKAGE_FAIL_REC; /* IDA cuts the step */
  return rc == CSUB_OK ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_UNREC;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
  (void)A;
  (void)tol;
  csub_dyn *d = S->content;
  csub_index n = d->n;
  const csub_real *bb = N_VGetArrayPointer(b);
  csub_real *xx = N_VGetArrayPointer(x), *xr = d->xr;
  /* b̂: algebraic rows b_i; massive rows b_{n+i} + Σ_dyn Dv_ij b_j − Σ_alg Dv_ij b_{n+j} */
  for (csub_index i = 0; i < n; i++) xr[i] = d->alg[i] ? bb[i] : bb[n + i];
  for (csub_index m = 0; m < d->ve_n; m++) {
    csub_index c = d->ve_col[m];
    xr[d->ve_row[m]] += d->ve_val[m] * (d->alg[c] ? bb[n + c] : bb[c]);
  }
  int rc = d->dd ? csub_klu_dd_solve(d->dd, xr) : csub_factor_solve(d->fac, xr, 1);
  if (rc) return SUNLS_PACKAGE_FAIL_UNREC;
  csub_real w = bb[2 * n] / d->cj;
  for (csub_index i = 0; i < n; i++) {
    csub_real xq = xr[i];
    xx[n + i] = d->alg[i] ? bb[n + i] : d->cj * xq - bb[i];
    xx[i] = xq;
  }
  xx[2 * n] = w;
  if (d->idiss >= 0) xx[d->idiss] = bb[d->idiss] / d->cj;
  return SUNLS_SUCCESS;
}

static sunindextype ls_lastflag(SUNLinearSolver S)
{
  (void)S;
  return 0;
}

SUNLinearSolver csub_dyn_linsol_klu(csub_dyn *d);
SUNLinearSolver csub_dyn_linsol_klu(csub_dyn *d)
{
  return csub_sunls_new(d->sun, ls_setup, ls_solve, ls_lastflag, d);
}

/* The name table of csub_dyn_linsol (dyn.h), indexed by value (2 and 3: retired). */
static const char *const linsol_names[] = {"klu", "sundials-klu", NULL, NULL, "mumps"};
enum { N_LINSOL_NAMES = (int)(sizeof linsol_names / sizeof *linsol_names) };

const char *csub_dyn_linsol_name(csub_dyn_linsol v)
{
  return (int)v >= 0 && (int)v < N_LINSOL_NAMES ? linsol_names[v] : NULL;
}

int csub_dyn_linsol_parse(const char *name, csub_dyn_linsol *v)
{
  for (int i = 0; name && i < N_LINSOL_NAMES; i++)
    if (linsol_names[i] && strcmp(name, linsol_names[i]) == 0) {
      *v = (csub_dyn_linsol)i;
      return CSUB_OK;
    }
  return CSUB_EINPUT;
}
