/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A multibody run's own values in its checkpoint (src/study/run_multibody.c); private. */
#ifndef CSUB_STUDY_RUN_MB_CHECKPOINT_H
#define CSUB_STUDY_RUN_MB_CHECKPOINT_H
#include "corosub/core.h"
#include "corosub/rigid.h"

enum { CSUB_MB_MAX_SUBS = 16 };

/** What a multibody run has done so far besides the integration state: the progress of
 *  the output rows and the values its summary reports. Plain data, versioned in the file
 *  (csub_mb_checkpoint_write). */
typedef struct csub_mb_progress {
  long k;                     /**< last output row written */
  csub_real t;                /**< its time [s] */
  csub_real tip_max;          /**< peak |tip displacement| [m] */
  csub_real energy_error_max; /**< peak |T + V − (T + V)(0)| [J] */
  csub_real frame_angle;      /**< unwrapped angle of the first revolute joint's body [rad] */
  long n_vtu;                 /**< VTU snapshots written */
  csub_real next_vtu;         /**< time of the next one [s] */
  csub_real wall;             /**< integration wall time of the earlier processes [s] */
  int ns;                     /**< flexible bodies (≤ CSUB_MB_MAX_SUBS) */
  csub_real angle[CSUB_MB_MAX_SUBS]; /**< unwrapped angle of each body's frame [rad] */
} csub_mb_progress;

/** csub_rigid_checkpoint_write with p as the caller values (the current version). */
int csub_mb_checkpoint_write(csub_rigid *sys, const char *path, const csub_mb_progress *p);

/** csub_rigid_checkpoint_read, the caller values into p (for a run of p->ns bodies, set by
 *  the caller); reads the current version and version 1 (no version mark: earlier
 *  builds). @return CSUB_OK; CSUB_EINPUT naming the file (another model's checkpoint, a
 *  version this build does not know); the codes of csub_rigid_checkpoint_read. */
int csub_mb_checkpoint_read(csub_context *ctx, csub_rigid *sys, const char *path,
                            csub_mb_progress *p);
#endif
