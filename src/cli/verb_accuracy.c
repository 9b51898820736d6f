/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub accuracy MODEL`: IDA over tolerances vs fixed-step generalized-α, work-precision table. */
#include <stdio.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

int cli_verb_accuracy(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  csub_accuracy_options o = {0}; /* every default (study.h); the start checkpoint from the
                                    model parameter accuracy_start_checkpoint, if declared */
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
  }
  if (rc == CSUB_OK) {
    rc = csub_study_accuracy(ctx, model, &o, dir, NULL);
    cli_result_dir_close(ctx, dir);
    if (rc == CSUB_OK) {
      /* csub_study_accuracy prints the work-precision rows on stderr as it goes */
      fprintf(stderr, "accuracy: results = %s/\n", dir);
    } else {
      fprintf(stderr, "accuracy: failed (%s); results written so far are in %s/\n",
              csub_strerror(rc), dir);
    }
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
