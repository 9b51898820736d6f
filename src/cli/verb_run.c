/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The `run` verb: load the model, prepare the result folder, run the dynamics study. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

int cli_verb_run(csub_context *ctx, const cli_args *args);

/* Ctrl-C: the run writes a checkpoint at its next output row and stops (resume with
 * --resume); a second Ctrl-C kills as usual. */
static volatile sig_atomic_t interrupted = 0;
static void on_sigint(int sig)
{
  (void)sig;
  interrupted = 1;
  signal(SIGINT, SIG_DFL);
}

/* The run's own options, `--set run.NAME=VALUE` (also made by main.c from
 * --checkpoint-every): checkpoint_rows (a checkpoint every N output rows),
 * checkpoint_wall (every S seconds of wall time; 0: none), stop_on_instability (0/1: end
 * the run once the tangent has been unstable for instability_dwell seconds, as a sweep
 * point does), instability_dwell [s] (the tangent criterion's dwell), stability (the
 * criterion of `stable`: tangent, tip or energy), stability_bound (tip: fraction of the
 * tip distance; energy: J) and stop_time [s] (stop with a checkpoint at the first output
 * row at or after it, to be continued with --resume). They never reach the model. */
static int run_option(csub_run_options *ro, const char *kv)
{
  const char *eq = strchr(kv, '=');
  const char *v = eq + 1;
  if (strncmp(kv, "stability=", 10) == 0) {
    if (csub_run_stability_parse(v, &ro->stability) == CSUB_OK) return CSUB_OK;
    fprintf(stderr, "corosub: run.stability '%s': expected tangent, tip or energy\n", v);
    return CSUB_EINPUT;
  }
  if (strncmp(kv, "post_critical_error=", 20) == 0) {
    if (csub_run_error_norm_parse(v, &ro->post_critical_error) == CSUB_OK) return CSUB_OK;
    fprintf(stderr, "corosub: run.post_critical_error '%s': expected energy or coordinate\n", v);
    return CSUB_EINPUT;
  }
  char *end = NULL;
  double x = strtod(v, &end);
  int ok = end != v && *end == '\0' && x >= 0 && x <= 1e12;
  if (ok && strncmp(kv, "checkpoint_rows=", 16) == 0 && x == (double)(long)x) {
    ro->checkpoint_rows = (long)x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "checkpoint_wall=", 16) == 0) {
    ro->checkpoint_wall = x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "stop_time=", 10) == 0) {
    ro->stop_time = x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "stop_on_instability=", 20) == 0 && (x == 0 || x == 1)) {
    ro->stop_on_instability = (int)x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "instability_dwell=", 18) == 0) {
    ro->instability_dwell = x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "keep_error_test=", 16) == 0 && (x == 0 || x == 1)) {
    ro->keep_error_test = (int)x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "post_critical_damping=", 22) == 0) {
    ro->post_critical_damping = x;
    return CSUB_OK;
  }
  if (ok && strncmp(kv, "stability_bound=", 16) == 0) {
    ro->stability_bound = x;
    return CSUB_OK;
  }
  if (strncmp(kv, "checkpoint_rows=", 16) && strncmp(kv, "checkpoint_wall=", 16) &&
      strncmp(kv, "stop_on_instability=", 20) && strncmp(kv, "instability_dwell=", 18) &&
      strncmp(kv, "stability_bound=", 16) && strncmp(kv, "keep_error_test=", 16) &&
      strncmp(kv, "post_critical_damping=", 22) && strncmp(kv, "stop_time=", 10))
    fprintf(stderr,
            "corosub: unknown run option 'run.%.*s' (checkpoint_rows, "
            "checkpoint_wall, stop_on_instability, instability_dwell, stability, "
            "stability_bound, keep_error_test, post_critical_damping, post_critical_error, "
            "stop_time)\n",
            (int)(eq - kv), kv);
  else
    fprintf(stderr,
            "corosub: run.%.*s: bad value '%s' (checkpoint_rows: a whole number "
            "of output rows >= 0; checkpoint_wall, instability_dwell, stop_time: seconds >= 0; "
            "stop_on_instability, keep_error_test: 0 or 1; stability_bound, post_critical_damping "
            ">= 0)\n",
            (int)(eq - kv), kv, v);
  return CSUB_EINPUT;
}

int cli_verb_run(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  csub_run_options ro;
  csub_run_options_default(&ro);
  const char *sets[CLI_MAX_SET];
  int n_sets = 0;
  for (int i = 0; i < args->n_sets; i++) {
    if (strncmp(args->sets[i], "run.", 4) != 0)
      sets[n_sets++] = args->sets[i];
    else if (run_option(&ro, args->sets[i] + 4))
      return CSUB_EXIT_INPUT;
  }
  int rc = csub_model_load(ctx, args->model_path, n_sets, sets, &model);
  /* what the study would refuse, before the folder exists */
  if (rc == CSUB_OK && model->n_substructures > 0)
    rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_FREE);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
  }
  if (rc == CSUB_OK) {
    ro.resume = cli_resume_point(args, dir, "checkpoint.bin");
    if (ro.checkpoint_rows > 0 || ro.checkpoint_wall != 60)
      csub_log(ctx, 1, "run: checkpoint_rows = %ld, checkpoint_wall_s = %g", ro.checkpoint_rows,
               ro.checkpoint_wall);
    ro.interrupt = &interrupted;
    void (*prev)(int) = signal(SIGINT, on_sigint);
    rc = csub_study_run_ex(ctx, model, dir, &ro);
    signal(SIGINT, prev == SIG_ERR ? SIG_DFL : prev);
    cli_result_dir_close(ctx, dir);
    if (rc == CSUB_OK && interrupted) {
      /* stopped by Ctrl-C at a checkpoint: not a finished run */
      fprintf(stderr,
              "run: interrupted; results so far and the checkpoint are in %s/ "
              "(continue with --resume -o %s)\n",
              dir, dir);
      csub_model_free(&model);
      return CSUB_EXIT_INTERRUPTED;
    }
    if (rc == CSUB_OK)
      fprintf(stderr, "run: results = %s/\n", dir);
    else
      fprintf(stderr, "run: failed (%s); results written so far are in %s/\n", csub_strerror(rc),
              dir);
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
