/* SPDX-License-Identifier: GPL-3.0-or-later */
/* corosub sweep on the spin-up beam (omega_s, tip bound 0.4 m): serial and parallel sweeps
 * give the same sweep.csv, verdicts agree with the recorded tip peaks, failed runs count
 * as failed. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/study.h"
#include "sweep_tmp.h"
#include "testlib.h"

static const char *model = "tests/sweep/spinup-short.yaml";

/* sweep.csv without its wall_time_s column (the 8th), which differs from run to run. */
static char *strip_wall(char *csv)
{
  if (!csv) return NULL;
  char *out = malloc(strlen(csv) + 1), *o = out;
  int field = 0;
  for (const char *p = csv; *p; p++) {
    if (*p == '\n')
      field = 0;
    else if (*p == ',')
      field++;
    if (field != 7) *o++ = *p;
  }
  *o = '\0';
  free(csv);
  return out;
}

static char *sweep(csub_context *ctx, int workers, int n_sets, const char **sets,
                   csub_sweep_result *r)
{
  csub_sweep_options o;
  memset(&o, 0, sizeof o);
  snprintf(o.param, sizeof o.param, "omega_s");
  o.lo = 2;
  o.hi = 10;
  o.tol = 0.5;
  o.bound = 0.04; /* 0.04 × 10 m */
  o.workers = workers;
  char dir[512], path[600];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "sweep_spinup") == 0);
  CHECK_OK(csub_study_sweep(ctx, model, n_sets, sets, &o, dir, r));
  snprintf(path, sizeof path, "%s/sweep.csv", dir);
  char *csv = sweep_tmp_read(path);
  /* every point ran `run` into its own folder */
  snprintf(path, sizeof path, "%s/points/%d/summary.json", dir, r->n_points - 1);
  char *js = sweep_tmp_read(path);
  CHECK(js != NULL);
  free(js);
  csub_test_rmtree(dir);
  return csv;
}

/* Verdict of each row against its recorded tip peak: stable ⇔ peak < 0.4 m. */
static void check_rows(const char *csv)
{
  const char *line = strchr(csv, '\n');
  int rows = 0;
  while (line && line[1]) {
    line++;
    int k, round;
    double v, ind, tip;
    char verdict[16];
    if (sscanf(line, "%d,%d,%lf,%15[a-z],%lf,%lf", &k, &round, &v, verdict, &ind, &tip) == 6) {
      rows++;
      if (strcmp(verdict, "stable") == 0)
        CHECK(tip < 0.4 && ind < 1);
      else
        CHECK(strcmp(verdict, "unstable") == 0 && tip >= 0.4 && ind >= 1);
    }
    line = strchr(line, '\n');
  }
  CHECK(rows >= 8);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  csub_sweep_result r1, r2;
  char *serial = strip_wall(sweep(ctx, 1, 0, NULL, &r1));
  char *parallel = strip_wall(sweep(ctx, 2, 0, NULL, &r2));
  CHECK(serial && parallel);
  if (serial && parallel) {
    CHECK(strcmp(serial, parallel) == 0);
    check_rows(serial);
  }
  CHECK(r1.bracketed && strcmp(r1.stop, "converged") == 0);
  CHECK(r1.bracket_hi - r1.bracket_lo <= 0.5);
  CHECK(r1.critical_value == r2.critical_value);
  /* the tip deflection grows about linearly with omega_s (0.40 m at 4 rad/s, Simo &
   * Vu-Quoc's case), so 0.4 m is crossed close to 4 rad/s */
  CHECK(r1.bracket_lo < 4.2 && r1.bracket_hi > 3.8);
  free(serial);
  free(parallel);

  /* a run that cannot finish (20 steps allowed per output interval: enough at
   * omega_s = 2 only) is failed, never unstable: no bracket without an unstable point */
  const char *sets[] = {"max_steps=20", "omega_s=1"}; /* omega_s=1 is replaced by the sweep */
  csub_sweep_result rf;
  char *csv = sweep(ctx, 2, 2, sets, &rf);
  CHECK(!rf.bracketed && rf.n_failed == rf.n_points - 1 && rf.n_points > 2);
  CHECK(isnan(rf.bracket_hi) && isnan(rf.critical_value));
  CHECK(csv && !strstr(csv, "unstable") && strstr(csv, ",failed,"));
  free(csv);
  csub_context_free(&ctx);
  return csub_test_summary("test_sweep_spinup");
}
