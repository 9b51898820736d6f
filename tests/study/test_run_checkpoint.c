/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The run's versioned checkpoint (src/study/run_checkpoint.c): a run of the spin-up beam
 * (models/spinup-beam.yaml) stopped at t1 writes version 4; the same checkpoint rewritten
 * in the unversioned layout of earlier builds (version 3) resumes to the same history, both
 * within the tolerance of an uninterrupted run; a version this build does not know is
 * refused with a message naming the file. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "history_read.h"
#include "testlib.h"

static char *slurp(const char *path, long *n)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  *n = ftell(f);
  rewind(f);
  char *b = malloc((size_t)*n + 1);
  if (b && fread(b, 1, (size_t)*n, f) != (size_t)*n) {
    free(b);
    b = NULL;
  }
  fclose(f);
  return b;
}

static int spit(const char *path, const char *b, long n)
{
  FILE *f = fopen(path, "wb");
  if (f == NULL) return -1;
  int ok = fwrite(b, 1, (size_t)n, f) == (size_t)n;
  return fclose(f) == 0 && ok ? 0 : -1;
}

/* Offset of the run's head (MARK = -1, version) among the checkpoint's values. */
static long find_head(const char *b, long n, double version)
{
  double head[2] = {-1.0, version};
  for (long i = 0; i + 16 <= n; i++)
    if (memcmp(b + i, head, sizeof head) == 0) return i;
  return -1;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const char *sets[1] = {"omega_s=6"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/spinup-beam.yaml", 1, sets, &model));
  if (model == NULL) return csub_test_summary("test_run_checkpoint");
  model->solver.t_end = 3.0;
  model->outputs.history_interval = 0.05;
  model->outputs.vtu_interval = 0;
  const char *dirs[4] = {"results/test-run-checkpoint/whole", "results/test-run-checkpoint/v4",
                         "results/test-run-checkpoint/v3", "results/test-run-checkpoint/v5"};
  char path[4][256], hist[4][256];
  for (int i = 0; i < 4; i++) {
    CHECK_OK(csub_mkdir_p(ctx, dirs[i]));
    snprintf(path[i], sizeof path[i], "%s/checkpoint.bin", dirs[i]);
    snprintf(hist[i], sizeof hist[i], "%s/history.csv", dirs[i]);
    remove(path[i]);
    remove(hist[i]);
  }
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.checkpoint_wall = -1;
  CHECK_OK(csub_study_run_ex(ctx, model, dirs[0], &ro)); /* uninterrupted */
  ro.stop_time = 1.2;                                    /* ψ'' ≠ 0 across the stop */
  CHECK_OK(csub_study_run_ex(ctx, model, dirs[1], &ro));
  long n = 0, np = 0;
  char *b = slurp(path[1], &n), pp[256];
  snprintf(pp, sizeof pp, "%s/history.csv.partial", dirs[1]);
  char *partial = slurp(pp, &np);
  CHECK(b != NULL && partial != NULL);
  long h = b ? find_head(b, n, 4.0) : -1;
  CHECK(h > 24);
  if (h > 24 && partial) {
    /* version 3: the same values without the head and without version 4's last three
     * (the counts of unstable directions and the det sign); n_extra (int64 at byte 16)
     * five less */
    int64_t nx;
    memcpy(&nx, b + 16, sizeof nx);
    char *c = malloc((size_t)n);
    const long v3 = 8 * (long)(nx - 5), tail = h + 16 + 8 * (long)(nx - 2);
    memcpy(c, b, (size_t)h);
    memcpy(c + h, b + h + 16, (size_t)v3);
    memcpy(c + h + v3, b + tail, (size_t)(n - tail));
    nx -= 5;
    memcpy(c + 16, &nx, sizeof nx);
    CHECK(spit(path[2], c, n - 40) == 0);
    free(c);
    double v5 = 5.0; /* a version from the future */
    memcpy(b + h + 8, &v5, sizeof v5);
    CHECK(spit(path[3], b, n) == 0);
    for (int i = 2; i < 4; i++) {
      char q[256];
      snprintf(q, sizeof q, "%s/history.csv.partial", dirs[i]);
      CHECK(spit(q, partial, np) == 0);
    }
  }
  free(b);
  free(partial);
  ro.stop_time = 0;
  ro.resume = 1;
  CHECK_OK(csub_study_run_ex(ctx, model, dirs[1], &ro));
  CHECK_OK(csub_study_run_ex(ctx, model, dirs[2], &ro));
  CHECK(csub_study_run_ex(ctx, model, dirs[3], &ro) == CSUB_EINPUT);
  const char *msg = csub_context_last_error(ctx);
  printf("test_run_checkpoint: refused: %s\n", msg);
  CHECK(strstr(msg, path[3]) != NULL && strstr(msg, "version 5") != NULL);
  /* the two resumed histories are the same file; both follow the uninterrupted run */
  long n1 = 0, n2 = 0;
  char *b1 = slurp(hist[1], &n1), *b2 = slurp(hist[2], &n2);
  CHECK(b1 && b2 && n1 == n2 && memcmp(b1, b2, (size_t)n1) == 0);
  free(b1);
  free(b2);
  history h0, h1;
  CHECK(history_read(hist[0], &h0) == 0 && history_read(hist[1], &h1) == 0);
  const int ct = history_col(&h0, "time_s"), cu = history_col(&h0, "tip_uy_m");
  CHECK(ct == 0 && cu > 0 && h0.nrow == 61 && h1.nrow == h0.nrow && h1.ncol == h0.ncol);
  double peak = 0, diff = 0;
  for (int k = 0; cu > 0 && k < h0.nrow && k < h1.nrow; k++) {
    peak = fmax(peak, fabs(history_at(&h0, k, cu)));
    diff = fmax(diff, fabs(history_at(&h0, k, cu) - history_at(&h1, k, cu)) +
                          fabs(history_at(&h0, k, ct) - history_at(&h1, k, ct)));
  }
  printf("test_run_checkpoint: rows %d, peak |u_y| = %.4g m, max |whole - resumed| = %.3g m\n",
         h0.nrow, peak, diff);
  history_free(&h0);
  history_free(&h1);
  CHECK(peak > 0.01 && diff <= 2e-4 * peak);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_run_checkpoint");
}
