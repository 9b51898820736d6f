/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file core.h
 * @brief Basic types, status codes, the context object, error reporting and logs.
 *
 * Every public function of corosub returns an `int` status: CSUB_OK (0) on
 * success, a positive CSUB_E* code on failure. Callbacks handed to SUNDIALS
 * follow SUNDIALS' contract instead (0 ok, > 0 recoverable, < 0 fatal); the
 * wrappers translate at the boundary.
 */
#ifndef COROSUB_CORE_H
#define COROSUB_CORE_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(CSUB_BUILDING_LIBRARY)
#define CSUB_API __attribute__((visibility("default")))
#else
#define CSUB_API
#endif

/** The one real type (SI units throughout). */
typedef double csub_real;
/** The one index type; 64-bit to match SUNDIALS' sunindextype and klu_l_*. */
typedef int64_t csub_index;

/** Print format for reals in logs and tables (round-trip exact). */
#define CSUB_REAL_FMT "%.17g"

/* X-macro: status code, value, message. Keep values stable (they are API).
 * When to return which (a status reports a failure; it never steers a caller's normal
 * control flow — an expected outcome such as "the split does not suit this matrix" or
 * "key taken" is an out-parameter, and the success path returns CSUB_OK):
 *  CSUB_OK           the call did what it documents.
 *  CSUB_ENOMEM       an allocation failed; nothing half-built is left behind.
 *  CSUB_EINVAL       the caller broke the API contract (NULL, index out of range, call out
 *                    of order): a programming error, not bad user data.
 *  CSUB_EINPUT       user data is wrong (model file, mesh, option value): the message names
 *                    the file, line and field and what was expected.
 *  CSUB_EIO          a file could not be opened, read or written: the message names it.
 *  CSUB_ESINGULAR    a matrix that had to be factored is singular (or a pencil indefinite
 *                    where definiteness is required).
 *  CSUB_ECONV        an iteration (Newton, continuation, eigen-solver) did not converge
 *                    within its limits: the message says where (time, load, residual).
 *  CSUB_ESOLVER      a third-party solver (SUNDIALS, KLU, MUMPS, ARPACK, LAPACK) reported a
 *                    failure not covered above: the message gives its flag.
 *  CSUB_ERECOVERABLE only inside residual/Jacobian callbacks: the step should be cut and
 *                    retried (translated to SUNDIALS' > 0 at the boundary).
 *  CSUB_EUNAVAIL     a valid request this build or version cannot serve (a model feature
 *                    not implemented, a library not linked): the message says which part.
 *  CSUB_ERANGE       a numeric argument or result outside the representable or admissible
 *                    range (overflow, a parameter outside its documented interval).
 *  CSUB_ENOTFOUND    a named thing (node set, substructure, output, checkpoint entry) does
 *                    not exist.
 *  CSUB_EINTERNAL    an invariant of corosub itself failed: a bug to report. */
#define CSUB_STATUS_LIST(X)                                                                        \
  X(CSUB_OK, 0, "success")                                                                         \
  X(CSUB_ENOMEM, 1, "out of memory")                                                               \
  X(CSUB_EINVAL, 2, "invalid argument")                                                            \
  X(CSUB_EINPUT, 3, "invalid input")                                                               \
  X(CSUB_EIO, 4, "input/output error")                                                             \
  X(CSUB_ESINGULAR, 5, "singular matrix")                                                          \
  X(CSUB_ECONV, 6, "no convergence")                                                               \
  X(CSUB_ESOLVER, 7, "solver failure")                                                             \
  X(CSUB_ERECOVERABLE, 8, "recoverable failure (step should be cut)")                              \
  X(CSUB_EUNAVAIL, 9, "not available in this version")                                             \
  X(CSUB_ERANGE, 10, "value out of range")                                                         \
  X(CSUB_ENOTFOUND, 11, "not found")                                                               \
  X(CSUB_EINTERNAL, 12, "internal error")

enum csub_status {
#define CSUB_STATUS_ENUM(name, value, text) name = value,
  CSUB_STATUS_LIST(CSUB_STATUS_ENUM)
#undef CSUB_STATUS_ENUM
};

/** Message text of a status code (never NULL; unknown codes give "unknown status"). */
CSUB_API const char *csub_strerror(int status);

/** Opaque context: error handler, last error message, log verbosity. */
typedef struct csub_context csub_context;

