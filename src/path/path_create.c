/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Continuation object: option defaults, problem copies, the bordered pattern built once. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "path/path_internal.h"

int path_apply_defaults(csub_context *ctx, const csub_path_options *in, csub_path_options *o)
{
  csub_path_options d = {0};
  if (in) d = *in;
  if (d.control != CSUB_PATH_ARCLENGTH && d.control != CSUB_PATH_LOAD &&
      d.control != CSUB_PATH_DISPLACEMENT)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: unknown control %d", (int)d.control);
  if (!isfinite(d.step0)) return CSUB_ERROR(ctx, CSUB_EINPUT, "path: step0 must be finite");
  if (d.ds_max < 0 || d.ds_min < 0 || (d.ds_max > 0 && d.ds_min > d.ds_max))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: need 0 <= ds_min <= ds_max");
  if (!(d.dlambda_max > 0)) d.dlambda_max = INFINITY;
  if (d.opt_iters <= 0) d.opt_iters = 4;
  if (d.max_iters <= 0) d.max_iters = 12;
  if (!(d.ftol > 0)) d.ftol = 1e-10;
  if (!(d.max_turn > 0)) d.max_turn = 0.5;
  if (d.max_points <= 0) d.max_points = 100;
  if (!(d.locate_tol > 0)) d.locate_tol = 1e-10;
  if (d.inertia_max_n == 0) d.inertia_max_n = 400;
  if (d.branch_choice == 0) d.branch_choice = 1;
  if (d.branch_choice != 1 && d.branch_choice != -1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: branch_choice must be +1 or -1");
  if (d.checkpoint_every <= 0) d.checkpoint_every = 1;
  if (d.lambda_max < 0 || d.max_deflection < 0 || d.load_drop < 0 || d.ds_switch < 0)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: negative bound in options");
  *o = d;
  return CSUB_OK;
}

static void state_free(path_state *s)
{
  free(s->y);
  free(s->t);
  s->y = s->t = NULL;
}

static int state_alloc(path_state *s, csub_index N)
{
  s->y = calloc((size_t)N, sizeof *s->y);
  s->t = calloc((size_t)N, sizeof *s->t);
  return s->y && s->t ? CSUB_OK : CSUB_ENOMEM;
}

void csub_path_free(csub_path **pp)
{
  if (pp == NULL || *pp == NULL) return;
  csub_path *P = *pp;
  path_kinsol_free(P);
  path_linear_free(P);
  csub_sparse_free(&P->K);
  csub_sparse_free(&P->B);
  free(P->mapK);
  free(P->pos_row);
  free(P->pos_col);
  free(P->p);
  free(P->w);
  free(P->stress);
  free(P->fscale_base);
  free(P->a);
  free(P->x);
  free(P->ab);
  free(P->ypred);
  free(P->held_y);
  free(P->vec1);
  free(P->vec2);
  free(P->vec3);
  free(P->eigvec);
  free(P->outv);
  state_free(&P->cur);
  state_free(&P->trial);
  state_free(&P->lo);
  state_free(&P->hi);
  state_free(&P->loc);
  state_free(&P->bif);
  free(P);
  *pp = NULL;
}

/* B's pattern: K's entries, the whole last row and column (the border a is dense for
 * arc length; −p may fill any row), and the diagonal. Built once; its solver (or K's)
 * analyzed once (path_linear_create). */
static int build_bordered(csub_path *P)
{
  const csub_index n = P->n, N = P->N;
  csub_sparse_pattern *pat = NULL;
  int rc = csub_sparse_pattern_create(P->ctx, N, N, &pat);
  if (rc) return rc;
  const csub_sparse *K = P->K;
  for (csub_index j = 0; j < n && !rc; j++)
    for (csub_index q = K->colptr[j]; q < K->colptr[j + 1] && !rc; q++)
      rc = csub_sparse_pattern_add_entry(pat, K->rowind[q], j);
  for (csub_index i = 0; i < N && !rc; i++) {
    rc = csub_sparse_pattern_add_entry(pat, n, i);
    if (!rc) rc = csub_sparse_pattern_add_entry(pat, i, n);
  }
  if (!rc) csub_sparse_pattern_add_diagonal(pat);
  if (!rc) rc = csub_sparse_pattern_finalize(pat, &P->B);
  csub_sparse_pattern_free(&pat);
  if (rc) return rc;
  P->mapK = malloc(((size_t)K->nnz + 1) * sizeof *P->mapK);
  P->pos_row = malloc((size_t)N * sizeof *P->pos_row);
  P->pos_col = malloc(((size_t)n + 1) * sizeof *P->pos_col);
  if (!P->mapK || !P->pos_row || !P->pos_col) return CSUB_ENOMEM;
  for (csub_index j = 0; j < n; j++)
    for (csub_index q = K->colptr[j]; q < K->colptr[j + 1]; q++)
      P->mapK[q] = csub_sparse_find(P->B, K->rowind[q], j);
  for (csub_index j = 0; j < N; j++) P->pos_row[j] = csub_sparse_find(P->B, n, j);
  for (csub_index i = 0; i < n; i++) P->pos_col[i] = csub_sparse_find(P->B, i, n);
  return path_linear_create(P);
}

int csub_path_create(csub_context *ctx, const csub_path_problem *prob,
                     const csub_path_options *opts, csub_path **out)
{
  if (out == NULL || prob == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "path: NULL argument");
  *out = NULL;
  const csub_index n = prob->n;
  if (n < 1 || !prob->force || !prob->tangent || !prob->pattern || !prob->load)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "path: problem needs n >= 1, force, tangent, pattern "
                      "and load");
  if (prob->pattern->nrows != n || prob->pattern->ncols != n)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: pattern is %lld x %lld, expected %lld x %lld",
                      (long long)prob->pattern->nrows, (long long)prob->pattern->ncols,
                      (long long)n, (long long)n);
  if (prob->n_outputs < 0 || (prob->n_outputs > 0 && !prob->outputs))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: n_outputs > 0 needs an output callback");
  if (prob->n_stress < 0 || prob->n_stress > n)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: n_stress = %lld out of range",
                      (long long)prob->n_stress);
  csub_real pmax = 0;
  for (csub_index i = 0; i < n; i++) {
    if (!isfinite(prob->load[i]))
      return CSUB_ERROR(ctx, CSUB_EINPUT, "path: load[%lld] is not finite", (long long)i);
    pmax = fmax(pmax, fabs(prob->load[i]));
  }
  if (!(pmax > 0)) return CSUB_ERROR(ctx, CSUB_EINPUT, "path: the load vector is zero");
  csub_path_options o;
  int rc = path_apply_defaults(ctx, opts, &o);
  if (rc) return rc;
  if (o.control == CSUB_PATH_DISPLACEMENT && (o.control_dof < 0 || o.control_dof >= n))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "path: control_dof %lld out of range",
                      (long long)o.control_dof);

  rc = CSUB_ENOMEM;
  csub_path *P = calloc(1, sizeof *P);
  if (!P) goto fail;
  P->ctx = ctx;
  P->n = n;
  P->N = n + 1;
  P->force = prob->force;
  P->tangent = prob->tangent;
  P->outputs = prob->outputs;
  P->user = prob->user;
  P->n_outputs = prob->n_outputs;
  P->n_stress = prob->n_stress;
  P->symmetric = prob->symmetric != 0;
  P->opt = o;
  const size_t sn = (size_t)n, sN = (size_t)n + 1;
  P->p = malloc(sn * sizeof *P->p);
  P->w = malloc(sn * sizeof *P->w);
  P->stress = calloc(sn, 1);
  P->fscale_base = malloc(sn * sizeof *P->fscale_base);
  P->a = calloc(sN, sizeof *P->a);
  P->x = calloc(sN, sizeof *P->x);
  P->ab = calloc(sN, sizeof *P->ab);
  P->ypred = calloc(sN, sizeof *P->ypred);
  P->held_y = calloc(sN, sizeof *P->held_y);
  P->vec1 = calloc(sn, sizeof *P->vec1);
  P->vec2 = calloc(sn, sizeof *P->vec2);
  P->vec3 = calloc(sn, sizeof *P->vec3);
  P->eigvec = calloc(sn, sizeof *P->eigvec);
  P->outv = calloc((size_t)P->n_outputs + 1, sizeof *P->outv);
  if (!P->p || !P->w || !P->stress || !P->fscale_base || !P->a || !P->x || !P->ab || !P->ypred ||
      !P->held_y || !P->vec1 || !P->vec2 || !P->vec3 || !P->eigvec || !P->outv)
    goto fail;
  if (state_alloc(&P->cur, P->N) || state_alloc(&P->trial, P->N) || state_alloc(&P->lo, P->N) ||
      state_alloc(&P->hi, P->N) || state_alloc(&P->loc, P->N) || state_alloc(&P->bif, P->N))
    goto fail;
  memcpy(P->p, prob->load, sn * sizeof *P->p);
  if (prob->stress_mask)
    for (csub_index i = 0; i < n; i++) P->stress[i] = prob->stress_mask[i] != 0;
  for (csub_index i = 0; i < n; i++) {
    P->w[i] = prob->weights ? prob->weights[i] : (P->stress[i] ? 0.0 : 1.0);
    if (!(P->w[i] >= 0) || !isfinite(P->w[i])) {
      rc = CSUB_ERROR(ctx, CSUB_EINPUT, "path: weight[%lld] must be finite and >= 0", (long long)i);
      goto fail;
    }
    P->fscale_base[i] = 1;
  }
  rc = csub_sparse_create_like(ctx, prob->pattern, &P->K);
  if (rc) goto fail;
  rc = build_bordered(P);
  if (rc) goto fail;
  rc = path_kinsol_setup(P);
  if (rc) goto fail;
  *out = P;
  return CSUB_OK;
fail:
  if (rc == CSUB_ENOMEM)
    CSUB_ERROR(ctx, CSUB_ENOMEM, "path: out of memory for n = %lld", (long long)n);
  csub_path_free(&P);
  return rc;
}

int csub_path_set_options(csub_path *P, const csub_path_options *opts)
{
  if (!P) return CSUB_EINVAL;
  csub_path_options o;
  int rc = path_apply_defaults(P->ctx, opts, &o);
  if (rc) return rc;
  if (o.control == CSUB_PATH_DISPLACEMENT && (o.control_dof < 0 || o.control_dof >= P->n))
    return CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: control_dof %lld out of range",
                      (long long)o.control_dof);
  /* the step size keeps its meaning only within one control: restart it from step0 */
  if (P->started && o.control != P->opt.control) P->ds = 0;
  P->opt = o;
  if (P->started && P->ds > 0) path_step_bounds(P, P->ds0);
  return CSUB_OK;
}
