/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path` on a reduced tube (reduction != full) against the full model's path of
 * the same mesh (half tube 4 x 6, L = 0.6 m, tip force −P):
 *  - Galerkin exactness: a mixed (SPLIT) basis that contains the full limit state
 *    z_C = (u_C, σ_C) and the null vector of the full tangent there (static modes ±C + the
 *    critical mode of C, their stresses in the stress space) has q_C as an equilibrium with
 *    a singular reduced tangent, so its limit load IS the full one (1e-6) — this is model 2
 *    as `corosub path` traces it by default (stress: auto = split, critical_modes: 1); the
 *    tip deflection at the limit agrees too (1e-5);
 *  - model 1 (the seed's 12 + 14 modes; on the half model 3 frame + 3 constraint + 14
 *    natural columns, split) is stiffer: no limit point below 1.03 × the full limit and a
 *    load above it when the path stops at the deflection bound;
 *  - the paper's literal model 2 (critical_modes 0), split and tied, is reported;
 *  - the result files: path.csv, summary.json with "reduction" and the basis counts, and
 *    the tip deflection of the expanded state (csv) equal to the interface coordinate
 *    (limit point) to 1e-9. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

static csub_context *ctx;

static csub_model *load(const char *file, int n, const char **extra)
{
  const char *sets[16] = {"n_circ=4", "n_axial=6", "length=0.6"};
  int k = 3;
  for (int i = 0; i < n && k < 16; i++) sets[k++] = extra[i];
  csub_model *m = NULL;
  CHECK_OK(csub_model_load(ctx, file, k, sets, &m));
  return m;
}

typedef struct at_limit {
  int have;
  double load, deflection;
} at_limit;
static int on_sample(void *u, const csub_study_path_sample *s)
{
  at_limit *a = u;
  if (!a->have && strcmp(s->type, "limit_max") == 0) {
    a->have = 1;
    a->load = s->load;
    a->deflection = s->deflection;
  }
  return 0;
}

static char *slurp(const char *dir, const char *name)
{
  char p[1024];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  FILE *f = fopen(p, "rb");
  if (!f) return NULL;
  char *buf = calloc(1, 1 << 20);
  size_t n = fread(buf, 1, (1 << 20) - 1, f);
  buf[n] = 0;
  fclose(f);
  return buf;
}

int main(void)
{
  csub_context_create(&ctx);
  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_sample};
  csub_study_path_result res;

  /* full model */
  const char *full_sets[] = {"reduction=full"};
  csub_model *mf = load("models/tube.yaml", 1, full_sets);
  at_limit af = {0};
  o.point_user = &af;
  CHECK_OK(csub_study_path(ctx, mf, NULL, &o, &res));
  const double Pf = res.n_limit > 0 ? res.limit_load[0] : NAN, wf = res.limit_deflection[0];
  printf("test_pathstudy_reduced: full (%lld unknowns): limit %.9g N at %.6g m\n",
         (long long)res.n_unknowns, Pf, wf);
  CHECK(res.n_limit > 0 && Pf > 0);
  csub_model_free(&mf);

  /* model 2 as `corosub path --set reduction=model2` traces it, into a result folder */
  char dir[512];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "pathstudy_reduced") == 0);
  const char *m2_sets[] = {"reduction=model2"};
  csub_model *m2 = load("models/tube.yaml", 1, m2_sets);
  at_limit a2 = {0};
  o.point_user = &a2;
  CHECK_OK(csub_study_path(ctx, m2, dir, &o, &res));
  const double P2 = res.n_limit > 0 ? res.limit_load[0] : NAN;
  printf("test_pathstudy_reduced: model 2 (split + critical, %lld coordinates): limit %.9g N "
         "(%+.2e rel.) at %.6g m\n",
         (long long)res.n_unknowns, P2, (P2 - Pf) / Pf, res.limit_deflection[0]);
  CHECK(res.n_unknowns == 19); /* 3 constraint + 10 natural + 4 static + 2 critical */
  CHECK_CLOSE(P2, Pf, 1e-6, 0);
  CHECK(fabs(P2 - Pf) < 0.03 * Pf);
  CHECK_CLOSE(res.limit_deflection[0], wf, 1e-5, 0);
  /* the csv's deflection is the expanded state's tip displacement; the limit point's comes
   * from the tip's constraint coordinate: the same number (internal modes vanish there) */
  CHECK(a2.have);
  CHECK_CLOSE(a2.deflection, res.limit_deflection[0], 1e-9, 0);
  char *js = slurp(dir, "summary.json"), *csv = slurp(dir, "path.csv");
  CHECK(js && strstr(js, "\"reduction\": \"model2\""));
  CHECK(js && strstr(js, "\"stress\": \"split\""));
  CHECK(js && strstr(js, "\"critical\": 2"));
  CHECK(js && strstr(js, "\"static\": 4"));
  /* the split stress space's size and its pair stresses (none for model 2: docs/reduction.md
   * "Never softer") */
  CHECK(js && strstr(js, "\"stress_columns\": ") && !strstr(js, "\"stress_columns\": 0,"));
  CHECK(js && strstr(js, "\"stress_pairs\": \"auto\""));
  CHECK(csv && strncmp(csv, "step,branch,load_factor,load_N", 30) == 0);
  CHECK(csv && strstr(csv, "limit_max"));
  free(js), free(csv);
  csub_test_rmtree(dir);
  csub_model_free(&m2);

  /* model 1: stiffer (no limit before the deflection bound, load far above the limit) */
  const char *m1_sets[] = {"reduction=model1", "max_deflection=0.08"};
  csub_model *m1 = load("models/tube.yaml", 2, m1_sets);
  at_limit a1 = {0};
  o.point_user = &a1;
  CHECK_OK(csub_study_path(ctx, m1, NULL, &o, &res));
  printf("test_pathstudy_reduced: model 1 (split, %lld coordinates): %d limit points, "
         "max load %.6g N (%+.1f %% of the full limit), stop %s\n",
         (long long)res.n_unknowns, res.n_limit, res.max_load, 100 * (res.max_load - Pf) / Pf,
         res.stop);
  CHECK(res.n_limit == 0 || res.limit_load[0] > 1.03 * Pf);
  CHECK(res.max_load > 1.03 * Pf);
  csub_model_free(&m1);

  /* the paper's literal model 2: no critical modes, split and tied (reported) */
  for (int k = 0; k < 2; k++) {
    const char *lit_sets[] = {"critical_modes=0", k ? "stress=tied" : "stress=split"};
    csub_model *ml = load("tests/pathstudy/tube_reduced.yaml", 2, lit_sets);
    CHECK_OK(csub_study_path(ctx, ml, NULL, &o, &res));
    printf("test_pathstudy_reduced: model 2 literal (%s, critical_modes 0, %lld coordinates): "
           "limit %.7g N (%+.2f %%)\n",
           k ? "tied" : "split", (long long)res.n_unknowns, res.n_limit ? res.limit_load[0] : NAN,
           res.n_limit ? 100 * (res.limit_load[0] - Pf) / Pf : NAN);
    CHECK(res.n_unknowns == 17);
    csub_model_free(&ml);
  }

  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_reduced");
}
