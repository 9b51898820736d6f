/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Work-precision benchmark (docs/accuracy.md): IDA over rtol 1e-2..1e-8 and fixed-step
 * generalized-alpha against IDA at 1e-10, on the spin-up beam (0-30 s) and a coarse tube
 * maneuver (short window). Writes benchmarks/out/accuracy-<case>/accuracy.csv and
 * summary.json; prints `bench_accuracy: key = value` lines.
 * Usage: bench_accuracy [MODEL T_END [--set NAME=VALUE ...] [--rtol R1,R2,...]
 *        [--ref-rtol R] [--max-steps N] [--ga-steps N1,N2,...] [--rho RHO] [--samples N] [--label L]
 *        [--controller undamped|run] [--checkpoint PATH] [--ga-newton-rtol R]]
 * (default: both cases) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

static int bench(csub_context *ctx, const char *label, const char *path, double t_end,
                 int n_samples, int n_sets, const char **sets, const csub_accuracy_options *base,
                 long max_steps)
{
  csub_model *m = NULL;
  int rc = csub_model_load(ctx, path, n_sets, sets, &m);
  if (rc) return rc;
  /* IDA's step limit per output interval (solver.max_steps, at most 100000 in a model
   * file): a tight reference through the buckle needs ~1e-8 s steps */
  if (max_steps > 0) m->solver.max_steps = max_steps;
  char dir[512];
  snprintf(dir, sizeof dir, "benchmarks/out/accuracy-%s", label);
  rc = csub_mkdir_p(ctx, dir);
  csub_accuracy_options o = {0};
  if (base) o = *base;
  o.t_end = t_end;
  o.n_samples = n_samples;
  csub_accuracy_result r;
  if (rc == CSUB_OK) rc = csub_study_accuracy(ctx, m, &o, dir, &r);
  if (rc == CSUB_OK) {
    printf("bench_accuracy: %s.t_end = %g s\n", label, t_end);
    printf("bench_accuracy: %s.reference_wall_time = %.3f s\n", label, r.ref_wall_time_s);
    printf("bench_accuracy: %s.reference_steps = %ld\n", label, r.ref_steps);
    printf("bench_accuracy: %s.reference_energy_residual = %.3e J\n", label,
           r.ref.energy_residual_j);
    printf("bench_accuracy: %s.reference_dissipated = %.6g J\n", label, r.ref.dissipated_j);
    printf("bench_accuracy: %s.reference_switch = %.9g s\n", label, r.ref.switch_s);
    for (int i = 0; i < r.n_rows; i++) {
      const csub_accuracy_row *w = &r.rows[i];
      char key[96];
      if (strcmp(w->method, "ida") == 0)
        snprintf(key, sizeof key, "%s.ida_rtol_%.0e", label, w->rtol);
      else
        snprintf(key, sizeof key, "%s.genalpha_h_%.3g", label, w->step);
      if (w->failed) {
        printf("bench_accuracy: %s.failed = 1\n", key);
        continue;
      }
      printf("bench_accuracy: %s.err_tip = %.3e\n", key, w->err_tip);
      printf("bench_accuracy: %s.err_final = %.3e\n", key, w->err_final);
      printf("bench_accuracy: %s.wall_time = %.3f s\n", key, w->wall_time_s);
      printf("bench_accuracy: %s.steps = %ld\n", key, w->steps);
      printf("bench_accuracy: %s.residual_evals = %ld\n", key, w->residual_evals);
      printf("bench_accuracy: %s.jacobian_evals = %ld\n", key, w->jacobian_evals);
      printf("bench_accuracy: %s.energy_residual = %.3e J\n", key, w->energy_residual_j);
      printf("bench_accuracy: %s.dissipated = %.6g J\n", key, w->dissipated_j);
      printf("bench_accuracy: %s.switch = %.9g s\n", key, w->switch_s);
    }
  }
  csub_model_free(&m);
  return rc;
}

/* Comma-separated list into reals (r) or longs (l); returns the count (at most max). */
static int parse_list(const char *s, csub_real *r, long *l, int max)
{
  int n = 0;
  while (*s && n < max) {
    char *end;
    double v = strtod(s, &end);
    if (end == s) break;
    if (r) r[n] = v;
    if (l) l[n] = (long)v;
    n++;
    s = *end == ',' ? end + 1 : end;
  }
  return n;
}

int main(int argc, char **argv)
{
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  csub_context_set_verbosity(ctx, 1);
  int rc;
  if (argc >= 3) {
    const char *sets[64], *label = "model";
    int n = 0, ns = 100;
    long max_steps = 0;
    csub_real rtol[16];
    long ga[16];
    csub_accuracy_options o = {0};
    for (int i = 3; i + 1 < argc; i += 2) {
      const char *k = argv[i], *v = argv[i + 1];
      if (strcmp(k, "--set") == 0 && n < 64)
        sets[n++] = v;
      else if (strcmp(k, "--rtol") == 0)
        o.n_rtol = parse_list(v, rtol, NULL, 16), o.rtol = rtol;
      else if (strcmp(k, "--ga-steps") == 0)
        o.n_ga = parse_list(v, NULL, ga, 16), o.ga_steps = ga;
      else if (strcmp(k, "--ref-rtol") == 0)
        o.ref_rtol = atof(v);
      else if (strcmp(k, "--rho") == 0)
        o.rho_inf = atof(v);
      else if (strcmp(k, "--samples") == 0)
        ns = atoi(v);
      else if (strcmp(k, "--label") == 0)
        label = v;
      else if (strcmp(k, "--max-steps") == 0)
        max_steps = atol(v);
      else if (strcmp(k, "--ga-newton-rtol") == 0)
        o.ga_newton_rtol = atof(v);
      else if (strcmp(k, "--checkpoint") == 0)
        o.start_checkpoint = v;
      else if (strcmp(k, "--controller") == 0 &&
               (strcmp(v, "run") == 0 || strcmp(v, "undamped") == 0))
        o.controller = strcmp(v, "run") == 0 ? CSUB_ACCURACY_RUN : CSUB_ACCURACY_UNDAMPED;
      else {
        fprintf(stderr, "bench_accuracy: unknown option %s\n", k);
        csub_context_free(&ctx);
        return 2;
      }
    }
    rc = bench(ctx, label, argv[1], atof(argv[2]), ns, n, sets, &o, max_steps);
  } else {
    rc = bench(ctx, "spinup", "models/spinup-beam.yaml", 30.0, 300, 0, NULL, NULL, 0);
    /* the paper-like tube (20 x 40 half) takes minutes per 0.01 s with IDA in this
     * version: a coarse tube over the first 0.1 s shows the trend */
    const char *tube[] = {"n_circ=8", "n_axial=10"};
    if (rc == CSUB_OK) rc = bench(ctx, "tube8x10", "models/tube.yaml", 0.1, 50, 2, tube, NULL, 0);
  }
  if (rc) fprintf(stderr, "bench_accuracy: failed: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return rc ? 1 : 0;
}
