/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of the context (not installed). */
#ifndef CSUB_CORE_CONTEXT_IMPL_H
#define CSUB_CORE_CONTEXT_IMPL_H
#include "corosub/core.h"

struct csub_context {
  int status;         /* last error status, CSUB_OK if none */
  char message[1024]; /* last error message */
  csub_error_handler handler;
  void *handler_data;
  int verbosity;
  csub_log_handler log_handler; /* NULL: stderr */
  void *log_data;
  long log_pid;  /* process that installed log_handler */
  int comm;      /* Fortran MPI handle of the distributed backends, CSUB_COMM_SELF */
  int no_output; /* csub_context_set_output(ctx, 0): the writers write nothing */
};
#endif
