/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub reduce MODEL`: build (or reuse) the reduced substructure files. */
#include <stdio.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/study.h"

int cli_verb_reduce(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc == CSUB_OK) rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_FREE);
  if (rc == CSUB_OK) {
    /* -o DIR, else the model's basis cache (outputs.basis_cache) */
    snprintf(dir, sizeof dir, "%s",
             args->output_dir ? args->output_dir : model->outputs.basis_cache);
    rc = csub_mkdir_p(ctx, dir);
  }
  if (rc == CSUB_OK) {
    rc = csub_study_reduce_run(ctx, model, dir);
    if (rc == CSUB_OK)
      fprintf(stderr, "reduce: results = %s/\n", dir);
    else
      fprintf(stderr, "reduce: failed (%s)\n", csub_strerror(rc));
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
