/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verbs that run under mpirun (sweep, path): MPI started when the program was
 * launched by mpirun, rank 0's status shared, MPI finalized. */
#include <stdlib.h>

#include "cli/cli.h"
#ifdef CSUB_HAVE_MPI
#include <mpi.h>
#endif

int cli_mpi_launched_ranks(void)
{
  const char *n = getenv("OMPI_COMM_WORLD_SIZE");
  if (!n) n = getenv("PMI_SIZE");
  return n && atoi(n) > 1 ? atoi(n) : 1;
}

int cli_mpi_begin(int *started, int *size)
{
  int rank = 0;
  *started = 0;
  *size = 1;
#ifdef CSUB_HAVE_MPI
  int on = 0;
  MPI_Initialized(&on);
  if (!on && (getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK"))) {
#ifdef CSUB_HAVE_MPI_MUMPS
    /* the parallel MUMPS may be called from the run's worker threads (distinct objects) */
    int provided;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_MULTIPLE, &provided) == MPI_SUCCESS) *started = 1;
#else
    if (MPI_Init(NULL, NULL) == MPI_SUCCESS) *started = 1;
#endif
    on = *started;
  }
  if (on) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
  }
#else
  /* launched by mpirun with several ranks, but no MPI here: the ranks would each run the
   * whole study into the same folder */
  if (cli_mpi_launched_ranks() > 1) return -1;
#endif
  return rank;
}

int cli_mpi_share(int rc)
{
#ifdef CSUB_HAVE_MPI
  int on = 0;
  MPI_Initialized(&on);
  if (on) MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return rc;
}

int cli_mpi_world(void)
{
#ifdef CSUB_HAVE_MPI
  return (int)MPI_Comm_c2f(MPI_COMM_WORLD);
#else
  return CSUB_COMM_SELF;
#endif
}

void cli_mpi_end(int started)
{
#ifdef CSUB_HAVE_MPI
  int done = 0;
  MPI_Finalized(&done);
  if (started && !done) MPI_Finalize();
#else
  (void)started;
#endif
}
