/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file study_run.h
 * @brief The `run` study: a model file's maneuver integrated in time (one substructure on the
 *        prescribed-frame system of dyn.h, or several as flexible bodies of rigid.h), its
 *        options, its verdict and its result files. Implemented in src/study/run*.c.
 */
#ifndef COROSUB_STUDY_RUN_H
#define COROSUB_STUDY_RUN_H

#include <signal.h>

#include "corosub/core.h"
#include "corosub/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * `corosub run`: dynamics of the model's maneuver from 0 to solver.t_end.
 * Supported in this version: one substructure, full or reduced (reduction: model1,
 * model2, custom: the basis comes from the cache of csub_study_reduce, built on the
 * fe model with every interface free, and the dynamics use csub_dyn_create_reduced),
 * whose frame is its first interface node, driven by one prescribed_rotation joint to
 * ground; no other joints. Equivalent to csub_study_run_ex with the default run
 * options (checkpoint every 60 s of wall time, no resume). Writes into dir (which
 * must exist):
 *  - history.csv (history.csv.partial while running or after a failure): time_s,
 *    tip_ux_m, tip_uy_m, tip_uz_m (tip displacement in the rotating frame relative
 *    to the undeformed rotating axis), hub_angle_rad, hub_rate_rad_per_s,
 *    hub_accel_rad_per_s2, hub_torque_Nm, kinetic_J, strain_J, work_external_J
 *    (whole structure: a half model by symmetry is doubled), step_s, order,
 *    newton_iters, tangent_lowest_eig_per_s2 (λ_1 of the reduced tangent, NaN for a
 *    full model), tangent_det_sign (±1: sign of det of the tangent relative to rest; full
 *    models: at most 200 evaluations per run, repeated in between), dissipated_J (Rayleigh
 *    damping, whole structure), tangent_unstable_count (negative eigenvalues of the
 *    tangent, csub_dyn_tangent_unstable, at the same rows; −1 not counted), and for a
 *    reduced model eta_1, eta_2, ... (participation
 *    factors of the internal modes, in the order of Ψ's internal columns, seed Fig. 9) —
 *    every outputs.history_interval (t_end/1000 if 0). Reduced models run in the modal
 *    coordinates of their pencil with the coordinates above solver.quasi_static_above_hz
 *    (0: 0.9 × the lowest fixed-interface natural frequency; < 0: none) quasi-static, and
 *    are refused (CSUB_EINPUT) when their linear pencil is indefinite (unstable at rest);
 *    Rayleigh damping from solver.damping (else the top-level damping key);
 *  - vtu/state_NNNNN.vtu and run.pvd every outputs.vtu_interval (none if 0); a
 *    reduced model is expanded to the full field (csub_reduced_expand);
 *  - checkpoint.bin (csub_dyn_checkpoint_write: state and the run's counters);
 *  - summary.json: tip_displacement_max_m (largest |component| of the first
 *    relative_displacement output, or the magnitude if it has no component),
 *    stable, t_end_reached, wall_time_s, setup_s, integration_wall_s, reduction,
 *    tangent_crossings (times [s] at which λ_1 of a reduced model's tangent changed
 *    sign, located by a root function; [] for full models), step statistics (steps,
 *    residual and Jacobian evaluations, KLU factorizations).
 * Stability criterion (documented in docs/dynamics.md): stable = the run reached
 * t_end and |u_tip| stayed below 0.25 × the distance from the frame origin to the
 * tip reference point (a root function stops the run at that bound).
 * Progress lines `run: t = ..., steps = ...` on stderr.
 * @return CSUB_OK (also for an unstable run stopped at the bound); CSUB_EUNAVAIL
 *         (a model this version cannot run: the message says which part);
 *         CSUB_ECONV / CSUB_ESOLVER (the integration failed: the message names the
 *         time, the step size and IDA's flag; history.csv.partial and summary.json
 *         with "error" are left); CSUB_EIO; CSUB_ENOMEM.
 */
CSUB_API int csub_study_run(csub_context *ctx, const struct csub_model *model, const char *dir);

/** Options of csub_study_run_ex (zero fields take the values in brackets). */
typedef struct csub_run_options {
  int resume;                       /**< 1: continue from dir/checkpoint.bin (IDAReInit at its
                                   state); history.csv continues the earlier rows (the
                                   earlier file is kept as history.resumed-from.csv) [0] */
  csub_real stop_time;              /**< > 0: stop at the first output time ≥ stop_time, with a
                                   checkpoint, history.csv.partial and summary.json
                                   "stopped_at_s" (an interruption; resume later) [0] */
  csub_real checkpoint_wall;        /**< wall-clock seconds between checkpoints; ≤ 0 none
                                   (csub_run_options_default: 60) */
  long checkpoint_rows;             /**< also a checkpoint every this many output rows [0: none] */
  volatile sig_atomic_t *interrupt; /**< if set (e.g. by a SIGINT handler): checkpoint and
                                   stop at the next output row, as stop_time [NULL] */
  csub_real dcj_lsetup;             /**< csub_dyn_options.dcj_lsetup for the run [IDA's 0.25] */
  int threads;                      /**< csub_dyn_options.threads for the run [2]; sweeps with
                                   several worker processes give each point 1, so that the
                                   points do not compete for the cores with their threads */
  /** 1: end the run once the tangent has been unstable for `instability_dwell` seconds
   *  (reduced: λ_1 < 0 at the output rows since the last located crossing; full: a
   *  negative eigenvalue counted at the sampled rows), at the first output row after that: the table is complete,
   *  summary.json says "stopped_unstable_at_s". What a threshold search needs: the
   *  verdict is decided and the post-buckling motion (µs steps) is not wanted [0] */
  int stop_on_instability;
  /** [s] ≥ 0: how long the tangent must stay unstable before the verdict is "unstable"
   *  (csub_run_options_default: CSUB_RUN_DWELL_DEFAULT; 0: the first unstable row) */
  csub_real instability_dwell;
  int stability; /**< csub_run_stability: the verdict's criterion [TANGENT] */
  /** 1: a reduced model's quasi-static coordinates, made dynamic at the first crossing,
   *  enter IDA's error test (every vibration resolved to rtol: a tight reference); 0: they
   *  stay out of it, the step controller of docs/dynamics.md §4h [0] */
  int keep_error_test;
  /** modal damping ratio of the quasi-static coordinates once they are dynamic (after the
   *  first crossing; docs/dynamics.md §4h): ζ = 1, critical, returns them to their
   *  quasi-static response fastest without ringing; 0 = none (csub_run_options_default: 1;
   *  not with keep_error_test) */
  csub_real post_critical_damping;
  /** TIP: fraction of the distance frame origin–tip (0 < bound ≤ 0.25) [0.25];
   *  ENERGY: strain energy [J], required */
  csub_real stability_bound;
  /** csub_run_error_norm: how IDA weighs the local error of a reduced model's dynamic
   *  modal coordinates once the quasi-static ones are dynamic (after the first crossing;
   *  docs/dynamics.md §4h) [ENERGY]; before the crossing, and with keep_error_test, every
   *  coordinate is weighed by itself (rtol |y_i| + atol) */
  int post_critical_error;
} csub_run_options;

/** The post-critical error norm of a reduced model (csub_run_options.post_critical_error). */
typedef enum csub_run_error_norm {
  /** the energy norm of the modal motion: tolerance rtol·V + atol_v on each velocity and
   *  (rtol·V + atol_v)/ω_i on each displacement, V² = Σ v_i² + ω_i² η_i² (unit modal
   *  masses), so a coordinate with a negligible share of the energy does not set the step */
  CSUB_RUN_ERROR_ENERGY = 0,
  /** each coordinate relative to itself, rtol |y_i| + atol_i (IDA's usual weights) */
  CSUB_RUN_ERROR_COORDINATE
} csub_run_error_norm;

/** "energy" / "coordinate" for a csub_run_error_norm value; NULL if out of range. */
CSUB_API const char *csub_run_error_norm_name(int norm);

/** The csub_run_error_norm named `name` into *out: CSUB_OK, or CSUB_EINPUT (unknown name). */
CSUB_API int csub_run_error_norm_parse(const char *name, int *out);

/** The criterion of a run's `stable` (summary.json, csub_run_result; docs/dynamics.md §4g). */
typedef enum csub_run_stability {
  /** stable unless the instantaneous state loses stability for longer than the dwell:
   *  λ_1 of the reduced tangent in the spinning frame below 0 (full models: a negative
   *  eigenvalue of the tangent, counted by the inertia of an LDLᵀ) for instability_dwell
   *  seconds */
  CSUB_RUN_STABILITY_TANGENT = 0,
  /** stable when t_end is reached and |tip displacement| < bound × distance origin–tip */
  CSUB_RUN_STABILITY_TIP,
  /** stable when t_end is reached and the strain energy stays below bound [J] */
  CSUB_RUN_STABILITY_ENERGY
} csub_run_stability;

/** Default dwell of the tangent criterion [s] (docs/dynamics.md §4g). */
#define CSUB_RUN_DWELL_DEFAULT 0.001

/** What a run found, returned to the caller (a sweep point judges by it). */
typedef struct csub_run_result {
  int stable;               /**< the verdict by the options' criterion */
  int stability;            /**< the criterion used (csub_run_stability) */
  int t_end_reached;        /**< 1: the run went to t_end */
  int failed;               /**< 1: the integration failed (message in the context) */
  int stopped_unstable;     /**< 1: stopped at the verdict (stop_on_instability) */
  csub_real t_reached_s;    /**< time of the last output row [s] */
  csub_real t_integrator_s; /**< the integrator's time at the end (a failure's time) [s] */
  /** tangent: start of the unstable interval that lasted the dwell (the located crossing)
   *  [s]; tip/energy: the first row over the bound; NaN when stable */
  csub_real t_instability_s;
  csub_real
      t_first_crossing_s; /**< first located zero of λ_1 (reduced) or det-sign flip [s]; NaN */
  csub_real tip_max_m;    /**< peak tip measure (the output's component) [m] */
  csub_real tip_magnitude_max_m; /**< peak |tip displacement| [m] */
  csub_real tip_bound_m;         /**< the TIP criterion's bound [m] */
  csub_real strain_max_J;        /**< peak strain energy of the whole structure [J] */
  csub_real unstable_longest_s;  /**< longest unstable interval of the tangent [s] */
  /** tangent criterion's indicator (< 1 stable, ≥ 1 unstable): reduced 1 − min λ_1 /
   *  |λ_1(0)|; full the longest unstable interval / dwell, or 1 + time past the verdict /
   *  t_end (what a threshold search interpolates) */
  csub_real indicator;
  long n_crossings; /**< located zeros of λ_1 (reduced models) */
  /** largest number of unstable directions of the tangent at the rows (negative
   *  eigenvalues, csub_dyn_tangent_unstable; −1: never counted) */
  long n_unstable_max;
  long steps; /**< integrator steps */
} csub_run_result;

/** Name of a csub_run_stability ("tangent", "tip", "energy"), NULL if unknown. */
CSUB_API const char *csub_run_stability_name(int stability);
/** Criterion by name; CSUB_OK or CSUB_EINPUT (unknown name, *out untouched). */
CSUB_API int csub_run_stability_parse(const char *name, int *out);

/** Default run options: no resume, no stop, a checkpoint every 60 s of wall time, the
 *  tangent criterion with the dwell CSUB_RUN_DWELL_DEFAULT. */
CSUB_API void csub_run_options_default(csub_run_options *opts);

/**
 * csub_study_run with options (checkpoint/restart, stop time, interrupt flag).
 * @return as csub_study_run; with resume also CSUB_EIO / CSUB_EINPUT (no or another
 *         model's checkpoint: the message names the file). A stopped run returns CSUB_OK.
 */
CSUB_API int csub_study_run_ex(csub_context *ctx, const struct csub_model *model, const char *dir,
                               const csub_run_options *opts);

/**
 * csub_study_run_ex that also returns what the run found (verdict, crossing time, peaks).
 * @param result filled also when the integration failed (failed = 1; then the return
 *        value is that failure's status); may be NULL
 * @return as csub_study_run_ex
 */
CSUB_API int csub_study_run_result(csub_context *ctx, const struct csub_model *model,
                                   const char *dir, const csub_run_options *opts,
                                   csub_run_result *result);

/* ------------------------------------------------- `corosub run` on multibody systems */
/** 1 if `corosub run` should use csub_study_run_multibody for this model: every
 *  substructure reduced (model1, model2, custom) with an interface, and no
 *  prescribed_rotation joint (those models run on the prescribed-frame system). */
CSUB_API int csub_study_run_multibody_applies(const struct csub_model *model);

/**
 * `corosub run` of a multibody model: each substructure a flexible body whose frame is
 * its first interface's node (basis from the reduce cache, csub_study_reduce), the
 * model's clamp/revolute/spherical joints (to ground or between nodes; a node shared by
 * several substructures clamps them), gravity, Rayleigh damping of the elastic coordinates
 * (solver.damping or the top-level damping key); 0 ≤ t ≤ solver.t_end. Writes into dir:
 * history.csv (time_s, tip_ux_m, tip_uy_m, tip_uz_m: the first relative_displacement
 * output node's displacement in its substructure's frame; frame_angle_rad: rotation of
 * the body of the first revolute joint about its axis; frame_x/y/z_m: that body's frame
 * origin; kinetic_J, potential_J (strain + gravity), strain_J, energy_error_J = T + V −
 * (T + V)(0); steps) every outputs.history_interval (t_end/1000 if 0), and summary.json
 * (tip_displacement_max_m, stable = t_end reached, wall_time_s, energy_error_max_J, step
 * statistics); every outputs.vtu_interval (none if 0) vtu/state_NNNNN.vtu and run.pvd
 * (several substructures: vtu/<name>_NNNNN.vtu, run_<name>.pvd): the deformed mesh in
 * inertial axes (displacement Y − X) with the field deformation_in_frame_m. After
 * `steps`, one column angle_<substructure>_rad per substructure: the unwrapped rotation of
 * its frame about the axis of the first revolute joint on it (else the first revolute
 * joint's axis, else z). Checkpoints as csub_study_run (every 60 s of wall time; see
 * csub_study_run_multibody_ex).
 * @return CSUB_OK; CSUB_EINPUT (a joint on an unattached node); the codes of
 *         csub_study_reduce, csub_study_fe_build, csub_rigid_init / advance, CSUB_EIO.
 */
CSUB_API int csub_study_run_multibody(csub_context *ctx, const struct csub_model *model,
                                      const char *dir);

/**
 * csub_study_run_multibody with the run options of csub_study_run_ex: resume from
 * dir/checkpoint.bin (csub_rigid_checkpoint_read after the same set-up; history.csv keeps
 * the earlier rows up to the checkpoint, the earlier file stays as
 * history.resumed-from.csv), stop_time / interrupt (checkpoint, history.csv.partial,
 * summary.json "stopped_at_s"), checkpoint_rows / checkpoint_wall. NULL = defaults.
 * @return as csub_study_run_multibody; with resume also CSUB_EIO / CSUB_EINPUT (no or
 *         another system's checkpoint). A stopped run returns CSUB_OK.
 */
CSUB_API int csub_study_run_multibody_ex(csub_context *ctx, const struct csub_model *model,
                                         const char *dir, const csub_run_options *opts);

#ifdef __cplusplus
}
#endif
#endif
