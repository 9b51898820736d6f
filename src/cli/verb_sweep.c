/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub sweep MODEL`: the sweep's own options, the result folder, the printed summary. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
/* One sweep option NAME=VALUE (NAME without its "sweep." prefix). The program's
 * argument parser (main.c) knows only the common options, so the sweep's options are
 * given as `--set sweep.NAME=VALUE`; they never reach the model. */
static int sweep_option(csub_sweep_options *o, double *dwell, const char *kv)
{
  const char *eq = strchr(kv, '=');
  char key[64];
  size_t len = (size_t)(eq - kv);
  if (len >= sizeof key) len = sizeof key - 1;
  memcpy(key, kv, len);
  key[len] = '\0';
  const char *v = eq + 1;
  char *end = NULL;
  if (strcmp(key, "param") == 0) {
    if (!*v || strlen(v) >= sizeof o->param) goto bad;
    snprintf(o->param, sizeof o->param, "%s", v);
    return CSUB_OK;
  }
  if (strcmp(key, "criterion") == 0)
    return csub_sweep_criterion_parse(v, &o->criterion)
               ? (fprintf(stderr,
                          "corosub: sweep.criterion '%s': expected tip, energy or tangent\n", v),
                  CSUB_EINPUT)
               : CSUB_OK;
  if (strcmp(key, "workers") == 0 || strcmp(key, "per_round") == 0) {
    long n = strtol(v, &end, 10);
    if (end == v || *end || n < 1 || n > 4096) goto bad;
    if (key[0] == 'w')
      o->workers = (int)n;
    else
      o->per_round = (int)n;
    return CSUB_OK;
  }
  double x = strtod(v, &end);
  if (end == v || *end) goto bad;
  if (strcmp(key, "lo") == 0)
    o->lo = x;
  else if (strcmp(key, "hi") == 0)
    o->hi = x;
  else if (strcmp(key, "tol") == 0)
    o->tol = x;
  else if (strcmp(key, "bound") == 0)
    o->bound = x;
  else if (strcmp(key, "dwell") == 0)
    *dwell = x; /* tangent: the bound field holds it */
  else {
    fprintf(stderr,
            "corosub: unknown sweep option 'sweep.%s' (param, lo, hi, tol, criterion, "
            "bound, dwell, workers, per_round)\n",
            key);
    return CSUB_EINPUT;
  }
  return CSUB_OK;
bad:
  fprintf(stderr, "corosub: sweep.%s: bad value '%s'\n", key, v);
  return CSUB_EINPUT;
}

int cli_verb_sweep(csub_context *ctx, const cli_args *args)
{
  csub_sweep_options o;
  memset(&o, 0, sizeof o);
  o.criterion = CSUB_SWEEP_TANGENT; /* the run's own verdict (docs/sweep.md) */
  o.bound = NAN;
  const char *sets[CLI_MAX_SET];
  int n_sets = 0, rc = CSUB_OK;
  double dwell = NAN;
  for (int i = 0; i < args->n_sets && rc == CSUB_OK; i++) {
    if (strncmp(args->sets[i], "sweep.", 6) == 0)
      rc = sweep_option(&o, &dwell, args->sets[i] + 6);
    else
      sets[n_sets++] = args->sets[i];
  }
  if (rc) return CSUB_EXIT_INPUT;
  /* csub_sweep_options has no dwell field: for the tangent criterion its bound is the
   * dwell time [s] (docs/sweep.md) */
  if (!isnan(dwell)) {
    if (o.criterion != CSUB_SWEEP_TANGENT) {
      fprintf(stderr, "corosub: sweep.dwell applies to sweep.criterion=tangent only\n");
      return CSUB_EXIT_INPUT;
    }
    o.bound = dwell;
  }
  if (isnan(o.bound)) /* not given: the tip criterion's 0.25, the run's default dwell */
    o.bound = o.criterion == CSUB_SWEEP_TANGENT ? CSUB_RUN_DWELL_DEFAULT : 0;
  if (o.lo == 0 && o.hi == 0) {
    o.lo = 1;
    o.hi = 1.5;
  }
  /* under mpirun the sweep distributes the points of each round over the ranks
   * (src/study/sweep.c) */
  int mpi_started, mpi_size, rank = cli_mpi_begin(&mpi_started, &mpi_size);
  if (rank < 0) {
    fprintf(stderr, "corosub: sweep: started by mpirun with several ranks, but this corosub "
                    "was built without MPI (CSUB_HAVE_MPI); run it without mpirun (local "
                    "workers: sweep.workers) or rebuild with Open MPI\n");
    return CSUB_EXIT_INPUT;
  }
  int level = csub_context_verbosity(ctx);
  if (rank > 0) csub_context_set_verbosity(ctx, 0); /* rank 0 reports for all */
  csub_model *model = NULL;
  char dir[4096];
  rc = csub_model_load(ctx, args->model_path, n_sets, sets, &model);
  if (rc == CSUB_OK) rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_JOINTS_FIXED);
  const csub_model_param *param = NULL;
  const char *pname = o.param[0] ? o.param : "accel_scale";
  if (rc == CSUB_OK && csub_model_parameter(model, pname, &param) != CSUB_OK) {
    char known[512] = "";
    for (int i = 0; i < model->n_parameters; i++) {
      size_t len = strlen(known);
      if (len + CSUB_MODEL_NAME_MAX + 4 > sizeof known) break;
      snprintf(known + len, sizeof known - len, "%s%s", i ? ", " : "", model->parameters[i].name);
    }
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "sweep.param: '%s' is not a parameter of %s (expected "
                    "one of its `parameters:`: %s)",
                    pname, args->model_path, known);
  } else if (rc == CSUB_OK && param->is_string) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "sweep.param: parameter '%s' of %s is a string (expected "
                    "a number to vary)",
                    pname, args->model_path);
  }
  if (rc == CSUB_OK && !(o.lo < o.hi && isfinite(o.lo) && isfinite(o.hi)))
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "sweep.lo = %g, sweep.hi = %g: expected lo < hi", o.lo, o.hi);
  if (rc == CSUB_OK && o.tol < 0)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "sweep.tol = %g: expected a width > 0", o.tol);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = rank == 0 ? cli_result_dir_open(ctx, args, dir) : CSUB_OK;
    /* the others must not start writing point folders into the result folder before
     * rank 0 has checked that it holds no earlier results (they raced it, and rank 0 then
     * refused its own folder while the others waited for it) */
    rc = cli_mpi_share(rc);
    o.resume = cli_resume_point(args, dir, "sweep.journal");
  }
  csub_model_free(&model);
  if (rc == CSUB_OK) {
    csub_sweep_result r;
    memset(&r, 0, sizeof r);
    rc = csub_study_sweep(ctx, args->model_path, n_sets, sets, &o, dir, &r);
    if (rank == 0) cli_result_dir_close(ctx, dir);
    if (rank > 0) {
      /* quiet: rank 0 prints the summary and writes the files */
    } else if (rc == CSUB_OK) {
      printf("sweep: parameter = %s\nsweep: criterion = %s\nsweep: stop = %s\n",
             o.param[0] ? o.param : "accel_scale", csub_sweep_criterion_name(o.criterion), r.stop);
      printf("sweep: critical_value = %.6g\nsweep: bracket_lo = %.6g\nsweep: bracket_hi = %.6g\n"
             "sweep: points = %d\nsweep: failed = %d\nsweep: wall_time_s = %.2f\n",
             r.critical_value, r.bracket_lo, r.bracket_hi, r.n_points, r.n_failed, r.wall_time_s);
      fprintf(stderr, "sweep: results = %s/\n", dir);
    } else if (cli_exit_code(rc) == CSUB_EXIT_INPUT) { /* e.g. a refused --resume */
      fprintf(stderr,
              "sweep: stopped by %s (see above); %s/ holds what was written before "
              "(a refused --resume changes nothing)\n",
              csub_strerror(rc), dir);
    } else {
      fprintf(stderr, "sweep: failed (%s); results written so far are in %s/\n", csub_strerror(rc),
              dir);
    }
  }
  csub_context_set_verbosity(ctx, level);
  cli_mpi_end(mpi_started);
  return cli_exit_code(rc);
}
