/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MUMPS backend of csub_factor: multifrontal LDLᵀ with 1×1 and 2×2 pivots (SYM=2) for
 * symmetric-indefinite matrices, whose negative-pivot count INFOG(12) is the number of
 * negative eigenvalues (Sylvester), or LU (SYM=0). One analysis (JOB=1) per pattern, a
 * numeric factorization (JOB=2) per set of values, solves (JOB=3). */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <dmumps_c.h>

#include "la/factor_impl.h"

/* MUMPS documents its arrays 1-based (ICNTL(k) is icntl[k-1] in C). */
#define ICNTL(k) icntl[(k)-1]
#define CNTL(k) cntl[(k)-1]
#define INFOG(k) infog[(k)-1]
#define RINFOG(k) rinfog[(k)-1]
#define MUMPS_JOB_INIT -1
#define MUMPS_JOB_END -2
#define MUMPS_JOB_ANALYSE 1
#define MUMPS_JOB_FACTOR 2
#define MUMPS_JOB_SOLVE 3
#ifdef CSUB_HAVE_MPI_MUMPS
/* Parallel MUMPS (libmumps-dev, CSUB_MPI=ON) on the context's communicator
 * (csub_context_comm): MPI_COMM_SELF unless an SPMD verb set another (`mpirun corosub
 * path`, docs/la.md "MUMPS on MPI"). Every process of it then calls every JOB in the same
 * order; the matrix and the right-hand sides are read on the host (rank 0, ICNTL(18) = 0,
 * ICNTL(20) = 0), the solution is centralized there (ICNTL(21) = 0) and broadcast, and the
 * factorization's numbers are broadcast from the host, so every rank continues with the
 * same bits. */
#include <mpi.h>
#include <pthread.h>
#else
/* The Fortran MPI_COMM_WORLD (MUMPS' C examples). Safe under mpirun with the sequential
 * library: its MPI calls are Fortran stubs built into libdmumps_seq (Open MPI's libmpi
 * defines no Fortran symbols to shadow them), so each rank's MUMPS stays on its own;
 * measured with a 2-rank program factoring on rank 0 alone. */
#define MUMPS_USE_COMM_WORLD -987654
#endif
#define MUMPS_WORKSPACE_RETRIES 4 /* ICNTL(14) doubled at most this often (INFO -8, -9) */

typedef struct mumps_state {
  csub_context *ctx;
  DMUMPS_STRUC_C id;
  int initialized;             /* JOB=-1 done: JOB=-2 owed */
  int analysed;                /* JOB=1 done */
  csub_index n, nnz;           /* A's order and stored entries */
  csub_index *colptr, *rowind; /* the analysed pattern (to refuse another) */
  csub_index nz;               /* triplets handed to MUMPS */
  csub_index *pos;             /* [nz] position in A->values of triplet k */
  MUMPS_INT *irn, *jcn;        /* [nz] 1-based row and column */
  double *a;                   /* [nz] values, gathered from A at each factorization */
  long n_analyze, n_factor, n_solve;
  long first_null; /* 0-based unknown of the first null pivot of the last factor, or −1 */
#ifdef CSUB_HAVE_MPI_MUMPS
  MPI_Comm comm;
  int comm_size;
#endif
} mumps_state;

#ifdef CSUB_HAVE_MPI_MUMPS
static int mpi_init_rc = MPI_SUCCESS;
static void mpi_finalize_at_exit(void)
{
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}
/* Parallel MUMPS needs MPI even on MPI_COMM_SELF: a program that did not start it (a test,
 * `corosub path` without mpirun) gets it here, once, and finalized at exit. */
static void mpi_init_once(void)
{
  int on = 0, provided;
  MPI_Initialized(&on);
  if (on) return;
  mpi_init_rc = MPI_Init_thread(NULL, NULL, MPI_THREAD_MULTIPLE, &provided);
  if (mpi_init_rc == MPI_SUCCESS) atexit(mpi_finalize_at_exit);
}

/* The context's communicator into id.comm_fortran; CSUB_ESOLVER when MPI cannot be started
 * (or was finalized), CSUB_EINVAL for an invalid handle. */
static int mumps_comm(csub_context *ctx, mumps_state *s)
{
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, mpi_init_once);
  int fin = 0;
  MPI_Finalized(&fin);
  if (mpi_init_rc != MPI_SUCCESS || fin)
    return CSUB_ERROR(ctx, CSUB_ESOLVER, "factor: MUMPS on MPI: MPI %s",
                      fin ? "already finalized" : "could not be initialized");
  int f = csub_context_comm(ctx);
  s->comm = f == CSUB_COMM_SELF ? MPI_COMM_SELF : MPI_Comm_f2c((MPI_Fint)f);
  if (s->comm == MPI_COMM_NULL || MPI_Comm_size(s->comm, &s->comm_size) != MPI_SUCCESS)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "factor: MUMPS on MPI: invalid communicator %d", f);
  s->id.comm_fortran = (MUMPS_INT)MPI_Comm_c2f(s->comm);
  return CSUB_OK;
}

