/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The dynamic iteration matrix's options by name (csub_dyn_options.linear_solver, ordering,
 * condense): every valid combination integrates the steady spin of a mixed beam at its
 * analytic centrifugal stretch with the factorization it names; invalid values and
 * combinations are refused with a message; the model file takes the names. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "dyn/dyn_impl.h"
#include "dyn_fixtures.h"
#include "testlib.h"

static const double W = 4.0; /* rad/s */

static int steady_law(void *user, double t, double out[3])
{
  (void)user;
  out[0] = W * t;
  out[1] = W;
  out[2] = 0;
  return 0;
}

static void names(void)
{
  csub_dyn_linsol v = CSUB_DYN_LINSOL_KLU;
  CHECK(strcmp(csub_dyn_linsol_name(CSUB_DYN_LINSOL_KLU), "klu") == 0);
  CHECK(strcmp(csub_dyn_linsol_name(CSUB_DYN_LINSOL_SUNDIALS_KLU), "sundials-klu") == 0);
  CHECK(strcmp(csub_dyn_linsol_name(CSUB_DYN_LINSOL_MUMPS), "mumps") == 0);
  CHECK(csub_dyn_linsol_name((csub_dyn_linsol)2) == NULL);
  CHECK(csub_dyn_linsol_name((csub_dyn_linsol)5) == NULL);
  CHECK(csub_dyn_linsol_parse("sundials-klu", &v) == CSUB_OK && v == CSUB_DYN_LINSOL_SUNDIALS_KLU);
  CHECK(csub_dyn_linsol_parse("KLU", &v) == CSUB_EINPUT && v == CSUB_DYN_LINSOL_SUNDIALS_KLU);
}

/* Refused: the message names the field and what to use instead. */
static void refused(csub_context *ctx, csub_fe_model *fe, const csub_dyn_frame_motion *mo, int ls,
                    int ord, int cd, const char *text)
{
  csub_dyn_options op;
  csub_dyn_options_default(&op);
  op.linear_solver = (csub_dyn_linsol)ls;
  op.ordering = (csub_factor_ordering)ord;
  op.condense = (csub_factor_condense)cd;
  csub_dyn *d = NULL;
  CHECK(csub_dyn_create(ctx, fe, mo, &op, &d) == CSUB_EINVAL && d == NULL);
  const char *msg = csub_context_last_error(ctx);
  CHECK(msg != NULL && strstr(msg, text) != NULL);
  if (msg && !strstr(msg, text)) printf("test_dyn_linsol: message '%s' lacks '%s'\n", msg, text);
}

static void solvers(csub_context *ctx)
{
  beam_data b = {10, 2.8e7, 1e7, 1.4e4, 1.2, 70e9, 0.3, 0};
  csub_index tip;
  const double o[3] = {0, 0, 0};
  csub_fe_model *fe = fixture_beam(ctx, &b, 10, o, NULL, 0, &tip);
  CHECK(fe != NULL);
  if (fe == NULL) return;
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0, 0, 0}, steady_law, NULL};
  refused(ctx, fe, &mo, 2, 0, 0, "condense = CSUB_FACTOR_CONDENSE_LOCAL");
  refused(ctx, fe, &mo, 3, 0, 0, "ordering = CSUB_FACTOR_ORDERING_COLAMD");
  refused(ctx, fe, &mo, 7, 0, 0, "linear_solver = 7 out of range");
  refused(ctx, fe, &mo, 0, CSUB_FACTOR_ORDERING_SCOTCH, 0, "ordering = 3");
  refused(ctx, fe, &mo, 0, 0, 4, "condense = 4 out of range");
  refused(ctx, fe, &mo, 1, 0, 1, "sundials-klu takes SUNDIALS' own ordering");
  refused(ctx, fe, &mo, 0, CSUB_FACTOR_ORDERING_COLAMD, 1, "condense local orders");
  refused(ctx, fe, &mo, 4, CSUB_FACTOR_ORDERING_COLAMD, 0, "mumps orders by AMD");
  refused(ctx, fe, &mo, 4, 0, 1, "mumps orders by AMD");

  /* linear bar under ρAω²x: u(L) = ρAω²L³/(3EA), held by the relative equilibrium */
  const double want = b.rhoA * W * W * pow(b.L, 3) / (3 * b.EA);
  static const struct {
    int ls, ord, cd;
    const char *label;
  } combos[] = {{0, 0, 0, "klu/auto"},
                {0, 2, 0, "klu/colamd"},
                {0, 0, 1, "klu/local"},
                {1, 0, 0, "sundials-klu"},
                {4, 0, 0, "mumps"}};
  for (int c = 0; c < 5; c++) {
    csub_dyn_options op;
    csub_dyn_options_default(&op);
    op.tip_point = tip;
    op.threads = 1;
    op.linear_solver = (csub_dyn_linsol)combos[c].ls;
    op.ordering = (csub_factor_ordering)combos[c].ord;
    op.condense = (csub_factor_condense)combos[c].cd;
    csub_dyn *d = NULL;
    CHECK_OK(csub_dyn_create(ctx, fe, &mo, &op, &d));
    if (d == NULL) continue;
    csub_index n = csub_dyn_n_coords(d);
    double *q = calloc((size_t)n, sizeof *q);
    CHECK_OK(csub_dyn_steady_state(d, 0, q));
    CHECK_OK(csub_dyn_init(d, 0, q, NULL));
    double dev = 0, tr;
    for (int k = 1; k <= 5; k++) {
      CHECK_OK(csub_dyn_advance(d, 0.1 * k, &tr, NULL));
      csub_dyn_quantities qq;
      csub_dyn_get_quantities(d, &qq);
      dev = fmax(dev, fabs(qq.tip[0] - want) + fabs(qq.tip[1]));
    }
    /* the factorization the options name (white box: dyn_impl.h) */
    int klu_ok = combos[c].ls == 1 ? d->fac == NULL && d->dd == NULL
                 : combos[c].ls == 4
                     ? d->fac != NULL && csub_factor_get_backend(d->fac) == CSUB_FACTOR_MUMPS
                     : d->fac != NULL && csub_factor_get_backend(d->fac) == CSUB_FACTOR_KLU;
    csub_dyn_stats st;
    csub_dyn_get_stats(d, &st);
    printf("test_dyn_linsol: %-12s steps = %ld, klu_factor = %ld, max |u_tip - analytic| = "
           "%.3e m (u = %.6e m)\n",
           combos[c].label, st.steps, st.klu_factor, dev, want);
    CHECK(klu_ok);
    CHECK(combos[c].ls == 1 ? st.klu_factor == -1 : st.klu_factor >= 1);
    CHECK(dev < 2e-3 * want);
    free(q);
    csub_dyn_free(&d);
  }
  csub_fe_model_free(&fe);
}

