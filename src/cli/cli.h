/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The corosub program: parsed arguments and the table of verbs. */
#ifndef CSUB_CLI_H
#define CSUB_CLI_H

#include "corosub/core.h"

/* Exit codes of the program (documented in --help). */
enum { CSUB_EXIT_OK = 0, CSUB_EXIT_SOLVER = 1, CSUB_EXIT_INPUT = 2 };

enum { CLI_MAX_SET = 256 };

typedef struct cli_args {
  const char *verb;
  const char *model_path;   /* MODEL (or DIR for plot) */
  const char *output_dir;   /* -o DIR, NULL = default results/<model>-<verb>/ */
  const char *sets[CLI_MAX_SET]; /* --set name=value, in order */
  int n_sets;
  int verbosity;            /* -q 0, default 1, -v 2 */
  int resume;               /* --resume */
} cli_args;

typedef struct cli_verb {
  const char *name;
  const char *summary;      /* one line for `corosub --help` */
  const char *help;         /* full text for `corosub VERB --help` */
  const char *pending_issue;/* non-NULL: not implemented in this version */
  int (*run)(csub_context *ctx, const cli_args *args);
} cli_verb;

extern const cli_verb cli_verbs[];

/** Map a library status to the program's exit code (input errors 2, solver failures 1). */
int cli_exit_code(int status);

int cli_verb_check(csub_context *ctx, const cli_args *args);
int cli_verb_modes(csub_context *ctx, const cli_args *args);
int cli_verb_buckle(csub_context *ctx, const cli_args *args);
int cli_verb_reduce(csub_context *ctx, const cli_args *args);
int cli_verb_path(csub_context *ctx, const cli_args *args);
int cli_verb_sweep(csub_context *ctx, const cli_args *args); /* verb_sweep.c */

#endif
