/* SPDX-License-Identifier: GPL-3.0-or-later */
/* corosub command line: argument parsing, help, dispatch to the verbs. */
#include <cblas.h> /* Debian's OpenBLAS cblas.h declares openblas_set_num_threads */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/version.h"

static const char *const common_options =
    "Options:\n"
    "  -o, --output DIR     write results into DIR (default <outputs.directory>-<verb>/,\n"
    "                       that is results/<model>-<verb>/ unless the model file sets\n"
    "                       outputs.directory); a DIR holding earlier results is refused\n"
    "  --force              replace the earlier results in DIR (only what corosub wrote\n"
    "                       there, listed in DIR/.corosub-manifest)\n"
    "  --set NAME=VALUE     override the model parameter NAME (repeatable)\n"
    "  --set SECTION.KEY=VALUE  set a key of the model file, e.g. solver.rtol=1e-8\n"
    "  --resume             continue an interrupted study (run, path, sweep) from its\n"
    "                       last checkpoint in DIR\n"
    "  -q, --quiet          no progress on stderr\n"
    "  -v, --verbose        more detail on stderr\n"
    "  -h, --help           this text\n"
    "\n"
    "Exit codes: 0 success, 1 solver failure (results so far are kept),\n"
    "            2 bad input, usage, or an unwritable output (nothing is run; the\n"
    "              path is named), 130 interrupted by Ctrl-C (a checkpoint is kept).\n";

static void print_usage(FILE *out)
{
  fprintf(out,
          "corosub %s - dynamics of light thin-walled structures in large rotations\n\n"
          "Usage: corosub VERB MODEL [options]\n"
          "       corosub VERB --help\n\n"
          "Verbs:\n",
          CSUB_VERSION_STRING);
  for (const cli_verb *v = cli_verbs; v->name; v++)
    fprintf(out, "  %-8s %s%s\n", v->name, v->summary,
            v->pending_issue ? " [not yet available]" : "");
  fprintf(out, "\n%s", common_options);
}

static const cli_verb *find_verb(const char *name)
{
  for (const cli_verb *v = cli_verbs; v->name; v++)
    if (strcmp(v->name, name) == 0) return v;
  return NULL;
}

static int usage_error(const char *fmt, const char *what)
{
  fprintf(stderr, "corosub: ");
  fprintf(stderr, fmt, what);
  fprintf(stderr, "\nTry 'corosub --help'.\n");
  return CSUB_EXIT_INPUT;
}

/* --checkpoint-every N (output rows) or Ns (seconds of wall time), for `run`: handed to
 * the verb as the override run.checkpoint_rows=N / run.checkpoint_wall=S (cli_args has
 * no field for it; verb_run.c takes the run.* overrides out before the model sees them). */
static int checkpoint_option(const cli_verb *verb, const char *v, cli_args *args)
{
  static char kv[2][80];
  static int used = 0;
  if (strcmp(verb->name, "run") != 0)
    return usage_error("--checkpoint-every applies to 'run' only (%s checkpoints on its own)",
                       verb->name);
  if (v == NULL)
    return usage_error("%s needs N (output rows) or Ns (seconds)", "--checkpoint-every");
  char *end = NULL;
  double x = strtod(v, &end);
  int secs = end != v && (strcmp(end, "s") == 0 || strcmp(end, "sec") == 0);
  if (end == v || !(secs || *end == '\0') || !(x > 0) || x > 1e12 ||
      (!secs && x != (double)(long)x))
    return usage_error("--checkpoint-every '%s': expected a positive whole number of output "
                       "rows (200) or seconds of wall time (30s)",
                       v);
  if (used >= 2 || args->n_sets >= CLI_MAX_SET)
    return usage_error("%s: given too often", "--checkpoint-every");
  if (secs)
    snprintf(kv[used], sizeof kv[used], "run.checkpoint_wall=%.17g", x);
  else
    snprintf(kv[used], sizeof kv[used], "run.checkpoint_rows=%ld", (long)x);
  args->sets[args->n_sets++] = kv[used++];
  return 0;
}

static void error_to_stderr(int status, const char *file, int line, const char *func,
                            const char *message, void *data)
{
  (void)file;
  (void)line;
  (void)func;
  (void)data;
  (void)status;
  fprintf(stderr, "corosub: error: %s\n", message);
}

