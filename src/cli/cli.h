/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The corosub program: parsed arguments and the table of verbs. */
#ifndef CSUB_CLI_H
#define CSUB_CLI_H

#include <stddef.h>

#include "corosub/core.h"
#include "corosub/model.h"

/* Exit codes of the program (documented in --help). */
enum { CSUB_EXIT_OK = 0, CSUB_EXIT_SOLVER = 1, CSUB_EXIT_INPUT = 2, CSUB_EXIT_INTERRUPTED = 130 };

enum { CLI_MAX_SET = 256 };

typedef struct cli_args {
  const char *verb;
  const char *model_path;        /* MODEL (or DIR for plot) */
  const char *output_dir;        /* -o DIR, NULL = default results/<model>-<verb>/ */
  const char *sets[CLI_MAX_SET]; /* --set name=value, in order */
  int n_sets;
  int verbosity;    /* -q 0, default 1, -v 2 */
  int resume;       /* --resume */
  int force;        /* --force: replace the earlier results in the folder */
  int verb_resumes; /* the verb has checkpoints (--resume is meaningful) */
} cli_args;

typedef struct cli_verb {
  const char *name;
  const char *summary;       /* one line for `corosub --help` */
  const char *help;          /* full text for `corosub VERB --help` */
  const char *pending_issue; /* non-NULL: not implemented in this version */
  int (*run)(csub_context *ctx, const cli_args *args);
} cli_verb;

extern const cli_verb cli_verbs[];

/** Map a library status to the program's exit code (input errors 2, solver failures 1). */
int cli_exit_code(int status);

/* Result folders (outdir.c). */

/** The verb's folder: -o DIR, else <outputs.directory>-<verb> (outputs.directory
 *  defaults to results/<model name>), without trailing slashes. */
void cli_result_dir_name(const cli_args *args, const csub_model *model, char *dir, size_t size);

/**
 * Prepare the verb's folder, once the input is known to be valid: create it, or refuse
 * (CSUB_EINPUT, naming the entries) one that holds earlier results unless --resume or
 * --force (which removes the entries the folder's manifest records as corosub's, never
 * the others), and record in DIR/.corosub-manifest the entries already there.
 * @return CSUB_OK, CSUB_EINPUT (refused), CSUB_EIO (naming the path), CSUB_ENOMEM.
 */
int cli_result_dir_open(csub_context *ctx, const cli_args *args, const char *dir);

/** --resume: 1 if DIR/file (the verb's checkpoint or journal) is there to continue
 *  from; 0 without --resume, and with a notice on stderr when it is missing (the study
 *  was stopped before its first checkpoint: it starts from the beginning). */
int cli_resume_point(const cli_args *args, const char *dir, const char *file);

/** Record the folder's entries as corosub's in its manifest (end of the verb, whatever
 *  its outcome). */
void cli_result_dir_close(csub_context *ctx, const char *dir);

/* MPI (mpi.c), for the verbs that run under mpirun: sweep, path. */

/** The number of ranks mpirun (or a PMI launcher) started, from the environment; 1
 *  when not launched by one. Needs no MPI. */
int cli_mpi_launched_ranks(void);
/** Start MPI when launched by mpirun (Open MPI's or a PMI launcher's environment); *size
 *  receives the number of ranks (1 without MPI). Returns this rank, or −1 when mpirun
 *  started several ranks of a program built without MPI. */
int cli_mpi_begin(int *started, int *size);
/** Rank 0's status for every rank (rc itself without MPI). */
int cli_mpi_share(int rc);
/** MPI_COMM_WORLD as a Fortran handle (csub_context_set_comm); CSUB_COMM_SELF without MPI. */
int cli_mpi_world(void);
/** Finalize MPI if cli_mpi_begin started it. */
void cli_mpi_end(int started);

int cli_verb_check(csub_context *ctx, const cli_args *args);
int cli_verb_modes(csub_context *ctx, const cli_args *args);
int cli_verb_buckle(csub_context *ctx, const cli_args *args);
int cli_verb_reduce(csub_context *ctx, const cli_args *args);
int cli_verb_path(csub_context *ctx, const cli_args *args);
int cli_verb_sweep(csub_context *ctx, const cli_args *args); /* verb_sweep.c */

#endif
