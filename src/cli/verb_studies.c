/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verbs that load a model and run a study: check, modes, buckle. */
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

static int load_model(csub_context *ctx, const cli_args *args, csub_model **model)
{
  return csub_model_load(ctx, args->model_path, args->n_sets, args->sets, model);
}

int cli_verb_check(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  int rc = load_model(ctx, args, &model);
  if (rc == CSUB_OK) rc = csub_study_check(ctx, model, stdout);
  if (rc == CSUB_OK) printf("check: valid = true\n");
  csub_model_free(&model);
  return cli_exit_code(rc);
}

static int run_study(csub_context *ctx, const cli_args *args,
                     int (*study)(csub_context *, const csub_model *, const char *))
{
  csub_model *model = NULL;
  char dir[4096];
  int rc = load_model(ctx, args, &model);
  if (rc == CSUB_OK) rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_JOINTS_FIXED);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
    if (rc == CSUB_OK) {
      rc = study(ctx, model, dir);
      cli_result_dir_close(ctx, dir);
      if (rc == CSUB_OK) fprintf(stderr, "%s: results = %s/\n", args->verb, dir);
      else fprintf(stderr, "%s: failed (%s); results written so far are in %s/\n", args->verb,
                   csub_strerror(rc), dir);
    }
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}

int cli_verb_modes(csub_context *ctx, const cli_args *args) { return run_study(ctx, args, csub_study_modes); }
int cli_verb_buckle(csub_context *ctx, const cli_args *args) { return run_study(ctx, args, csub_study_buckle); }
