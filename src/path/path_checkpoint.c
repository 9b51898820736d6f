/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint of the last converged point: binary file written atomically, and resume. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "path/path_internal.h"

/* Layout (native byte order, this is a restart file, not an exchange format):
 * magic[8] "CSUBPTH1", int64 n, int64 step, int64 n_accepted, int64 ints[4] =
 * {branch, after_max, det_sign, control}, double reals[10] = {arc, ds, ds_last, psi,
 * lam_scale, max_load, max_load_arc, ds0, log_abs_det, reserved}, y[n+1], t[n+1],
 * fscale_base[n], int64 end marker = n. */
static const char MAGIC[8] = {'C', 'S', 'U', 'B', 'P', 'T', 'H', '1'};

int csub_path_checkpoint_write(const csub_path *P, const char *file)
{
  if (!P || !file) return CSUB_EINVAL;
  if (!P->started) return CSUB_ERROR(P->ctx, CSUB_EINVAL, "path: nothing to checkpoint");
  const size_t len = strlen(file);
  char *tmp = malloc(len + 5);
  if (!tmp) return CSUB_ENOMEM;
  memcpy(tmp, file, len);
  memcpy(tmp + len, ".tmp", 5);
  FILE *f = fopen(tmp, "wb");
  if (!f) {
    int e = errno;
    free(tmp);
    return CSUB_ERROR(P->ctx, CSUB_EIO, "path: cannot write checkpoint %s.tmp: %s", file,
                      strerror(e));
  }
  const int64_t head[3] = {(int64_t)P->n, (int64_t)P->step, (int64_t)P->n_accepted};
  const int64_t ints[4] = {P->branch, P->after_max, P->cur.det_sign, (int64_t)P->opt.control};
  const double reals[10] = {P->arc,
                            P->ds,
                            P->ds_last,
                            P->psi,
                            P->lam_scale,
                            P->res.max_load,
                            P->res.max_load_arc,
                            P->ds0,
                            P->cur.log_abs_det,
                            0};
  const size_t N = (size_t)P->N;
  int ok = fwrite(MAGIC, 1, 8, f) == 8 && fwrite(head, sizeof head, 1, f) == 1 &&
           fwrite(ints, sizeof ints, 1, f) == 1 && fwrite(reals, sizeof reals, 1, f) == 1 &&
           fwrite(P->cur.y, sizeof(double), N, f) == N &&
           fwrite(P->cur.t, sizeof(double), N, f) == N &&
           fwrite(P->fscale_base, sizeof(double), N - 1, f) == N - 1 &&
           fwrite(&head[0], sizeof head[0], 1, f) == 1;
  ok = (fclose(f) == 0) && ok;
  if (ok && rename(tmp, file) != 0) ok = 0;
  if (!ok) {
    remove(tmp);
    free(tmp);
    return CSUB_ERROR(P->ctx, CSUB_EIO, "path: writing checkpoint %s failed", file);
  }
  free(tmp);
  return CSUB_OK;
}

int csub_path_resume(csub_path *P, const char *file)
{
  if (!P || !file) return CSUB_EINVAL;
  FILE *f = fopen(file, "rb");
  if (!f)
    return CSUB_ERROR(P->ctx, CSUB_EIO, "path: cannot open checkpoint %s: %s", file,
                      strerror(errno));
  char magic[8];
  int64_t head[3], ints[4], end = -1;
  double reals[10];
  const size_t N = (size_t)P->N;
  int rc = CSUB_OK;
  /* read into the trial state first: the current state changes only on success */
  if (fread(magic, 1, 8, f) != 8 || memcmp(magic, MAGIC, 8) != 0 ||
      fread(head, sizeof head, 1, f) != 1) {
    rc = CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: %s is not a path checkpoint", file);
  } else if (head[0] != (int64_t)P->n) {
    rc = CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: checkpoint %s has n = %lld, problem has %lld", file,
                    (long long)head[0], (long long)P->n);
  } else if (fread(ints, sizeof ints, 1, f) != 1 || fread(reals, sizeof reals, 1, f) != 1 ||
             fread(P->trial.y, sizeof(double), N, f) != N ||
             fread(P->trial.t, sizeof(double), N, f) != N ||
             fread(P->vec3, sizeof(double), N - 1, f) != N - 1 ||
             fread(&end, sizeof end, 1, f) != 1 || end != head[0]) {
    rc = CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: checkpoint %s is truncated", file);
  }
  fclose(f);
  if (rc) return rc;
  if (ints[3] != (int64_t)P->opt.control)
    csub_log(P->ctx, 1, "path: checkpoint = control changed, step = restarts from step0");
  path_state_copy(P, &P->cur, &P->trial);
  memcpy(P->fscale_base, P->vec3, (N - 1) * sizeof(double));
  P->step = (long)head[1];
  P->n_accepted = 0; /* max_points counts the points of this run */
  P->branch = (int)ints[0];
  P->after_max = (int)ints[1];
  P->cur.det_sign = (int)ints[2];
  P->arc = reals[0];
  P->ds = ints[3] == (int64_t)P->opt.control ? reals[1] : 0;
  P->ds_last = reals[2];
  P->psi = reals[3];
  P->lam_scale = reals[4];
  P->cur.log_abs_det = reals[8];
  P->cur.iters = 0;
  memset(&P->res, 0, sizeof P->res);
  P->res.max_load = reals[5];
  P->res.max_load_arc = reals[6];
  P->started = 1;
  P->have_bif = 0;
  P->bif_count = 0;
  P->pending_switch = 0;
  P->user_stop = 0;
  path_step_bounds(P, reals[7]);
  /* stability of the restored point (K at z) for the delivered record */
  rc = P->modified ? path_hold_at(P, &P->cur) : path_eval_tangent(P, P->cur.y);
  if (rc) return CSUB_ERROR(P->ctx, rc, "path: tangent callback failed on resume");
  rc = path_stability(P, &P->cur);
  if (rc) return rc;
  /* delivered as a START point: with no points yet, its step number is kept */
  rc = path_deliver(P, &P->cur, CSUB_PATH_START, P->arc, 0);
  if (rc) return rc;
  /* path_deliver may have replaced max_load by this λ: restore the saved maximum */
  if (reals[5] > P->res.max_load) {
    P->res.max_load = reals[5];
    P->res.max_load_arc = reals[6];
  }
  return CSUB_OK;
}
