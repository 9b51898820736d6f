/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint/restart of a multibody (free-frame) run: models/double-pendulum.yaml (two soft
 * flexible beams) run uninterrupted to 0.6 s, and run again, stopped at 0.25 s (stop_time:
 * checkpoint.bin written atomically, history.csv.partial left) and resumed (resume = 1) to
 * 0.6 s. The resumed history must equal the uninterrupted one: IDA continues from the
 * checkpoint's step history, but the new process's fresh Jacobian makes the two step
 * sequences part after 0.25 s, so
 * the histories agree to the integration tolerance (rtol 1e-10), not bit for bit; every
 * column is compared relative to its peak (at least 1e-6 in its unit; the energy error
 * relative to the peak kinetic energy), to 1e-7. Also: no checkpoint
 * → CSUB_EIO; another system's checkpoint → CSUB_EINPUT; the run's values of the checkpoint
 * in version 1 (earlier builds) resume to the same history, an unknown version is refused. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/rigid.h"
#include "corosub/study.h"
#include "history_read.h"
#include "testlib.h"

void openblas_set_num_threads(int n);

static csub_model *load(csub_context *ctx, const char *file, double t_end)
{
  csub_model *m = NULL;
  if (csub_model_load(ctx, file, 0, NULL, &m)) return NULL;
  m->solver.t_end = t_end;
  m->solver.rtol = 1e-10;
  m->solver.atol = 1e-12;
  m->outputs.history_interval = 0.01;
  m->outputs.vtu_interval = 0.1;
  return m;
}

/* A versioned checkpoint rewritten (csub_rigid_checkpoint_write's layout: magic, ny, nb,
 * n_extra, 8 counters, t, h, y, y', 9 nb chart values, the caller values, ...): version 1
 * (mark and version number left out) when version = 1, else the version number changed. */
static int rewrite_version(const char *path, int version)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return -1;
  static char b[1 << 20];
  size_t n = fread(b, 1, sizeof b, f);
  fclose(f);
  int64_t h[3];
  if (n < 32 + 64 + 16) return -1;
  memcpy(h, b + 8, sizeof h);
  size_t at = 8 + 24 + 64 + 16 + 16 * (size_t)h[0] + 72 * (size_t)h[1];
  double mark[2];
  if (at + 16 > n) return -1;
  memcpy(mark, b + at, sizeof mark);
  if (mark[0] != -1) return -1; /* a versioned file */
  if (version == 1) {
    h[2] -= 2;
    memcpy(b + 8, h, sizeof h);
    memmove(b + at, b + at + 16, n - at - 16);
    n -= 16;
  } else {
    mark[1] = version;
    memcpy(b + at, mark, sizeof mark);
  }
  f = fopen(path, "wb");
  if (f == NULL) return -1;
  int ok = fwrite(b, 1, n, f) == n;
  return fclose(f) == 0 && ok ? 0 : -1;
}

