/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub check`: validate a model and print its size. */
#include <stdio.h>

#include "cli/cli.h"

int cli_verb_check(csub_context *ctx, const cli_args *args)
{
  (void)ctx;
  fprintf(stderr, "corosub: check %s: the model parser is not built yet\n", args->model_path);
  return CSUB_EXIT_INPUT;
}