/* The host's numbers of the factorization to every rank (the determinant, the inertia, the
 * null pivots and the statistics), so that the ranks' decisions cannot differ. */
static void mumps_share_factor(mumps_state *s)
{
  if (s->comm_size < 2) return;
  double v[8] = {s->id.RINFOG(12), s->id.INFOG(34), s->id.INFOG(12), s->id.INFOG(28),
                 s->id.INFOG(13),  s->id.INFOG(29), s->id.INFOG(22), (double)s->first_null};
  MPI_Bcast(v, 8, MPI_DOUBLE, 0, s->comm);
  s->id.RINFOG(12) = v[0];
  s->id.INFOG(34) = (MUMPS_INT)v[1];
  s->id.INFOG(12) = (MUMPS_INT)v[2];
  s->id.INFOG(28) = (MUMPS_INT)v[3];
  s->id.INFOG(13) = (MUMPS_INT)v[4];
  s->id.INFOG(29) = (MUMPS_INT)v[5];
  s->id.INFOG(22) = (MUMPS_INT)v[6];
  s->first_null = (long)v[7];
}

/* The host's solution (centralized, ICNTL(21) = 0) to every rank, column by column so that
 * a count never exceeds an int. */
static int mumps_share_solution(mumps_state *s, csub_real *b, int nrhs)
{
  for (int k = 0; k < nrhs && s->comm_size > 1; ++k)
    if (MPI_Bcast(b + (size_t)k * (size_t)s->n, (int)s->n, MPI_DOUBLE, 0, s->comm) != MPI_SUCCESS)
      return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "mumps: broadcast of the solution failed");
  return CSUB_OK;
}
#endif

/* The meaning of MUMPS' error codes INFOG(1) < 0 (users' guide 5.5, section 8). */
static const char *mumps_error_text(int info1)
{
  switch (info1) {
  case -1:
    return "an error on another process";
  case -2:
    return "NNZ out of range";
  case -3:
    return "invalid JOB (e.g. factorization before analysis)";
  case -4:
    return "error in the permutation array";
  case -5:
  case -7:
  case -13:
    return "out of memory (allocation failed)";
  case -6:
    return "matrix structurally singular";
  case -8:
  case -9:
  case -14:
  case -15:
  case -11:
  case -12:
    return "internal workspace too small";
  case -10:
    return "matrix numerically singular";
  case -16:
    return "N out of range";
  case -17:
  case -20:
  case -21:
    return "invalid right-hand side or parallel setting";
  case -19:
    return "memory limit ICNTL(23) too small";
  default:
    return "see the MUMPS users' guide";
  }
}

/* CSUB_OK, or the error of INFOG(1) < 0 with its meaning. */
static int mumps_check(mumps_state *s, const char *what)
{
  int e = s->id.INFOG(1);
  if (e >= 0) return CSUB_OK;
  int code = (e == -5 || e == -7 || e == -13) ? CSUB_ENOMEM
             : (e == -6 || e == -10)          ? CSUB_ESINGULAR
                                              : CSUB_ESOLVER;
  return CSUB_ERROR(s->ctx, code, "mumps: %s failed: %s (INFOG(1) = %d, INFOG(2) = %d)", what,
                    mumps_error_text(e), e, (int)s->id.INFOG(2));
}

static int mumps_call(mumps_state *s, int job, const char *what)
{
  s->id.job = job;
  dmumps_c(&s->id);
  return mumps_check(s, what);
}

static void mumps_state_free(void *state)
{
  mumps_state *s = state;
  if (s == NULL) return;
  if (s->initialized) {
    s->id.job = MUMPS_JOB_END;
    dmumps_c(&s->id);
  }
  free(s->colptr);
  free(s->rowind);
  free(s->pos);
  free(s->irn);
  free(s->jcn);
  free(s->a);
  free(s);
}

/* 0-based CSC → MUMPS' 1-based coordinates, built once: the lower triangle for SYM=2
 * (MUMPS would add an entry and its transpose), every entry for SYM=0. */
