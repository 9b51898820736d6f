/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, the stepping loop: path.csv opened (on --resume the old rows moved
 * aside; the restored point copies those before it), the path started or resumed, the
 * smallest step set from the first, and the path run to its stop. */
#include <stdio.h>
#include <string.h>

#include "study/path_run.h"

int csub_study_path_open(ps_run *r)
{
  if (r->dir == NULL) return CSUB_OK;
  snprintf(r->file, sizeof r->file, "%s/path.csv", r->dir);
  if (r->opts->resume) {
    FILE *f = fopen(r->ckpt, "rb");
    if (f == NULL)
      return CSUB_ERROR(r->ctx, CSUB_EIO,
                        "%s: --resume: no checkpoint in this folder (run "
                        "without --resume first)",
                        r->ckpt);
    fclose(f);
    char partial[4300];
    snprintf(r->old, sizeof r->old, "%s/path.csv.resume", r->dir);
    snprintf(partial, sizeof partial, "%s.partial", r->file);
    if (rename(partial, r->old) == 0 || rename(r->file, r->old) == 0) r->resume_csv = r->old;
  }
  return csub_table_open(r->ctx, r->file, PS_N_COLS, csub_study_path_csv_cols, &r->table);
}

int csub_study_path_march(ps_run *r)
{
  memset(&r->pr, 0, sizeof r->pr);
  int rc = CSUB_OK;
  double t0 = csub_study_wall();
  if (r->dir && r->opts->resume) {
    rc = csub_path_resume(r->P, r->ckpt);
    if (rc == CSUB_OK)
      csub_log(r->ctx, 1, "path: resumed = %s, point = %ld, lambda = %.6g", r->ckpt, r->last_step,
               r->last_lambda);
  } else {
    rc = csub_path_start(r->P, r->z0, 0.0);
    /* solver.path.arc_min: no step below arc_min / arc_initial times the first step. The
     * path room measures steps in its own weighted arc length, known after the first step
     * (arc_initial · λ_ref as a load step); its ds_min is set from that step's length. */
    csub_path_stop st1 = CSUB_PATH_RUNNING;
    if (rc == CSUB_OK) rc = csub_path_step(r->P, &st1);
    if (rc == CSUB_OK && st1 == CSUB_PATH_RUNNING && r->first_ds > 0) {
      r->po.ds_min = r->arc_min / r->arc_initial * r->first_ds;
      rc = csub_path_set_options(r->P, &r->po);
    }
  }
  if (rc == CSUB_OK) rc = csub_path_run(r->P, &r->pr);
  csub_path_get_result(r->P, &r->pr);
  r->res->time_s = csub_study_wall() - t0;
  return rc;
}
