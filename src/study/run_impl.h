/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parts of `corosub run` (private to the study room): one state handed from the
 * set-up (run_setup.c) to the stepping loop (run_loop.c), the stability monitor
 * (stability.c), the checkpoint (run_checkpoint.c) and the output (run_output.c). */
#ifndef CSUB_STUDY_RUN_IMPL_H
#define CSUB_STUDY_RUN_IMPL_H
#include "corosub/dyn.h"
#include "corosub/output.h"
#include "corosub/reduce.h"
#include "study/stability.h"
#include "study/study_impl.h"

/* history.csv's fixed columns (run_output.c names them), then at most MAXETA η_i. */
enum { CSUB_RUN_NBASE = 18, CSUB_RUN_MAXETA = 64 };

/** What the run needs from the model: the drive joint, the frame, the tip output. */
typedef struct csub_run_model {
  const csub_model_joint *drive;
  const csub_model_motion *motion;
  int tip_node;    /**< model node of the tip output */
  int component;   /**< -1 magnitude, else 0..2 */
  csub_real share; /**< modelled fraction (symmetry) */
} csub_run_model;

/** The run's progress besides the IDA state and the monitor: what a checkpoint carries
 *  so that a resumed run continues as the uninterrupted one. */
typedef struct csub_run_progress {
  long k;               /**< last output row written (grid index) */
  csub_real t;          /**< its time [s] */
  csub_real tip_max;    /**< peak tip measure [m] */
  csub_real tip_mag;    /**< peak |tip displacement| [m] */
  csub_real torque_max; /**< peak |hub torque| [N m] */
  long n_vtu;           /**< VTU frames written */
  csub_real next_vtu;   /**< time of the next VTU frame [s] */
  csub_real setup_s;    /**< wall time of the set-up [s] */
  csub_real wall_s;     /**< wall time of the integration before this part [s] */
  int n_qs;             /**< quasi-static coordinates left (0 after the first crossing) */
  csub_real t_switch;   /**< time they turned dynamic, or a full model's post-critical
                             damping switched on (NaN: none) */
  long nu_last;         /**< unstable directions of the tangent at the last count (−1: none) */
  long nu_max;          /**< the largest count so far (−1: none) */
  int dsign;            /**< the det sign at the last tangent row */
} csub_run_progress;

/** One run from set-up to summary. Owns everything it points to except ctx, model, dir. */
typedef struct csub_run {
  csub_context *ctx;
  const csub_model *model;
  const char *dir;
  csub_run_options ro;
  csub_run_model rs;
  double wall0; /**< wall clock at the start of csub_study_run_result */
  /* the system (run_setup.c) */
  int reduced;          /**< 1: a reduced substructure */
  const char *red_name; /**< csub_reduction_name of the substructure's reduction */
  int cached;           /**< 1: the basis came from the cache */
  csub_study_fe *s;
  csub_reduced *red;
  csub_dyn *d;
  csub_dyn_frame_motion fm;
  csub_dyn_options o;
  /* a full model's post-critical damping (docs/dynamics.md §4h; run_setup.c, run_loop.c) */
  int post_full;                   /**< 1: β K_lin switched on at the first unstable count */
  csub_real beta_model;            /**< the model's own β [s] */
  csub_real beta_post, f_cut_full; /**< β after the switch [s], its cut-off [Hz] (NaN) */
  const char *post_error_norm;     /**< reduced: the error norm after the switch, NULL none */
  int nf;                          /**< frame coordinates of the reduced basis */
  int n_eta;                       /**< η columns: internal modes */
  int eta_coord[CSUB_RUN_MAXETA];  /**< dyn coordinate of each η column */
  char eta_names[CSUB_RUN_MAXETA][16];
  char eta_modes[CSUB_RUN_MAXETA][CSUB_MODE_LABEL_MAX]; /**< each η column's mode (plots) */
  const char *cols[CSUB_RUN_NBASE + CSUB_RUN_MAXETA];
  int ncol;
  /* the state the loop advances and a checkpoint carries */
  csub_run_progress p;
  csub_stability mon;            /**< the tangent criterion (stop_on_instability, verdict) */
  csub_stability_schedule sched; /**< when the tangent is evaluated (det sign, collapses) */
  csub_real strain_max;          /**< peak strain energy [J] (energy criterion) */
  csub_real t_over;              /**< first row over the tip/energy bound (NaN: none) */
  double setup_s;                /**< this invocation's set-up wall time [s] */
  char ckpt[4200];               /**< dir/checkpoint.bin */
  /* how the loop ended */
  csub_real t_end, t_reached;
  int event, stopped, stopped_unstable;
  double integration_s;
  /* output (run_output.c) */
  csub_table *table;
  csub_pvd *pvd;
  csub_real vtu_dt;
  csub_real *work6, *disp, *def, *zfull, *qf, *row;
} csub_run;