int main(int argc, char **argv)
{
  if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    print_usage(stdout);
    return argc < 2 ? CSUB_EXIT_INPUT : CSUB_EXIT_OK;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("corosub %s\n", CSUB_VERSION_STRING);
    return CSUB_EXIT_OK;
  }
  const cli_verb *verb = find_verb(argv[1]);
  if (verb == NULL) return usage_error("unknown verb '%s'", argv[1]);
  /* One OpenBLAS thread for every verb unless the user sets OPENBLAS_NUM_THREADS: the
   * dense blocks (reduced models, MUMPS' fronts of the shell tangents, LAPACK on a few
   * hundred unknowns) are too small for a second BLAS thread, which then spins in
   * sched_yield. Measured: a reduced 0.02 s window 25x slower with threads on a loaded
   * machine (docs/dynamics.md §6); the 24x60@4 path 10.5 s CPU with one thread against
   * 13.0 s with two, the same path, and 27 % of the 48x240@4 path's CPU samples in the
   * idle thread's yields (docs/path-study.md, Speed). Verbs that fork (sweep) pass it on. */
  if (getenv("OPENBLAS_NUM_THREADS") == NULL) openblas_set_num_threads(1);

  cli_args args = {.verb = verb->name, .verbosity = 1};
  int available_query = 0;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      printf("Usage: corosub %s %s [options]\n\n%s\n%s%s", verb->name,
             strcmp(verb->name, "plot") == 0 ? "DIR" : "MODEL", verb->summary, verb->help,
             common_options);
      return CSUB_EXIT_OK;
    } else if (strcmp(a, "--available") == 0) {
      available_query = 1;
    } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
      if (++i >= argc) return usage_error("%s needs a directory", a);
      args.output_dir = argv[i];
    } else if (strcmp(a, "--set") == 0 || strncmp(a, "--set=", 6) == 0) {
      const char *kv = a[5] == '=' ? a + 6 : (++i < argc ? argv[i] : NULL);
      if (kv == NULL) return usage_error("%s needs NAME=VALUE", "--set");
      if (strchr(kv, '=') == NULL || kv[0] == '=')
        return usage_error("--set '%s': expected NAME=VALUE", kv);
      if (args.n_sets >= CLI_MAX_SET) return usage_error("%s: too many overrides", "--set");
      args.sets[args.n_sets++] = kv;
    } else if (strcmp(a, "--resume") == 0) {
      args.resume = 1;
    } else if (strcmp(a, "--force") == 0) {
      args.force = 1;
    } else if (strcmp(a, "--checkpoint-every") == 0 || strncmp(a, "--checkpoint-every=", 19) == 0) {
      const char *v = a[18] == '=' ? a + 19 : (++i < argc ? argv[i] : NULL);
      int rc = checkpoint_option(verb, v, &args);
      if (rc) return rc;
    } else if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
      args.verbosity = 0;
    } else if (strcmp(a, "-v") == 0 || strcmp(a, "--verbose") == 0) {
      args.verbosity = 2;
    } else if (a[0] == '-' && a[1] != '\0') {
      return usage_error("unknown option '%s'", a);
    } else if (args.model_path == NULL) {
      args.model_path = a;
    } else {
      return usage_error("unexpected argument '%s'", a);
    }
  }
  if (available_query) return verb->pending_issue ? CSUB_EXIT_INPUT : CSUB_EXIT_OK;
  if (verb->pending_issue) {
    fprintf(stderr, "corosub: '%s' is not available in this version (%s); nothing was run.\n",
            verb->name, verb->pending_issue);
    return CSUB_EXIT_INPUT;
  }
  int ranks = cli_mpi_launched_ranks();
  if (ranks > 1 && strcmp(verb->name, "path") != 0 && strcmp(verb->name, "sweep") != 0) {
    fprintf(stderr,
            "corosub: %s: started by mpirun with %d ranks, but only path and sweep "
            "run under mpirun (each rank would run the whole study into the same "
            "folder); run it without mpirun\n",
            verb->name, ranks);
    return CSUB_EXIT_INPUT;
  }
  if (args.model_path == NULL) return usage_error("'%s' needs a model file", verb->name);
  args.verb_resumes =
      !strcmp(verb->name, "run") || !strcmp(verb->name, "path") || !strcmp(verb->name, "sweep");
  if (args.resume && !args.verb_resumes)
    return usage_error("--resume: '%s' has no checkpoints (run, path and sweep have); add "
                       "--force to replace the results in its folder",
                       verb->name);
  if (args.resume && args.force)
    return usage_error("%s: --resume continues the results in the folder, --force replaces "
                       "them: give one",
                       verb->name);

  csub_context *ctx = NULL;
  if (csub_context_create(&ctx) != CSUB_OK) {
    fprintf(stderr, "corosub: out of memory\n");
    return CSUB_EXIT_SOLVER;
  }
  csub_context_set_verbosity(ctx, args.verbosity);
  csub_context_set_error_handler(ctx, error_to_stderr, NULL);
  int code = verb->run(ctx, &args);
  csub_context_free(&ctx);
  return code;
}

int cli_exit_code(int status)
{
  switch (status) {
  case CSUB_OK:
    return CSUB_EXIT_OK;
  case CSUB_EINPUT:
  case CSUB_EINVAL:
  case CSUB_ENOTFOUND:
  case CSUB_ERANGE:
  case CSUB_EUNAVAIL:
  case CSUB_EIO: /* an unwritable output path or a failed write, named in the message */
    return CSUB_EXIT_INPUT;
  default:
    return CSUB_EXIT_SOLVER;
  }
}
