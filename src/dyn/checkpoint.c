/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint/restart of the integration: (t, y, y', counters, caller values) in one file. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "dyn/dyn_impl.h"

/* Layout (native doubles / int64, written and read on the same machine kind):
 * "CSUBDCK1", int64 ny, int64 n_extra, int64 counters[8], double t, double h_last,
 * y[ny], y'[ny], extra[n_extra], "CSUBEND\0". IDA's history (order, older steps) is
 * not stored: IDAReInit restarts at order 1 with the last step size as the first, which
 * is why a resumed run agrees with an uninterrupted one to the tolerance, not bit for
 * bit. */
static const char MAGIC[8] = {'C', 'S', 'U', 'B', 'D', 'C', 'K', '1'};
static const char END[8] = {'C', 'S', 'U', 'B', 'E', 'N', 'D', 0};

static void counters_of(const csub_dyn *d, int64_t c[8])
{
  csub_dyn_stats s;
  csub_dyn_get_stats(d, &s);
  c[0] = s.steps;
  c[1] = s.residual_evals;
  c[2] = s.jacobian_evals;
  c[3] = s.linsolv_setups;
  c[4] = s.newton_iters;
  c[5] = s.newton_fails;
  c[6] = s.error_test_fails;
  c[7] = s.bad_states;
}

int csub_dyn_checkpoint_write(csub_dyn *d, const char *path, const csub_real *extra, int n_extra)
{
  if (d == NULL || path == NULL || n_extra < 0 || (n_extra > 0 && extra == NULL))
    return CSUB_EINVAL;
  if (!d->initialized) return CSUB_ERROR(d->ctx, CSUB_EINVAL, "dyn: checkpoint before init");
  size_t len = strlen(path) + 16;
  char *tmp = malloc(len);
  if (tmp == NULL) return CSUB_ENOMEM;
  snprintf(tmp, len, "%s.tmp", path);
  FILE *f = fopen(tmp, "wb");
  if (f == NULL) {
    free(tmp);
    return CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: cannot write checkpoint %s", path);
  }
  int64_t hdr[2] = {d->ny, n_extra}, c[8];
  counters_of(d, c);
  sunrealtype h = 0;
  IDAGetLastStep(d->ida, &h);
  csub_real hl = h;
  int ok = fwrite(MAGIC, 1, 8, f) == 8 && fwrite(hdr, sizeof *hdr, 2, f) == 2 &&
           fwrite(c, sizeof *c, 8, f) == 8 && fwrite(&d->t, sizeof d->t, 1, f) == 1 &&
           fwrite(&hl, sizeof hl, 1, f) == 1 &&
           fwrite(N_VGetArrayPointer(d->y), sizeof(csub_real), (size_t)d->ny, f) == (size_t)d->ny &&
           fwrite(N_VGetArrayPointer(d->yp), sizeof(csub_real), (size_t)d->ny, f) ==
               (size_t)d->ny &&
           (n_extra == 0 || fwrite(extra, sizeof *extra, (size_t)n_extra, f) == (size_t)n_extra) &&
           fwrite(END, 1, 8, f) == 8;
  ok = (fflush(f) == 0) && ok;
  ok = (fclose(f) == 0) && ok;
  if (ok) ok = rename(tmp, path) == 0; /* same folder: atomic */
  if (!ok) remove(tmp);
  free(tmp);
  return ok ? CSUB_OK : CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: writing checkpoint %s failed", path);
}

int csub_dyn_checkpoint_read(csub_dyn *d, const char *path, csub_real *extra, int max_extra,
                             int *n_extra)
{
  if (d == NULL || path == NULL || max_extra < 0) return CSUB_EINVAL;
  if (n_extra) *n_extra = 0;
  FILE *f = fopen(path, "rb");
  if (f == NULL) return CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: cannot read checkpoint %s", path);
  char magic[8], end[8];
  int64_t hdr[2], c[8];
  csub_real t = 0, hl = 0;
  csub_real *y = d->dq, *yp = d->F; /* workspaces of ny values */
  int rc = CSUB_OK;
  if (fread(magic, 1, 8, f) != 8 || memcmp(magic, MAGIC, 8) != 0 ||
      fread(hdr, sizeof *hdr, 2, f) != 2) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT, "dyn: %s is not a dyn checkpoint", path);
  } else if (hdr[0] != d->ny || hdr[1] < 0 || hdr[1] > max_extra) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT,
                    "dyn: checkpoint %s holds %lld state values (%lld extra), the system %lld",
                    path, (long long)hdr[0], (long long)hdr[1], (long long)d->ny);
  } else if (fread(c, sizeof *c, 8, f) != 8 || fread(&t, sizeof t, 1, f) != 1 ||
             fread(&hl, sizeof hl, 1, f) != 1 ||
             fread(y, sizeof *y, (size_t)d->ny, f) != (size_t)d->ny ||
             fread(yp, sizeof *yp, (size_t)d->ny, f) != (size_t)d->ny ||
             (hdr[1] > 0 && fread(extra, sizeof *extra, (size_t)hdr[1], f) != (size_t)hdr[1]) ||
             fread(end, 1, 8, f) != 8 || memcmp(end, END, 8) != 0) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT, "dyn: checkpoint %s is truncated or damaged", path);
  }
  fclose(f);
  if (rc) return rc;
  memcpy(N_VGetArrayPointer(d->y), y, (size_t)d->ny * sizeof *y);
  memcpy(N_VGetArrayPointer(d->yp), yp, (size_t)d->ny * sizeof *yp);
  d->ida_message[0] = 0;
  d->status = CSUB_OK;
  int fl = IDAReInit(d->ida, t, d->y, d->yp);
  /* first step of order 1: a quarter of the last step keeps its local error in scale */
  if (fl == IDA_SUCCESS && hl > 0) fl = IDASetInitStep(d->ida, 0.25 * hl);
  if (fl != IDA_SUCCESS) return CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDAReInit flag %d", fl);
  d->t = t;
  d->initialized = 1;
  long *base[8] = {&d->base.steps,          &d->base.residual_evals, &d->base.jacobian_evals,
                   &d->base.linsolv_setups, &d->base.newton_iters,   &d->base.newton_fails,
                   &d->base.error_test_fails, &d->base.bad_states};
  for (int k = 0; k < 8; k++) *base[k] = (long)c[k];
  d->bad_states = 0;
  if (n_extra) *n_extra = (int)hdr[1];
  return CSUB_OK;
}
