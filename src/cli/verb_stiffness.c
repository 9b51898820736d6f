/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub stiffness MODEL`: linearized natural frequencies about rotating, path or maneuver states. */
#include <stdio.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

int cli_verb_stiffness(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  csub_study_stiffness_options o = {0};
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc == CSUB_OK) rc = csub_study_stiffness_options_from_model(ctx, model, &o);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
    if (rc == CSUB_OK) {
      rc = csub_study_stiffness(ctx, model, dir, &o);
      cli_result_dir_close(ctx, dir);
      if (rc == CSUB_OK)
        fprintf(stderr, "stiffness: results = %s/\n", dir);
      else
        fprintf(stderr, "stiffness: failed (%s); results written so far are in %s/\n",
                csub_strerror(rc), dir);
    }
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
