/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced-basis cache key (csub_study_reduce_key): equal for models that differ only
 * in what the basis does not depend on (hub motion, solver, outputs), different for what
 * it does (thickness, tip mass, mesh, critical modes, stress formulation, load sign); a
 * second csub_study_reduce reports cached = 1, also for a sweep point (accel_scale) and
 * under another cache file name (the shared copy); the file stores the key. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/model.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "testlib.h"

static csub_context *ctx;

/* Key of tests/pathstudy/tube_reduced.yaml with one more override (NULL: none). */
static void key_of(const char *set, int stress, char key[65])
{
  const char *sets[4] = {"n_circ=4", "n_axial=6", "static_modes=0", "critical_modes=0"};
  const char *all[5];
  int n = 0;
  for (int i = 0; i < 4; i++) all[n++] = sets[i];
  if (set) all[n++] = set;
  csub_model *m = NULL;
  memset(key, 0, 65);
  CHECK_OK(csub_model_load(ctx, "tests/pathstudy/tube_reduced.yaml", n, all, &m));
  if (m) CHECK_OK(csub_study_reduce_key(ctx, m, 0, stress, key));
  CHECK(strlen(key) == 64);
  csub_model_free(&m);
}

static csub_model *model_with(const char *set)
{
  const char *sets[5] = {"n_circ=4", "n_axial=6", "static_modes=0", "critical_modes=0", set};
  csub_model *m = NULL;
  CHECK_OK(csub_model_load(ctx, "tests/pathstudy/tube_reduced.yaml", set ? 5 : 4, sets, &m));
  return m;
}

int main(void)
{
  csub_context_create(&ctx);
  char base[65], k[65];
  key_of(NULL, -1, base);
  /* not part of the basis: the hub motion, the end time, ... */
  key_of("accel_scale=1.2", -1, k);
  CHECK(strcmp(k, base) == 0);
  key_of("t_end=2.5", -1, k);
  CHECK(strcmp(k, base) == 0);
  /* ... part of it */
  static const char *const differ[] = {"thickness=0.6e-3", "tip_mass=6",       "n_axial=7",
                                       "natural_modes=11", "stress=condensed", "length=0.61"};
  for (size_t i = 0; i < sizeof differ / sizeof differ[0]; i++) {
    key_of(differ[i], -1, k);
    if (strcmp(k, base) == 0) fprintf(stderr, "test_reduce_key: %s kept the key\n", differ[i]);
    CHECK(strcmp(k, base) != 0);
  }
  /* critical modes (they need static modes: compare two model-2 like variants) */
  {
    const char *s1[] = {"n_circ=4", "n_axial=6", "critical_modes=1"};
    const char *s2[] = {"n_circ=4", "n_axial=6", "critical_modes=2"};
    csub_model *a = NULL, *b = NULL;
    char ka[65] = "", kb[65] = "";
    CHECK_OK(csub_model_load(ctx, "tests/pathstudy/tube_reduced.yaml", 3, s1, &a));
    CHECK_OK(csub_model_load(ctx, "tests/pathstudy/tube_reduced.yaml", 3, s2, &b));
    if (a && b) {
      CHECK_OK(csub_study_reduce_key(ctx, a, 0, -1, ka));
      CHECK_OK(csub_study_reduce_key(ctx, b, 0, -1, kb));
      CHECK(strcmp(ka, kb) != 0);
    }
    csub_model_free(&a), csub_model_free(&b);
  }
  /* an explicit formulation replaces the model's: tied (the model's) = explicit tied */
  key_of(NULL, 1, k);
  CHECK(strcmp(k, base) == 0);
  key_of(NULL, 0, k);
  CHECK(strcmp(k, base) != 0);
  csub_model *m = model_with(NULL);
  CHECK(csub_study_reduce_key(ctx, m, 0, 3, k) == CSUB_EINVAL);
  CHECK(csub_study_reduce_key(ctx, m, 1, -1, k) == CSUB_EINVAL);

  /* the cache: build, then cached for the same model and for a sweep point */
  char dir[512], file[600], other[600];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "reduce_key") == 0);
  snprintf(file, sizeof file, "%s/tube.csubred", dir);
  snprintf(other, sizeof other, "%s/tube-other-name.csubred", dir);
  csub_reduced *red = NULL;
  int cached = -1;
  CHECK_OK(csub_study_reduce(ctx, m, 0, file, 1, &red, NULL, &cached)); /* rebuild */
  CHECK(cached == 0 && red != NULL);
  csub_reduced_free(&red);
  CHECK_OK(csub_study_reduce(ctx, m, 0, file, 0, &red, NULL, &cached));
  CHECK(cached == 1);
  char stored[65] = "";
  csub_reduced *loaded = NULL;
  CHECK_OK(csub_reduced_load(ctx, file, &loaded, stored));
  CHECK(strcmp(stored, base) == 0);
  CHECK(loaded && red && csub_reduced_size(loaded) == csub_reduced_size(red));
  CHECK(csub_reduced_size(red) == 3 + 3 + 10); /* frame, constraint, natural */
  csub_reduced_free(&loaded);
  csub_reduced_free(&red);
  csub_model *ms = model_with("accel_scale=1.2");
  CHECK_OK(csub_study_reduce(ctx, ms, 0, file, 0, &red, NULL, &cached));
  CHECK(cached == 1);
  csub_reduced_free(&red);
  /* another cache file name (e.g. one per model hash): found through the shared copy */
  CHECK_OK(csub_study_reduce(ctx, ms, 0, other, 0, &red, NULL, &cached));
  CHECK(cached == 1);
  csub_reduced_free(&red);
  /* a change the basis depends on rebuilds (its shared copy from an earlier run removed) */
  csub_model *mt = model_with("thickness=0.6e-3");
  char kt[65] = "", shared[256];
  CHECK_OK(csub_study_reduce_key(ctx, mt, 0, -1, kt));
  snprintf(shared, sizeof shared, "results/tube-reduce-test-reduce/tube.basis-%.16s.csubred", kt);
  remove(shared);
  CHECK_OK(csub_study_reduce(ctx, mt, 0, file, 0, &red, NULL, &cached));
  CHECK(cached == 0);
  csub_reduced_free(&red);
  csub_test_rmtree(dir);
  csub_model_free(&m), csub_model_free(&ms), csub_model_free(&mt);
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_key");
}
