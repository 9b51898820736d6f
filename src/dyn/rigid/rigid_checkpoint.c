/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint/restart of the multibody integration: (t, y, y', chart bases, counters, caller values). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "dyn/ida_history.h"
#include "dyn/rigid/rigid_impl.h"
#include "corosub/output.h"

/* Layout (native doubles / int64, written and read on the same machine kind), format 2:
 * "CSUBRCK2", int64 ny, nb, n_extra, counters[8] (IDA's running totals: steps, residual
 * and Jacobian evaluations, Newton iterations and failures, error-test failures; then
 * re-basings and initial-projection iterations), double t, h_last, y[ny], y'[ny],
 * R_ref[9 nb] (the chart bases: θ in y is relative to them), extra[n_extra], IDA's step
 * history (dyn/ida_history.c: order, step sizes, divided differences), "CSUBEND\0".
 * With the history the resumed run takes the steps the uninterrupted one would have (as
 * src/dyn/checkpoint.c for the prescribed-frame systems); format 1 ("CSUBRCK1", still
 * read) has none, and IDAReInit restarts at order 1. A history is empty right after a
 * chart re-basing, where the uninterrupted run restarts IDA too. */
static const char MAGIC[8] = {'C', 'S', 'U', 'B', 'R', 'C', 'K', '2'};
static const char MAGIC1[8] = {'C', 'S', 'U', 'B', 'R', 'C', 'K', '1'};
static const char END[8] = {'C', 'S', 'U', 'B', 'E', 'N', 'D', 0};

int csub_rigid_checkpoint_write(csub_rigid *s, const char *path, const csub_real *extra,
                                int n_extra)
{
  if (s == NULL || path == NULL || n_extra < 0 || (n_extra > 0 && extra == NULL))
    return CSUB_EINVAL;
  if (!s->initialized) return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: checkpoint before init");
  csub_rigid_stats st;
  csub_rigid_get_stats(s, &st);
  int64_t hdr[3] = {s->ny, s->nb, n_extra};
  int64_t c[8] = {st.steps,        st.residual_evals,   st.jacobian_evals, st.newton_iters,
                  st.newton_fails, st.error_test_fails, s->rebases,        s->ic_iters};
  sunrealtype h = 0;
  IDAGetLastStep(s->ida, &h);
  csub_real th[2] = {s->t, h};
  csub_atomic_file af;
  int rc = csub_atomic_file_open(s->ctx, path, &af);
  if (rc) return rc;
  const size_t ny = (size_t)s->ny;
  int ok = fwrite(MAGIC, 1, 8, af.f) == 8 && fwrite(hdr, sizeof *hdr, 3, af.f) == 3 &&
           fwrite(c, sizeof *c, 8, af.f) == 8 && fwrite(th, sizeof *th, 2, af.f) == 2 &&
           fwrite(s->y, sizeof *s->y, ny, af.f) == ny &&
           fwrite(s->yp, sizeof *s->yp, ny, af.f) == ny;
  for (csub_index b = 0; ok && b < s->nb; b++)
    ok = fwrite(s->body[b].Rref, sizeof(csub_real), 9, af.f) == 9;
  ok = ok &&
       (n_extra == 0 || fwrite(extra, sizeof *extra, (size_t)n_extra, af.f) == (size_t)n_extra) &&
       csub_dyn_history_write(s->ida, s->ny, 0, af.f) == 0 && fwrite(END, 1, 8, af.f) == 8;
  if (!ok) {
    csub_atomic_file_abort(&af);
    return CSUB_ERROR(s->ctx, CSUB_EIO, "rigid: writing checkpoint %s failed", path);
  }
  return csub_atomic_file_commit(s->ctx, &af); /* temporary + rename: never half a file */
}

int csub_rigid_checkpoint_read(csub_rigid *s, const char *path, csub_real *extra, int max_extra,
                               int *n_extra)
{
  if (s == NULL || path == NULL || max_extra < 0 || (max_extra > 0 && extra == NULL))
    return CSUB_EINVAL;
  if (n_extra) *n_extra = 0;
  if (!s->initialized)
    return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: checkpoint read before csub_rigid_init");
  FILE *f = fopen(path, "rb");
  if (f == NULL) return CSUB_ERROR(s->ctx, CSUB_EIO, "rigid: cannot read checkpoint %s", path);
  char magic[8], end[8];
  int64_t hdr[3] = {0}, c[8];
  csub_real th[2];
  const size_t ny = (size_t)s->ny, nb = (size_t)s->nb;
  /* read everything into one scratch block first: the system is unchanged on failure */
  csub_real *buf = malloc((2 * ny + 9 * nb + (size_t)max_extra + 1) * sizeof *buf);
  if (buf == NULL) {
    fclose(f);
    return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: checkpoint buffer");
  }
  csub_real *y = buf, *yp = buf + ny, *Rr = buf + 2 * ny, *ex = Rr + 9 * nb;
  int rc = CSUB_OK, version = 0;
  csub_dyn_history *hist = NULL;
  if (fread(magic, 1, 8, f) == 8)
    version = memcmp(magic, MAGIC, 8) == 0 ? 2 : memcmp(magic, MAGIC1, 8) == 0 ? 1 : 0;
  if (version == 0 || fread(hdr, sizeof *hdr, 3, f) != 3) {
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: %s is not a multibody checkpoint", path);
  } else if (hdr[0] != s->ny || hdr[1] != s->nb || hdr[2] < 0 || hdr[2] > max_extra) {
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT,
                    "rigid: checkpoint %s holds %lld state values of %lld bodies (%lld extra), "
                    "the system %lld of %lld (another model?)",
                    path, (long long)hdr[0], (long long)hdr[1], (long long)hdr[2], (long long)s->ny,
                    (long long)s->nb);
  } else if (fread(c, sizeof *c, 8, f) != 8 || fread(th, sizeof *th, 2, f) != 2 ||
             fread(y, sizeof *y, ny, f) != ny || fread(yp, sizeof *yp, ny, f) != ny ||
             fread(Rr, sizeof *Rr, 9 * nb, f) != 9 * nb ||
             (hdr[2] > 0 && fread(ex, sizeof *ex, (size_t)hdr[2], f) != (size_t)hdr[2]) ||
             (version == 2 && csub_dyn_history_read(f, s->ny, &hist) != 0) ||
             fread(end, 1, 8, f) != 8 || memcmp(end, END, 8) != 0) {
    rc = CSUB_ERROR(s->ctx, CSUB_EINPUT, "rigid: checkpoint %s is truncated or damaged", path);
  }
  fclose(f);
  if (rc) {
    csub_dyn_history_free(&hist);
    free(buf);
    return rc;
  }
  /* counters: IDAReInit restarts IDA's own, so the saved totals become the base */
  memcpy(s->y, y, ny * sizeof *y);
  memcpy(s->yp, yp, ny * sizeof *yp);
  for (size_t b = 0; b < nb; b++) memcpy(s->body[b].Rref, Rr + 9 * b, 9 * sizeof *Rr);
  if (hdr[2] > 0) memcpy(extra, ex, (size_t)hdr[2] * sizeof *ex);
  free(buf);
  s->status = CSUB_OK;
  s->ida_message[0] = 0;
  int fl = IDAReInit(s->ida, th[0], s->ny_y, s->ny_yp);
  /* first step of order 1: a quarter of the last step keeps its local error in scale */
  if (fl == IDA_SUCCESS && th[1] > 0) fl = IDASetInitStep(s->ida, 0.25 * th[1]);
  if (fl != IDA_SUCCESS) {
    csub_dyn_history_free(&hist);
    return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "rigid: IDAReInit at the checkpoint, flag %d", fl);
  }
  int restored = hist ? csub_dyn_history_restore(s->ida, hist, s->y, s->yp, 0) : 0;
  csub_dyn_history_free(&hist);
  if (restored < 0)
    return CSUB_ERROR(s->ctx, CSUB_ESOLVER,
                      "rigid: checkpoint %s: IDA's step history could not be restored", path);
  if (restored == 0)
    csub_log(s->ctx, 2, "rigid: checkpoint %s: no IDA step history (format %d): order 1", path,
             version);
  s->t = th[0];
  for (int k = 0; k < 6; k++) s->acc[k] = (long)c[k];
  if (restored > 0) s->acc[0] -= 1; /* the restored history counts as IDA's one step */
  s->rebases = (long)c[6];
  s->ic_iters = (long)c[7];
  if (n_extra) *n_extra = (int)hdr[2];
  return CSUB_OK;
}
