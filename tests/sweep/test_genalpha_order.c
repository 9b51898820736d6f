/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Generalized-α is second-order accurate: a linear oscillator written as an index-1 DAE with
 * an algebraic force (exact solution cos ωt), and the spin-up beam against tight IDA. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/sparse.h"
#include "corosub/study.h"
#include "dyn/genalpha.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* y = [x, v, s]: x' − v = 0, m v' + s = 0, s − k x = 0 (the spring force as an algebraic
 * unknown, like the stress unknowns of the mixed elements). */
typedef struct osc {
  double m, k;
  csub_sparse *J;
} osc;

static int osc_res(void *u, csub_real t, const csub_real *y, const csub_real *yp, csub_real *F)
{
  osc *o = u;
  (void)t;
  F[0] = yp[0] - y[1];
  F[1] = o->m * yp[1] + y[2];
  F[2] = y[2] - o->k * y[0];
  return 0;
}

static int osc_jac(void *u, csub_real t, const csub_real *y, const csub_real *yp, csub_real cj,
                   const csub_sparse **J)
{
  osc *o = u;
  (void)t;
  (void)y;
  (void)yp;
  /* CSC of [[cj, −1, 0], [0, cj m, 1], [−k, 0, 1]] */
  csub_real *v = o->J->values;
  v[0] = cj;        /* (0,0) */
  v[1] = -o->k;     /* (2,0) */
  v[2] = -1;        /* (0,1) */
  v[3] = cj * o->m; /* (1,1) */
  v[4] = 1;         /* (1,2) */
  v[5] = 1;         /* (2,2) */
  *J = o->J;
  return 0;
}

/* Max error of x over [0, T] with n steps. */
static double osc_error(csub_context *ctx, osc *o, double rho, long n, double T)
{
  double w = sqrt(o->k / o->m);
  csub_real y0[3] = {1, 0, o->k}, yp0[3] = {0, -o->k / o->m, 0};
  csub_ga *g = NULL;
  CHECK_OK(csub_ga_create(ctx, 3, rho, 1e-13, 1e-15, osc_res, osc_jac, o, &g));
  CHECK_OK(csub_ga_init(g, 0, y0, yp0));
  double err = 0, h = T / (double)n;
  for (long s = 1; s <= n; s++) {
    if (csub_ga_step(g, h) != CSUB_OK) {
      err = INFINITY;
      break;
    }
    csub_real t;
    const csub_real *y;
    csub_ga_state(g, &t, &y, NULL);
    err = fmax(err, fabs(y[0] - cos(w * t)));
    err = fmax(err, fabs(y[2] - o->k * cos(w * t)) / o->k);
  }
  csub_ga_stats st;
  csub_ga_get_stats(g, &st);
  CHECK(st.steps == (err < INFINITY ? n : st.steps));
  csub_ga_free(&g);
  return err;
}

static void test_oscillator(csub_context *ctx)
{
  osc o = {.m = 2, .k = 8 * M_PI * M_PI}; /* ω = 2π rad/s: period 1 s */
  csub_index colptr[4] = {0, 2, 4, 6}, rowind[6] = {0, 2, 0, 1, 1, 2};
  csub_real vals[6] = {0};
  CHECK_OK(csub_sparse_create_csc(ctx, 3, 3, colptr, rowind, vals, &o.J));
  const double rhos[3] = {1.0, 0.8, 0.5};
  for (int r = 0; r < 3; r++) {
    double e[4];
    for (int i = 0; i < 4; i++) e[i] = osc_error(ctx, &o, rhos[r], 100L << i, 3.0);
    for (int i = 0; i < 3; i++) {
      double ratio = e[i] / e[i + 1];
      printf("genalpha oscillator: rho_inf = %.2f, n = %ld, error = %.3e, ratio = %.3f\n", rhos[r],
             100L << i, e[i], ratio);
      CHECK(ratio > 3.6 && ratio < 4.4); /* second order: 4; first order would give 2 */
    }
    CHECK(e[3] < 2e-3);
  }
  /* ρ∞ = 0: the stiffest choice still converges at second order */
  double e1 = osc_error(ctx, &o, 0.0, 400, 3.0), e2 = osc_error(ctx, &o, 0.0, 800, 3.0);
  CHECK(e1 / e2 > 3.5 && e1 / e2 < 4.5);
  csub_sparse_free(&o.J);
}

/* The spin-up beam over 0..4 s (the acceleration phase, largest tip rate): tip-history
 * error of generalized-α vs IDA at rtol 1e-10 falls by ≈ 4 per halving of the step. */
static void test_spinup(csub_context *ctx)
{
  const char *sets[] = {"omega_s=6"};
  csub_model *m = NULL;
  CHECK_OK(csub_model_load(ctx, "models/spinup-beam.yaml", 1, sets, &m));
  if (!m) return;
  long steps[3] = {400, 800, 1600};
  csub_real rt[2] = {1e-4, 1e-7};
  csub_accuracy_options o = {.n_rtol = 2,
                             .rtol = rt,
                             .n_ga = 3,
                             .ga_steps = steps,
                             .t_end = 4.0,
                             .n_samples = 40,
                             .rho_inf = 0.9};
  csub_accuracy_result r;
  CHECK_OK(csub_study_accuracy(ctx, m, &o, NULL, &r));
  CHECK(r.n_rows == 5);
  for (int i = 0; i < r.n_rows; i++)
    printf("accuracy spinup: %s rtol = %g step = %.4g err_tip = %.3e err_final = %.3e "
           "wall = %.3f s steps = %ld res = %ld jac = %ld\n",
           r.rows[i].method, r.rows[i].rtol, r.rows[i].step, r.rows[i].err_tip, r.rows[i].err_final,
           r.rows[i].wall_time_s, r.rows[i].steps, r.rows[i].residual_evals,
           r.rows[i].jacobian_evals);
  CHECK(r.tip_ref_max_m > 0.05);
  /* IDA converges to its own reference as the tolerance tightens */
  CHECK(r.rows[1].err_tip < r.rows[0].err_tip);
  CHECK(r.rows[1].err_tip < 1e-4);
  for (int i = 2; i < 4; i++) {
    double ratio = r.rows[i].err_tip / r.rows[i + 1].err_tip;
    CHECK(ratio > 3.3 && ratio < 4.7);
  }
  CHECK(r.rows[4].err_tip < 1e-3);
  csub_model_free(&m);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  test_oscillator(ctx);
  test_spinup(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_genalpha_order");
}
