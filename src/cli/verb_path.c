/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path MODEL`: the static equilibrium path study and its printed summary. */
#include <stdio.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

/* The summary on stdout (only for a path that has points). */
static void print_summary(const csub_study_path_result *rp)
{
  const csub_study_path_result r = *rp;
  printf("path: unknowns = %lld\npath: points = %ld\npath: stop = %s\n"
         "path: max_load_N = %.6g\n",
         (long long)r.n_unknowns, r.n_points, r.stop, r.max_load);
  for (int i = 0; i < r.n_limit; i++)
    printf("path: limit_%s_N = %.6g, tip_m = %.6g\n", r.limit_is_max[i] ? "max" : "min",
           r.limit_load[i], r.limit_deflection[i]);
  for (int i = 0; i < r.n_bifurcation; i++)
    printf("path: bifurcation_N = %.6g, tip_m = %.6g\n", r.bifurcation_load[i],
           r.bifurcation_deflection[i]);
  printf("path: max_ovalization = %.4g, x_m = %.4g\n", r.max_ovalization, r.max_ovalization_x);
  int fbif = 0, fk = 0;
  if (csub_study_path_first_critical(&r, &fbif, &fk))
    printf("path: first_critical = %s, load_N = %.6g, tip_m = %.6g\n",
           fbif                 ? "bifurcation"
           : r.limit_is_max[fk] ? "limit_max"
                                : "limit_min",
           fbif ? r.bifurcation_load[fk] : r.limit_load[fk],
           fbif ? r.bifurcation_deflection[fk] : r.limit_deflection[fk]);
  /* the critical points as a table (CalculiX .dat style), in path order */
  printf("\n     C R I T I C A L   P O I N T S   O F   T H E   P A T H\n\n"
         "  %-14s %16s %16s %8s\n\n",
         "kind", "load_N", "tip_m", "step");
  const int nl = r.n_limit < 16 ? r.n_limit : 16, nb = r.n_bifurcation < 16 ? r.n_bifurcation : 16;
  for (int i = 0, j = 0; i < nl || j < nb;) {
    const int lim = j >= nb || (i < nl && r.limit_step[i] <= r.bifurcation_step[j]);
    if (lim) {
      printf("  %-14s %16.6g %16.6g %8ld\n", r.limit_is_max[i] ? "limit_max" : "limit_min",
             r.limit_load[i], r.limit_deflection[i], r.limit_step[i]);
      i++;
    } else {
      printf("  %-14s %16.6g %16.6g %8ld\n", "bifurcation", r.bifurcation_load[j],
             r.bifurcation_deflection[j], r.bifurcation_step[j]);
      j++;
    }
  }
  if (r.n_limit + r.n_bifurcation == 0) printf("  (none up to the end of the path)\n");
  printf("\n");
  printf("path: newton_iters = %ld\npath: time_s = %.2f\n", r.newton_iters, r.time_s);
}

/* Under mpirun (a CSUB_MPI build) every rank runs the same study, SPMD: each reads the
 * model, assembles the same matrices and runs the same corrector, and the MUMPS
 * factorizations are the collective calls (src/la/factor_mumps.c: the host's solution and
 * pivot counts broadcast, so every rank takes the same branches). Rank 0 writes the
 * folder, the logs and the summary; the others compute silently (docs/la.md "MUMPS on
 * MPI"). Returns CSUB_OK, or the exit status for a launch this build cannot serve. */
static int path_ranks(csub_context *ctx, const cli_args *args, int rank, int size)
{
  if (rank >= 0 && size < 2) return CSUB_OK;
#ifndef CSUB_HAVE_MPI_MUMPS
  fprintf(stderr, "corosub: path: started by mpirun with several ranks, but this corosub was "
                  "built with the sequential MUMPS; run it without mpirun, or rebuild with "
                  "-DCSUB_MPI=ON (libmumps-dev)\n");
  (void)ctx;
  (void)args;
  return CSUB_EXIT_INPUT;
#else
  if (args->resume) {
    if (rank == 0)
      fprintf(stderr, "corosub: path: --resume under mpirun is not supported (every rank "
                      "would restore the checkpoint rank 0 writes); resume without mpirun\n");
    return CSUB_EXIT_INPUT;
  }
  csub_context_set_comm(ctx, cli_mpi_world());
  if (rank > 0) { /* rank 0 reports and writes for all */
    csub_context_set_verbosity(ctx, 0);
    csub_context_set_error_handler(ctx, NULL, NULL);
    csub_context_set_output(ctx, 0);
  }
  return CSUB_OK;
#endif
}

int cli_verb_path(csub_context *ctx, const cli_args *args)
{
  int mpi_started, size, rank = cli_mpi_begin(&mpi_started, &size);
  int refused = path_ranks(ctx, args, rank, size);
  if (refused) {
    cli_mpi_end(mpi_started);
    return refused;
  }
  if (size > 1) csub_log(ctx, 1, "path: mpi_ranks = %d", size);
  csub_model *model = NULL;
  char dir[4096];
  csub_study_path_result r = {.stop = "none"};
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  /* everything the study would refuse (a load on a missing node set, ...) before the
   * folder exists */
  if (rc == CSUB_OK) rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_JOINTS_FIXED);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    /* the same verdict on every rank: none starts before rank 0 has the folder */
    rc = cli_mpi_share(rank == 0 ? cli_result_dir_open(ctx, args, dir) : CSUB_OK);
    if (rc == CSUB_OK) {
      csub_study_path_options o = {.resume = cli_resume_point(args, dir, "path.ckpt")};
      rc = csub_study_path(ctx, model, dir, &o, &r);
      if (rank == 0) {
        cli_result_dir_close(ctx, dir);
        if (rc == CSUB_OK || r.n_points > 0) print_summary(&r);
        if (rc == CSUB_OK)
          fprintf(stderr, "path: results = %s/\n", dir);
        else
          fprintf(stderr, "path: failed (%s); results written so far are in %s/\n",
                  csub_strerror(rc), dir);
      }
    }
  }
  csub_model_free(&model);
  cli_mpi_end(mpi_started);
  return cli_exit_code(rc);
}