static int file_exists(const char *dir, const char *name)
{
  char p[512];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  FILE *f = fopen(p, "r");
  if (f) fclose(f);
  return f != NULL;
}

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const char *ref = "results/test-mb-checkpoint/ref", *cut = "results/test-mb-checkpoint/cut";
  csub_model *m = load(ctx, "models/double-pendulum.yaml", 0.6);
  CHECK(m != NULL);
  if (!m) return csub_test_summary("test_multibody_checkpoint");
  CHECK_OK(csub_mkdir_p(ctx, ref));
  CHECK_OK(csub_mkdir_p(ctx, cut));
  remove("results/test-mb-checkpoint/cut/checkpoint.bin");
  remove("results/test-mb-checkpoint/cut/history.csv");
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.checkpoint_wall = 0;
  CHECK_OK(csub_study_run_multibody_ex(ctx, m, ref, &ro));
  /* no checkpoint yet: resume refused, nothing run */
  ro.resume = 1;
  CHECK(csub_study_run_multibody_ex(ctx, m, cut, &ro) == CSUB_EIO);
  /* interrupted at the first output row ≥ 0.25 s */
  ro.resume = 0;
  ro.stop_time = 0.25;
  CHECK_OK(csub_study_run_multibody_ex(ctx, m, cut, &ro));
  CHECK(file_exists(cut, "checkpoint.bin") && file_exists(cut, "history.csv.partial") &&
        !file_exists(cut, "history.csv"));
  /* resumed with the same set-up */
  ro.stop_time = 0;
  ro.resume = 1;
  CHECK_OK(csub_study_run_multibody_ex(ctx, m, cut, &ro));
  CHECK(file_exists(cut, "history.csv") && file_exists(cut, "history.resumed-from.csv") &&
        !file_exists(cut, "history.csv.partial"));
  history a, b;
  CHECK(history_read("results/test-mb-checkpoint/ref/history.csv", &a) == 0);
  CHECK(history_read("results/test-mb-checkpoint/cut/history.csv", &b) == 0);
  CHECK(a.nrow == 61 && a.nrow == b.nrow && a.ncol == b.ncol);
  double worst = 0, worst_before = 0;
  int wc = -1;
  const int csteps = history_col(&a, "steps"), cerr = history_col(&a, "energy_error_J");
  double kmax = 0;
  for (int r = 0; r < a.nrow; r++)
    kmax = fmax(kmax, history_at(&a, r, history_col(&a, "kinetic_J")));
  for (int c = 1; c < a.ncol && a.nrow == b.nrow; c++) {
    if (c == csteps) continue; /* a restart changes the step sequence */
    double peak = 0, d = 0, d0 = 0;
    for (int r = 0; r < a.nrow; r++) {
      peak = fmax(peak, fabs(history_at(&a, r, c)));
      double e = fabs(history_at(&a, r, c) - history_at(&b, r, c));
      d = fmax(d, e);
      if (history_at(&a, r, 0) <= 0.25 + 1e-12) d0 = fmax(d0, e);
    }
    peak = fmax(peak, 1e-6);    /* columns that stay ~0 (the pivot's frame origin) */
    if (c == cerr) peak = kmax; /* the energy error: on the energy scale */
    if (d / peak > worst) worst = d / peak, wc = c;
    worst_before = fmax(worst_before, d0 / peak);
  }
  for (int r = 0; r < a.nrow && a.nrow == b.nrow; r++)
    CHECK(history_at(&a, r, 0) == history_at(&b, r, 0));
  printf("test_multibody_checkpoint: %d rows; largest difference resumed vs uninterrupted = "
         "%.3g of the column's peak (column %s); rows before the stop: %.3g (copied)\n",
         a.nrow, worst, wc >= 0 ? a.names[wc] : "-", worst_before);
  CHECK(worst_before == 0);
  CHECK(worst < 1e-7);
  history_free(&a), history_free(&b);
  /* the run's values are versioned (run_mb_checkpoint.c): a version this build does not
   * know is refused naming the file; version 1 (no version, earlier builds) is still read
   * and resumes to the same history, byte for byte */
  const char *cut1 = "results/test-mb-checkpoint/cut1";
  CHECK_OK(csub_mkdir_p(ctx, cut1));
  remove("results/test-mb-checkpoint/cut1/checkpoint.bin");
  remove("results/test-mb-checkpoint/cut1/history.csv");
  ro.resume = 0;
  ro.stop_time = 0.25;
  CHECK_OK(csub_study_run_multibody_ex(ctx, m, cut1, &ro));
  ro.stop_time = 0;
  ro.resume = 1;
  CHECK(rewrite_version("results/test-mb-checkpoint/cut1/checkpoint.bin", 3) == 0);
  CHECK(csub_study_run_multibody_ex(ctx, m, cut1, &ro) == CSUB_EINPUT);
  const char *msg = csub_context_last_error(ctx);
  printf("test_multibody_checkpoint: refused: %s\n", msg);
  CHECK(strstr(msg, "cut1/checkpoint.bin") && strstr(msg, "version 3"));
  CHECK(rewrite_version("results/test-mb-checkpoint/cut1/checkpoint.bin", 2) == 0);
  CHECK(rewrite_version("results/test-mb-checkpoint/cut1/checkpoint.bin", 1) == 0);
  CHECK_OK(csub_study_run_multibody_ex(ctx, m, cut1, &ro));
  CHECK(history_read("results/test-mb-checkpoint/cut/history.csv", &a) == 0);
  CHECK(history_read("results/test-mb-checkpoint/cut1/history.csv", &b) == 0);
  int same = a.nrow == b.nrow && a.ncol == b.ncol;
  for (int r = 0; same && r < a.nrow; r++)
    for (int c = 0; same && c < a.ncol; c++) same = history_at(&a, r, c) == history_at(&b, r, c);
  CHECK(same);
  history_free(&a), history_free(&b);
  /* another system's checkpoint (the one-beam pendulum) is refused */
  csub_model *p = load(ctx, "models/flexible-pendulum.yaml", 0.6);
  CHECK(p != NULL);
  if (p) {
    ro.resume = 1;
    CHECK(csub_study_run_multibody_ex(ctx, p, cut, &ro) == CSUB_EINPUT);
    printf("test_multibody_checkpoint: refused: %s\n", csub_context_last_error(ctx));
  }
  csub_model_free(&p);
  csub_model_free(&m);
  csub_context_free(&ctx);
  return csub_test_summary("test_multibody_checkpoint");
}