/**
 * Error handler: called for every reported error with the status, the
 * location in corosub's source (file, line, function) and the message.
 */
typedef void (*csub_error_handler)(int status, const char *file, int line, const char *func,
                                   const char *message, void *user_data);

/** Create a context. Writes the new context to *ctx; returns CSUB_OK or CSUB_ENOMEM. */
CSUB_API int csub_context_create(csub_context **ctx);
/** Free a context and set *ctx to NULL; accepts NULL and *ctx == NULL. */
CSUB_API void csub_context_free(csub_context **ctx);
/** Install an error handler (NULL restores the default, which is silent). */
CSUB_API void csub_context_set_error_handler(csub_context *ctx, csub_error_handler handler,
                                             void *user_data);
/** Last error message recorded in ctx ("" if none). Valid until the next error. */
CSUB_API const char *csub_context_last_error(const csub_context *ctx);
/** Status of the last error recorded in ctx (CSUB_OK if none). */
CSUB_API int csub_context_last_status(const csub_context *ctx);
/** Clear the recorded error. */
CSUB_API void csub_context_clear_error(csub_context *ctx);
/** Log verbosity: 0 quiet, 1 progress (default), 2 debug. Logs go to stderr. */
CSUB_API void csub_context_set_verbosity(csub_context *ctx, int level);
CSUB_API int csub_context_verbosity(const csub_context *ctx);

/**
 * The MPI communicator the context's distributed backends run on (the MUMPS factorization
 * of csub_factor in a CSUB_MPI build), as a Fortran handle (MPI_Comm_c2f), so that this
 * header needs no mpi.h. CSUB_COMM_SELF (the default): every process factors alone, as
 * the sequential build does. Every process of a communicator other than self must then
 * make the same collective calls in the same order (docs/la.md "MUMPS on MPI").
 */
#define CSUB_COMM_SELF (-1)
CSUB_API void csub_context_set_comm(csub_context *ctx, int fortran_comm);
/** The communicator set by csub_context_set_comm (CSUB_COMM_SELF for NULL). */
CSUB_API int csub_context_comm(const csub_context *ctx);
/**
 * Files on (1, default) or off (0): with 0 every writer of the output room (atomic files,
 * tables, csub_mkdir_p) succeeds without touching the file system — the ranks other than
 * 0 of an SPMD run (`mpirun corosub path`), which compute what rank 0 writes.
 */
CSUB_API void csub_context_set_output(csub_context *ctx, int on);
/** 1 unless csub_context_set_output(ctx, 0) (1 for NULL). */
CSUB_API int csub_context_output(const csub_context *ctx);

/**
 * Record an error in ctx (ctx may be NULL: then it is only returned).
 * Returns `status`, so callers can write `return CSUB_ERROR(ctx, CSUB_EINPUT, "...")`.
 * The one place to put a breakpoint on.
 */
CSUB_API int csub_error_report(csub_context *ctx, int status, const char *file, int line,
                               const char *func, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

#define CSUB_ERROR(ctx, status, ...)                                                               \
  csub_error_report((ctx), (status), __FILE__, __LINE__, __func__, __VA_ARGS__)

/** Log a line on stderr (or to the log handler) if ctx's verbosity is at least `level`;
 *  format `label: key = value`. */
CSUB_API void csub_log(const csub_context *ctx, int level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/**
 * Log handler: receives each line csub_log would print (formatted, without the newline,
 * at most 1023 bytes) and its level, instead of stderr. A progress hook for scripting
 * front ends (the Python package, docs/python.md); it may be called from any thread that
 * logs. It is called only in the process that installed it: in a child made by fork()
 * (the sweep's worker processes) the lines go to stderr as without a handler.
 */
typedef void (*csub_log_handler)(int level, const char *line, void *user_data);
/** Install a log handler (NULL restores stderr). Verbosity still filters the lines. */
CSUB_API void csub_context_set_log_handler(csub_context *ctx, csub_log_handler handler,
                                           void *user_data);

/** Seconds on a monotonic clock (arbitrary origin: use differences), the one timer of
 *  the library for elapsed times (studies' wall_time_s, progress lines, timeouts). */
CSUB_API double csub_wall_seconds(void);

/** CPU seconds (user + system) of the whole process, all its threads (arbitrary origin:
 *  use differences): what benchmarks compare on a shared machine. */
CSUB_API double csub_cpu_seconds(void);

#ifdef __cplusplus
}
#endif
#endif