static int mumps_triplets(mumps_state *s, const csub_sparse *A, int lower)
{
  csub_index nz = 0;
  for (csub_index j = 0; j < A->ncols; ++j)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q)
      if (!lower || A->rowind[q] >= j) nz++;
  s->nz = nz;
  size_t m = nz > 0 ? (size_t)nz : 1;
  s->pos = malloc(m * sizeof *s->pos);
  s->irn = malloc(m * sizeof *s->irn);
  s->jcn = malloc(m * sizeof *s->jcn);
  s->a = calloc(m, sizeof *s->a);
  s->colptr = malloc((size_t)(A->ncols + 1) * sizeof *s->colptr);
  s->rowind = malloc((A->nnz > 0 ? (size_t)A->nnz : 1) * sizeof *s->rowind);
  if (!s->pos || !s->irn || !s->jcn || !s->a || !s->colptr || !s->rowind) return CSUB_ENOMEM;
  memcpy(s->colptr, A->colptr, (size_t)(A->ncols + 1) * sizeof *s->colptr);
  if (A->nnz > 0) memcpy(s->rowind, A->rowind, (size_t)A->nnz * sizeof *s->rowind);
  csub_index k = 0;
  for (csub_index j = 0; j < A->ncols; ++j)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q) {
      if (lower && A->rowind[q] < j) continue;
      s->pos[k] = q;
      s->irn[k] = (MUMPS_INT)(A->rowind[q] + 1);
      s->jcn[k] = (MUMPS_INT)(j + 1);
      k++;
    }
  return CSUB_OK;
}

static int mumps_state_create(csub_context *ctx, const csub_sparse *A, const csub_factor_options *o,
                              void **state)
{
  int ordering;
  switch (o->ordering) {
  case CSUB_FACTOR_ORDERING_AUTO:
  case CSUB_FACTOR_ORDERING_AMD:
    ordering = 0;
    break;
  case CSUB_FACTOR_ORDERING_SCOTCH:
    ordering = 3;
    break;
  case CSUB_FACTOR_ORDERING_PORD:
    ordering = 4;
    break;
  default:
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL,
                      "factor: MUMPS has no ordering %d (AMD, SCOTCH or "
                      "PORD)",
                      (int)o->ordering);
  }
  if (A->nrows >= INT_MAX)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "factor: n = %lld too large for MUMPS' 32-bit indices",
                      (long long)A->nrows);
  mumps_state *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "factor: out of memory");
  s->ctx = ctx;
  s->n = A->nrows;
  s->nnz = A->nnz;
  int sym = o->kind == CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  int rc = mumps_triplets(s, A, sym);
  if (rc) {
    mumps_state_free(s);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "factor: out of memory (%lld entries)", (long long)A->nnz);
  }
  s->id.par = 1; /* the host works too (the only process in the sequential library) */
  s->id.sym = sym ? 2 : 0;
#ifdef CSUB_HAVE_MPI_MUMPS
  if ((rc = mumps_comm(ctx, s))) {
    mumps_state_free(s);
    return rc;
  }
#else
  s->id.comm_fortran = MUMPS_USE_COMM_WORLD;
#endif
  if ((rc = mumps_call(s, MUMPS_JOB_INIT, "initialization"))) {
    mumps_state_free(s);
    return rc;
  }
  s->initialized = 1;
  DMUMPS_STRUC_C *id = &s->id;
  id->ICNTL(1) = -1; /* no error, diagnostic, global or statistics output: */
  id->ICNTL(2) = -1; /* errors come back through INFOG and our messages */
  id->ICNTL(3) = -1;
  id->ICNTL(4) = 0;
  id->ICNTL(7) = ordering;
  /* Scaling computed at each factorization (row and column iterative) and 100 % extra
   * workspace: MUMPS' automatic choice (77, 20 %) gave the tube's static tangents ~45 000
   * delayed pivots and a 3× slower factorization (docs/la.md). */
  id->ICNTL(8) = 8;
  id->ICNTL(14) = 100;
  id->CNTL(1) = 0.01; /* relative pivot threshold (threshold partial pivoting) */
  id->ICNTL(24) = 1;  /* detect null pivots instead of failing with -10 */
  id->ICNTL(33) = 1;  /* the determinant, from the pivots */
#ifdef CSUB_HAVE_MPI_MUMPS
  id->ICNTL(5) = 0;  /* assembled matrix, */
  id->ICNTL(18) = 0; /* centralized on the host: every rank assembles it, the host reads it */
  id->ICNTL(20) = 0; /* dense right-hand sides on the host */
  id->ICNTL(21) = 0; /* the solution centralized on the host (then broadcast) */
  /* no ScaLAPACK on the root front, so that INFOG(12) counts the negative pivots of the
   * whole matrix (ScaLAPACK's factorization of the root does not report them) */
  id->ICNTL(13) = 1;
#endif
  id->n = (MUMPS_INT)s->n;
  id->nnz = (MUMPS_INT8)s->nz;
  id->irn = s->irn;
  id->jcn = s->jcn;
  id->a = s->a;
  *state = s;
  return CSUB_OK;
}