/** Switch a full model's post-critical damping on: β from the cut-off (run_setup.c). */
int csub_run_post_critical_on(csub_run *r);

/** Refuse what this run does not support; fill r->rs. (run_setup.c) */
int csub_run_check_model(csub_run *r);
/** The dyn system of the model: basis (cache), fe model, frame motion, options, the η
 *  columns, modal condensation and the post-critical step controller. (run_setup.c) */
int csub_run_setup(csub_run *r);

/** What a run's checkpoint carries besides the IDA state, as read or to be written. */
enum { CSUB_RUN_CHECKPOINT_VERSION = 4 };
typedef struct csub_run_checkpoint {
  /** layout: CSUB_RUN_CHECKPOINT_VERSION when written; read: 1 (progress only), 2 (and
   *  the tangent bookkeeping), 3 (and the verdict so far), 4 (the same as 3, versioned) */
  int version;
  csub_run_progress p;
  /** the monitor: crossings, λ_1, det sign, open interval, last row (version ≥ 2), the
   *  verdict's t_loss, longest, n_cross_total (≥ 3); its other fields are not stored */
  csub_stability mon;
  csub_real det_next;     /**< the schedule's next det-sign time (version ≥ 2) */
  long n_collapse_checks; /**< det signs at step collapses so far (version ≥ 2) */
} csub_run_checkpoint;

/** Write ck (version CSUB_RUN_CHECKPOINT_VERSION) with dyn's state into path
 *  (csub_dyn_checkpoint_write: atomic). (run_checkpoint.c) */
int csub_run_checkpoint_write(csub_dyn *d, const char *path, const csub_run_checkpoint *ck);
/** Read path into dyn's state and ck: the current version or one of the unversioned
 *  layouts 1-3 of earlier builds; an unknown version, or a file of another length, is
 *  refused with CSUB_EINPUT and a message naming the file (dyn's state is then set but
 *  the caller does not go on). Other codes as csub_dyn_checkpoint_read. */
int csub_run_checkpoint_read(csub_context *ctx, csub_dyn *d, const char *path,
                             csub_run_checkpoint *ck);
/** The checkpoint of a run's state now (progress, monitor, schedule). */
void csub_run_checkpoint_save(const csub_run *r, csub_run_checkpoint *ck);
/** Continue r from ck: what its version carries; the rest keeps r's fresh values (an
 *  older layout's det sign comes at the next row). */
void csub_run_checkpoint_apply(csub_run *r, const csub_run_checkpoint *ck);

/** history.csv's columns: the fixed ones (r->ncol = NBASE); set-up appends the η. */
void csub_run_output_columns(csub_run *r);
/** history.csv (on resume continuing the earlier rows up to the checkpoint), the VTU
 *  series and the workspaces of the output. (run_output.c) */
int csub_run_output_open(csub_run *r);
/** One VTU frame of state z (full unknowns) at hub angle psi and time t, added to run.pvd. */
int csub_run_output_vtu(csub_run *r, const csub_real *z, csub_real psi, csub_real t);
/** summary.json (also after a failure: rc and the context's message) and the last log
 *  lines; the verdict as the caller decided it. Returns rc or the write's status. */
int csub_run_output_summary(csub_run *r, int rc, int reached, int stable, csub_real t_inst);
/** Close what csub_run_output_open opened (the table kept complete only when ok). */
int csub_run_output_close(csub_run *r, int rc, int complete);

/** The stepping loop: output rows to t_end (or a stop), the monitor fed at every row,
 *  checkpoints when due. Sets r->t_reached, event, stopped, stopped_unstable,
 *  integration_s. (run_loop.c) */
int csub_run_loop(csub_run *r);

/** The tip measure of the criterion: the output's component, or the magnitude. */
csub_real csub_run_tip_measure(const csub_run_model *rs, const csub_real u[3]);
#endif