/* A model including the tube's, with these solver lines; 0 or the load status. */
static int load_with(csub_context *ctx, const char *lines, csub_model **m)
{
  static const char *const path = "results/test-dyn-linsol/model.yaml";
  FILE *f = fopen(path, "w");
  if (f == NULL) return CSUB_EIO;
  fprintf(f, "include: [../../models/tube.yaml]\nsolver:\n%s", lines);
  fclose(f);
  return csub_model_load(ctx, path, 0, NULL, m);
}

/* The model file's keys (solver.dynamic_*): names accepted, unknown ones refused at their
 * line, and the dyn options the run takes from them. */
static void model_keys(csub_context *ctx)
{
  CHECK_OK(csub_mkdir_p(ctx, "results/test-dyn-linsol"));
  csub_model *m = NULL;
  CHECK_OK(load_with(ctx, "  dynamic_ordering: colamd\n", &m));
  if (m) {
    CHECK(m->solver.dyn_ordering == CSUB_FACTOR_ORDERING_COLAMD);
    CHECK(m->solver.dyn_condense == CSUB_FACTOR_CONDENSE_NONE);
    CHECK(m->solver.dyn_linear_solver == CSUB_DYN_LINSOL_KLU);
  }
  csub_model_free(&m);
  CHECK_OK(load_with(ctx, "  dynamic_condense: local\n", &m));
  if (m) CHECK(m->solver.dyn_condense == CSUB_FACTOR_CONDENSE_LOCAL);
  csub_model_free(&m);
  CHECK_OK(load_with(ctx, "  dynamic_linear_solver: sundials-klu\n", &m));
  if (m) CHECK(m->solver.dyn_linear_solver == CSUB_DYN_LINSOL_SUNDIALS_KLU);
  csub_model_free(&m);
  CHECK_OK(load_with(ctx, "  dynamic_linear_solver: mumps\n", &m));
  if (m) CHECK(m->solver.dyn_linear_solver == CSUB_DYN_LINSOL_MUMPS);
  csub_model_free(&m);
  static const struct {
    const char *lines, *want;
  } bad[] = {
      {"  dynamic_ordering: scotch\n",
       "model.yaml:3:21: solver.dynamic_ordering: unknown value, got the string 'scotch'"},
      {"  dynamic_linear_solver: 2\n", "solver.dynamic_linear_solver: unknown value"},
      {"  dynamic_condense: local\n  dynamic_ordering: colamd\n",
       "solver.dynamic_ordering: colamd has no effect with dynamic_condense local"},
      {"  dynamic_linear_solver: sundials-klu\n  dynamic_condense: local\n",
       "solver.dynamic_linear_solver: sundials-klu takes SUNDIALS' own ordering"},
      {"  dynamic_linear_solver: mumps\n  dynamic_ordering: colamd\n",
       "solver.dynamic_linear_solver: mumps orders by AMD"},
  };
  for (int i = 0; i < 5; i++) {
    CHECK(load_with(ctx, bad[i].lines, &m) == CSUB_EINPUT && m == NULL);
    const char *msg = csub_context_last_error(ctx);
    int ok = msg && strstr(msg, bad[i].want);
    if (!ok) printf("test_dyn_linsol: got '%s', expected '%s'\n", msg, bad[i].want);
    CHECK(ok);
  }
}

int main(void)
{
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  names();
  solvers(ctx);
  model_keys(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_linsol");
}
