/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Generalized-α (Jansen–Whiting–Hulbert first-order form) with Newton and KLU on F(t, y, y') = 0. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dyn/genalpha.h"

struct csub_ga {
  csub_context *ctx;
  csub_index n;
  csub_real am, af, gamma; /* αm, αf, γ of the header's scheme */
  csub_real rtol, atol;    /* Newton increment tolerances */
  csub_ga_residual_fn F;
  csub_ga_jacobian_fn J;
  void *user;
  csub_klu *klu; /* created at the first Jacobian (its pattern) */
  csub_real t;
  csub_real *y, *yp;   /* state at t_n */
  csub_real *y1, *yp1; /* iterate at t_{n+1} */
  csub_real *ya, *ypa; /* y_{n+αf}, y'_{n+αm} */
  csub_real *r;        /* residual, then the Newton increment */
  csub_ga_stats st;
};

int csub_ga_create(csub_context *ctx, csub_index n, csub_real rho_inf, csub_real newton_rtol,
                   csub_real newton_atol, csub_ga_residual_fn F, csub_ga_jacobian_fn J, void *user,
                   csub_ga **out)
{
  if (out) *out = NULL;
  if (!out || n < 1 || !F || !J || !(rho_inf >= 0 && rho_inf <= 1) || !(newton_rtol > 0) ||
      !(newton_atol >= 0))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "genalpha: bad arguments (n = %lld, rho_inf = %g)",
                      (long long)n, rho_inf);
  csub_ga *g = calloc(1, sizeof *g);
  if (!g) return CSUB_ENOMEM;
  g->ctx = ctx;
  g->n = n;
  /* Chung & Hulbert's optimal parameters in their first-order form (JWH 2000, Eq. 20) */
  g->am = 0.5 * (3 - rho_inf) / (1 + rho_inf);
  g->af = 1 / (1 + rho_inf);
  g->gamma = 0.5 + g->am - g->af;
  g->rtol = newton_rtol;
  g->atol = newton_atol;
  g->F = F;
  g->J = J;
  g->user = user;
  csub_real **v[] = {&g->y, &g->yp, &g->y1, &g->yp1, &g->ya, &g->ypa, &g->r};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    *v[i] = calloc((size_t)n, sizeof(csub_real));
    if (!*v[i]) goto fail;
  }
  *out = g;
  return CSUB_OK;
fail:
  csub_ga_free(&g);
  return CSUB_ENOMEM;
}

void csub_ga_free(csub_ga **ga)
{
  if (!ga || !*ga) return;
  csub_ga *g = *ga;
  csub_klu_free(&g->klu);
  free(g->y);
  free(g->yp);
  free(g->y1);
  free(g->yp1);
  free(g->ya);
  free(g->ypa);
  free(g->r);
  free(g);
  *ga = NULL;
}

int csub_ga_init(csub_ga *g, csub_real t0, const csub_real *y0, const csub_real *yp0)
{
  if (!g || !y0 || !yp0) return CSUB_EINVAL;
  memcpy(g->y, y0, (size_t)g->n * sizeof *g->y);
  memcpy(g->yp, yp0, (size_t)g->n * sizeof *g->yp);
  g->t = t0;
  memset(&g->st, 0, sizeof g->st);
  return CSUB_OK;
}

void csub_ga_new_pattern(csub_ga *g)
{
  if (g) csub_klu_free(&g->klu); /* created again at the next factorization */
}

/* Intermediate states of the scheme from the iterate (y1, yp1). */
static void midpoints(csub_ga *g)
{
  for (csub_index i = 0; i < g->n; i++) {
    g->ya[i] = g->y[i] + g->af * (g->y1[i] - g->y[i]);
    g->ypa[i] = g->yp[i] + g->am * (g->yp1[i] - g->yp[i]);
  }
}

/* Factor αf (∂F/∂y + c_j ∂F/∂y') at the current midpoints (the αf is applied to the
 * right-hand side instead). */
static int factor(csub_ga *g, csub_real ta, csub_real cj)
{
  const csub_sparse *J = NULL;
  int rc = g->J(g->user, ta, g->ya, g->ypa, cj, &J);
  g->st.jacobian_evals++;
  if (rc) return rc == CSUB_ERECOVERABLE ? CSUB_ECONV : rc;
  if (!g->klu && (rc = csub_klu_create(g->ctx, J, &g->klu))) return rc;
  return csub_klu_factor(g->klu, J);
}

int csub_ga_step(csub_ga *g, csub_real h)
{
  if (!g || !(h > 0)) return CSUB_EINVAL;
  const csub_index n = g->n;
  const csub_real ta = g->t + g->af * h, cj = g->am / (g->af * g->gamma * h);
  /* predictor: constant rate, consistent with the γ relation */
  for (csub_index i = 0; i < n; i++) {
    g->yp1[i] = g->yp[i];
    g->y1[i] = g->y[i] + h * g->yp[i];
  }
  int rc = CSUB_OK, converged = 0;
  csub_real prev = INFINITY;
  for (int it = 0; it < 25 && !converged; it++) {
    midpoints(g);
    /* modified Newton: the matrix of the step's first iterate, refreshed when the
     * contraction is slow (a large rotation increment) */
    if (it == 0 || it >= 4) {
      if ((rc = factor(g, ta, cj))) break;
    }
    rc = g->F(g->user, ta, g->ya, g->ypa, g->r);
    g->st.residual_evals++;
    if (rc) {
      if (rc == CSUB_ERECOVERABLE) rc = CSUB_ECONV;
      break;
    }
    if ((rc = csub_klu_solve(g->klu, g->r, 1))) break;
    g->st.newton_iters++;
    /* J_dyn δ = −F / αf gives the increment of y_{n+1} */
    csub_real worst = 0;
    for (csub_index i = 0; i < n; i++) {
      csub_real d = -g->r[i] / g->af;
      if (!isfinite(d)) {
        worst = INFINITY;
        break;
      }
      g->y1[i] += d;
      g->yp1[i] += d / (g->gamma * h);
      csub_real w = g->rtol * fmax(fabs(g->y1[i]), fabs(g->y[i])) + g->atol;
      worst = fmax(worst, fabs(d) / w);
    }
    if (!isfinite(worst)) {
      rc = CSUB_ECONV;
      break;
    }
    converged = worst <= 1;
    if (it > 2 && worst > 0.9 * prev && worst > 1e3) {
      rc = CSUB_ECONV; /* diverging */
      break;
    }
    prev = worst;
  }
  if (rc == CSUB_OK && !converged) rc = CSUB_ECONV;
  if (rc) {
    return CSUB_ERROR(g->ctx, rc, "genalpha: step at t = %.9g s with h = %.3g s failed (%s)", g->t,
                      h, csub_strerror(rc));
  }
  memcpy(g->y, g->y1, (size_t)n * sizeof *g->y);
  memcpy(g->yp, g->yp1, (size_t)n * sizeof *g->yp);
  g->t += h;
  g->st.steps++;
  return CSUB_OK;
}

void csub_ga_state(const csub_ga *g, csub_real *t, const csub_real **y, const csub_real **yp)
{
  if (t) *t = g->t;
  if (y) *y = g->y;
  if (yp) *yp = g->yp;
}

void csub_ga_get_stats(const csub_ga *g, csub_ga_stats *st) { *st = g->st; }