static int mumps_same_pattern(const mumps_state *s, const csub_sparse *A)
{
  if (A->nrows != s->n || A->ncols != s->n || A->nnz != s->nnz) return 0;
  return memcmp(A->colptr, s->colptr, (size_t)(s->n + 1) * sizeof *s->colptr) == 0 &&
         (s->nnz == 0 || memcmp(A->rowind, s->rowind, (size_t)s->nnz * sizeof *s->rowind) == 0);
}

static int mumps_state_factor(void *state, const csub_sparse *A)
{
  mumps_state *s = state;
  if (!mumps_same_pattern(s, A))
    return CSUB_ERROR(s->ctx, CSUB_EINPUT, "mumps: factor: pattern differs from the analysed one");
  for (csub_index k = 0; k < s->nz; ++k) s->a[k] = A->values[s->pos[k]];
  int rc;
  if (!s->analysed) { /* with the first values: the scaling and matching may use them */
    if ((rc = mumps_call(s, MUMPS_JOB_ANALYSE, "analysis"))) return rc;
    s->analysed = 1;
    s->n_analyze++;
  }
  s->n_factor++;
  s->id.job = MUMPS_JOB_FACTOR;
  dmumps_c(&s->id);
  for (int retry = 0;
       retry < MUMPS_WORKSPACE_RETRIES && (s->id.INFOG(1) == -8 || s->id.INFOG(1) == -9); ++retry) {
    s->id.ICNTL(14) *= 2; /* the pivoting needed more room than the analysis estimated */
    dmumps_c(&s->id);
  }
  if ((rc = mumps_check(s, "factorization"))) return rc; /* INFOG(1) is global */
  /* PIVNUL_LIST is on the host */
  s->first_null = s->id.INFOG(28) > 0 && s->id.pivnul_list ? (long)s->id.pivnul_list[0] - 1 : -1;
#ifdef CSUB_HAVE_MPI_MUMPS
  mumps_share_factor(s);
#endif
  if (s->id.INFOG(28) > 0)
    return CSUB_ERROR(s->ctx, CSUB_ESINGULAR,
                      "mumps: matrix singular: %d null pivot(s), the "
                      "first at unknown %ld (0-based)",
                      (int)s->id.INFOG(28), s->first_null);
  return CSUB_OK;
}

static int mumps_state_solve(void *state, csub_real *b, int nrhs)
{
  mumps_state *s = state;
  s->id.rhs = b;
  s->id.nrhs = nrhs;
  s->id.lrhs = (MUMPS_INT)s->n;
  s->n_solve++;
  int rc = mumps_call(s, MUMPS_JOB_SOLVE, "solve");
  s->id.rhs = NULL;
#ifdef CSUB_HAVE_MPI_MUMPS
  if (rc == CSUB_OK) rc = mumps_share_solution(s, b, nrhs);
#endif
  return rc;
}

/* det A = RINFOG(12) · 2^INFOG(34) (ICNTL(33) = 1), the scaling accounted for. */
static int mumps_state_det(const void *state, int *sign, double *log_abs_det)
{
  const mumps_state *s = state;
  double mant = s->id.RINFOG(12);
  *sign = mant < 0.0 ? -1 : 1;
  if (log_abs_det) *log_abs_det = log(fabs(mant)) + (double)s->id.INFOG(34) * log(2.0);
  return CSUB_OK;
}

static int mumps_state_inertia(const void *state, csub_index *n_neg, csub_index *n_zero,
                               csub_index *n_pos)
{
  const mumps_state *s = state;
  csub_index neg = s->id.INFOG(12), zero = s->id.INFOG(28);
  if (n_neg) *n_neg = neg;
  if (n_zero) *n_zero = zero;
  if (n_pos) *n_pos = s->n - neg - zero;
  return CSUB_OK;
}

static void mumps_state_stats(const void *state, csub_factor_stats *st)
{
  const mumps_state *s = state;
  st->n_analyze = s->n_analyze;
  st->n_factor = s->n_factor;
  st->n_fresh = s->n_factor; /* MUMPS pivots afresh at every factorization */
  st->n_solve = s->n_solve;
  if (s->n_factor == 0) return;
  int e29 = s->id.INFOG(29); /* negative: millions of entries */
  st->nnz_factors = e29 >= 0 ? (double)e29 : -1e6 * (double)e29;
  st->n_delayed = s->id.INFOG(13);
  st->n_null_pivots = s->id.INFOG(28);
  st->mem_mb = (double)s->id.INFOG(22);
}

const csub_factor_type csub_factor_mumps_type = {
    .name = "mumps",
    .create = mumps_state_create,
    .factor = mumps_state_factor,
    .solve = mumps_state_solve,
    .det = mumps_state_det,
    .inertia = mumps_state_inertia,
    .stats = mumps_state_stats,
    .free = mumps_state_free,
};
