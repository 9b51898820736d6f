/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The `run` verb: load the model, prepare the result folder, run the dynamics study. */
#include <signal.h>
#include <stdio.h>

#include <cblas.h> /* Debian's OpenBLAS cblas.h declares openblas_set_num_threads */

#include "cli/cli.h"
#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"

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

int cli_verb_run(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  /* The dynamics work on n ≈ 20 dense blocks (reduced) or one sparse KLU (full): OpenBLAS'
   * threads cost ×20 there on a loaded machine (docs/dynamics.md §6); the process is ours. */
  openblas_set_num_threads(1);
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc == CSUB_OK) {
    /* -o DIR, else the model's outputs.directory (default results/<model name>) */
    snprintf(dir, sizeof dir, "%s",
             args->output_dir ? args->output_dir
                              : (model->outputs.directory[0] ? model->outputs.directory
                                                              : "results/run"));
    rc = csub_mkdir_p(ctx, dir);
  }
  if (rc == CSUB_OK) {
    csub_run_options ro;
    csub_run_options_default(&ro);
    ro.resume = args->resume;
    ro.interrupt = &interrupted;
    void (*prev)(int) = signal(SIGINT, on_sigint);
    rc = csub_study_run_ex(ctx, model, dir, &ro);
    signal(SIGINT, prev == SIG_ERR ? SIG_DFL : prev);
    if (rc == CSUB_OK) fprintf(stderr, "run: results = %s/\n", dir);
    else fprintf(stderr, "run: failed (%s); results written so far are in %s/\n",
                 csub_strerror(rc), dir);
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
