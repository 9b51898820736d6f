/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file study.h
 * @brief The user-facing studies behind the program's verbs: a model file's
 *        substructure built into a finite-element model, and the `check`,
 *        `modes` and `buckle` studies with their result files.
 *
 * Result folders hold CSV tables (header row, units in the column names),
 * `summary.json` with the key scalar results, and VTU files for ParaView.
 */
#ifndef COROSUB_STUDY_H
#define COROSUB_STUDY_H

#include <stdio.h>

#include "corosub/core.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/model.h"
#include "corosub/study_reduce.h"
#include "corosub/study_run.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What the static/eigen studies do with the system's joints. */
typedef enum csub_study_support {
  /** Joints hold their nodes still: clamp and prescribed-rotation joints fix all
   *  6 dofs (the hub at rest), spherical joints the translations, revolute
   *  joints everything except the rotation about their (global-axis) axis. */
  CSUB_SUPPORT_JOINTS_FIXED = 0,
  /** No joints: the substructure floats freely (six rigid-body modes). */
  CSUB_SUPPORT_FREE
} csub_study_support;

/** A substructure of a model built as a full finite-element model. */
typedef struct csub_study_fe {
  const csub_model *model; /**< not owned */
  int substructure;        /**< index into model->substructures */
  csub_mesh *mesh;         /**< owned */
  csub_fe_model *fe;       /**< owned, finalized */
  csub_index *node_point;  /**< model node index -> fe point, -1 if not attached (owned) */
} csub_study_fe;

/**
 * Build substructure `isub` of `model`: generate or read its mesh, create the
 * finite-element model with its material and section, apply the boundary
 * conditions, the rigid interface cross-sections (each following its system
 * node), the joints (per `support`), the point masses on attached nodes, and
 * the items of load case `load_case` (NULL or "" for none), then finalize.
 * Semantic errors are reported against the model file (file:line:col).
 * @return CSUB_OK; CSUB_EINPUT (unknown node set, joint on an unattached node,
 *         a model this version cannot build: several substructures coupled by
 *         joints); the mesh and fe codes. On failure *out is NULL.
 */
CSUB_API int csub_study_fe_build(csub_context *ctx, const csub_model *model, int isub,
                                 const char *load_case, csub_study_support support,
                                 csub_study_fe **out);
/**
 * Check every load case of the model against built substructure s without adding it:
 * the node sets its set loads name exist in s's mesh (what csub_study_fe_build with
 * that load case would refuse). Nodal loads are checked by csub_study_validate_model.
 * @return CSUB_OK or CSUB_EINPUT (file:line:col of the load item).
 */
CSUB_API int csub_study_fe_check_loads(csub_context *ctx, csub_study_fe *s);
/** Free a built substructure (accepts NULL; clears the pointer). */
CSUB_API void csub_study_fe_free(csub_study_fe **sub);

/**
 * Validate a loaded model as the studies will use it: at least one
 * substructure, and every substructure builds (mesh, checks, constraints,
 * interfaces, joints per `support`), and every load case's items name node sets of
 * their substructure's mesh and nodes that an interface attaches. Verbs call it before they create their
 * output folder, so bad input writes nothing.
 * @return CSUB_OK, or the first error (CSUB_EINPUT with file:line:col).
 */
CSUB_API int csub_study_validate_model(csub_context *ctx, const csub_model *model,
                                       csub_study_support support);

/**
 * `corosub check`: build every substructure and print the model's size to `out`
 * (elements, nodes, unknowns by kind) as `check: key = value` lines.
 */
CSUB_API int csub_study_check(csub_context *ctx, const csub_model *model, FILE *out);

/**
 * `corosub modes`: lowest natural frequencies of each substructure with the
 * joints fixed (for the tube: the cantilever on the hub at rest). Writes
 * `modes.csv` (mode, frequency_hz, classification), `mode_<k>.vtu` for the
 * first modes (`mode_<substructure>_<k>.vtu` when the model has several full
 * substructures) and `summary.json` (`frequencies_hz`, ascending) into dir.
 */
CSUB_API int csub_study_modes(csub_context *ctx, const csub_model *model, const char *dir);

/**
 * `corosub buckle`: linear buckling load factors of the static load case
 * (`solver.path.load_case`, default "path") about the linear prestress state.
 * Writes `buckling.csv`, `buckle_<k>.vtu` and `summary.json` (`load_factors`).
 */
CSUB_API int csub_study_buckle(csub_context *ctx, const csub_model *model, const char *dir);

/* ------------------------------------------------------------------ path */

/** One converged path point as seen by the study (handed to point_cb). */
typedef struct csub_study_path_sample {
  long step;               /**< point index (0 = start) */
  const char *type;        /**< "start", "regular", "limit_max", "limit_min", "bifurcation" */
  csub_real lambda;        /**< load factor λ */
  csub_real load;          /**< λ times the reference load magnitude [N] */
  csub_real arc;           /**< arc length (the path room's weighted norm) */
  int newton_iters;        /**< corrector iterations of the step that reached the point */
  int det_sign;            /**< sign of det K (stress unknowns included) */
  int unstable_parity;     /**< parity (0/1) of the number of unstable directions */
  csub_index n_unstable;   /**< number of unstable directions, −1 if not counted */
  csub_real tip[6];        /**< ux uy uz [m], rx ry rz [rad] of the monitor point */
  csub_real deflection;    /**< tip displacement along the load [m] (positive with λ > 0) */
  csub_real ovalization;   /**< (D − 2R)/(2R) of the ring where |.| is largest (tube
                                meshes; D the diameter along the load direction); NaN if
                                the mesh is not a tube */
  csub_real ovalization_x; /**< x of that ring [m] (NaN if none) */
  const csub_real *z;      /**< [n] state (valid during the call) */
} csub_study_path_sample;

/** Options of csub_study_path (zero fields take the defaults in brackets). */
typedef struct csub_study_path_options {
  int resume;    /**< 1: continue from DIR/path.ckpt (the last converged point) */
  int vtu_every; /**< write a VTU state every this many points, besides the
                              limit and bifurcation points [10; < 0: none at all] */
  /** stop when λ falls below this fraction of the maximum after a limit maximum
   *  [0.5; < 0: never] */
  csub_real load_drop;
  int eigenvalue;  /**< 1: lowest eigenvalue of the tangent at each point (costly) [0] */
  long max_points; /**< overrides solver.path.max_points if > 0 */
  /** per-point callback for tests and benchmarks (NULL: none); a nonzero return stops
   *  the path (stop "user") */
  int (*point_cb)(void *user, const csub_study_path_sample *sample);
  void *point_user;
} csub_study_path_options;

/** Summary of a path study. Loads in N are λ times the reference load magnitude. */
typedef struct csub_study_path_result {
  csub_index n_unknowns;      /**< path unknowns: the length of z (of the CSUB_SUPPORT_JOINTS_FIXED
                                build) for a full model; for a reduced one the reduced
                                coordinates besides the frame (n − n_frame) */
  csub_real load_ref;         /**< reference load magnitude [N per unit λ] */
  csub_real lambda_ref;       /**< load-factor scale of the steps */
  long n_points;              /**< points written (start and located points included) */
  const char *stop;           /**< why the path ended (csub_path_stop_name) */
  csub_real max_load;         /**< largest load magnitude reached [N] */
  int n_limit, n_bifurcation; /**< critical points (the first 16 kept) */
  csub_real limit_load[16];   /**< [N] */
  csub_real limit_deflection[16];            /**< tip deflection along the load [m] */
  int limit_is_max[16];                      /**< 1 for a load maximum, 0 for a minimum */
  csub_real bifurcation_load[16];            /**< [N] */
  csub_real bifurcation_deflection[16];      /**< [m] */
  long limit_step[16], bifurcation_step[16]; /**< their points' steps (path order) */
  int have_c, have_d;                        /**< state C (first limit maximum) / D found */
  csub_real lambda_c, deflection_c, lambda_d, deflection_d; /**< their λ and tip deflection [m] */
  csub_real max_ovalization;   /**< ovalization of largest magnitude along the path (signed) */
  csub_real max_ovalization_x; /**< its ring's x [m] */
  long newton_iters;           /**< corrector iterations (all steps and locations) */
  long failed_steps;           /**< steps cut */
  csub_real time_s;            /**< wall time of the tracing [s] */
} csub_study_path_result;

/**
 * `corosub path`: trace R(z, λ) = f_int(z) − λ p = 0 of load case
 * solver.path.load_case on substructure 0 (joints fixed) from λ = 0 by
 * arc-length continuation (path.h), through the limit load and on, until the
 * load drops below opts->load_drop times its maximum, the tip deflection
 * reaches solver.path.max_deflection, the load reaches solver.path.max_load
 * [N] or max_points. The monitor ("tip") point is the first interface whose
 * system node is free, else the mesh node carrying the largest load; its
 * displacement component with the largest load is the deflection.
 * Steps: λ_ref = max_load / load_ref if max_load > 0, else the λ whose linear
 * tip deflection is max_deflection, else 1; first load step arc_initial·λ_ref,
 * largest |Δλ| arc_max·λ_ref.
 * Writes into dir: `path.csv` (one row per point; `path.csv.partial` on
 * failure), `state_<step>.vtu` (every vtu_every-th point and all critical
 * points, true displacements), `summary.json` (limit_points,
 * bifurcation_points, max_load, states C and D, statistics), `state_C.bin` and
 * `state_D.bin` (format at csub_study_path_state_read; C = first limit maximum,
 * D = post-limit state at reduction.d_factor × C's tip deflection, linear
 * interpolation between the two points around it), and the checkpoint
 * `path.ckpt` after every converged point. Progress on stderr
 * (`path: point = ..., lambda = ..., tip = ...`).
 * @param dir     existing output folder; NULL: trace in memory only (no files)
 * @param opts    may be NULL (defaults)
 * @param result  may be NULL
 * @return CSUB_OK; CSUB_EINPUT (no path load case, no free unknown); CSUB_ECONV
 *         (a step failed below the smallest step: the message gives the point, λ
 *         and the last corrector message; the files written so far stay);
 *         CSUB_EIO; build and path codes.
 */
CSUB_API int csub_study_path(csub_context *ctx, const csub_model *model, const char *dir,
                             const csub_study_path_options *opts, csub_study_path_result *result);

/**
 * States C and D of the lowest path of the model's path load case for the load
 * sign `sign` (+1 or −1; it replaces the load case's own sign), traced in
 * memory (no files) on substructure `isub` built with CSUB_SUPPORT_JOINTS_FIXED.
 * @param n       length of z_C, z_D: must equal result->n_unknowns, i.e.
 *                csub_fe_n_unknowns() of csub_study_fe_build(ctx, model, isub,
 *                solver.path.load_case, CSUB_SUPPORT_JOINTS_FIXED, ...)
 * @param z_C     [n] receives state C (the first limit maximum)
 * @param z_D     [n] receives state D (reduction.d_factor × C's deflection), or NULL
 * @param result  may be NULL; receives the path summary (lambda_c, deflection_c, ...)
 * @return CSUB_OK; CSUB_EINVAL (NULL, bad sign); CSUB_EINPUT (n mismatch: the
 *         message gives the expected n); CSUB_ECONV (the path ended before C or
 *         D: message says why); as csub_study_path. z_C, z_D unspecified on failure.
 */
CSUB_API int csub_study_path_states(csub_context *ctx, const csub_model *model, int isub, int sign,
                                    csub_index n, csub_real *z_C, csub_real *z_D,
                                    csub_study_path_result *result);

/**
 * Read a state file written by csub_study_path (`state_C.bin`, `state_D.bin`).
 * Format (native endianness, like the path checkpoint): 8 bytes "CSUBZST1";
 * int64 n; float64 λ; float64 load [N]; float64 tip deflection along the load
 * [m]; then n float64: the z-vector of the CSUB_SUPPORT_JOINTS_FIXED build of
 * the model's path load case (csub_fe_dof_index gives the meaning of each entry).
 * @param n       capacity of z (must equal the file's n)
 * @param z       [n] receives the state
 * @param lambda, load, deflection  may be NULL
 * @return CSUB_OK; CSUB_EIO (unreadable); CSUB_EINPUT (not a state file,
 *         truncated, other n); z unspecified on failure.
 */
CSUB_API int csub_study_path_state_read(csub_context *ctx, const char *file, csub_index n,
                                        csub_real *z, csub_real *lambda, csub_real *load,
                                        csub_real *deflection);

/**
 * The first critical point along the path (the smallest step among the limit and the
 * bifurcation points of a result): where the primary path first loses stability or
 * turns, the critical load a user is given (docs/path-study.md, "The first critical
 * point"). *is_bifurcation = 1 and *index into bifurcation_load, or 0 and an index into
 * limit_load.
 * @return 1 if there is one, 0 if the path has no critical point (or r is NULL).
 */
CSUB_API int csub_study_path_first_critical(const csub_study_path_result *r, int *is_bifurcation,
                                            int *index);

/* ------------------------------------------------------------- stiffness */

/** Which states a stiffness study linearizes about. */
typedef enum csub_study_stiffness_kind {
  CSUB_STIFFNESS_ROTATING = 0, /**< steady rotation at hub rates 0..rate_max */
  CSUB_STIFFNESS_PATH,         /**< the static equilibrium path of solver.path.load_case */
  CSUB_STIFFNESS_MANEUVER      /**< snapshots of the maneuver (frozen-time linearization) */
} csub_study_stiffness_kind;

/** Eigenproblem solved about each state. */
typedef enum csub_study_stiffness_method {
  /** GYROSCOPIC when the first-order state (2n + 1) has at most 700 entries, else
   *  SYMMETRIC. The static path always uses the symmetric tangent problem. */
  CSUB_STIFFNESS_AUTO = 0,
  /** The linearized DAE F_y x + s F_y' x = 0 (Coriolis/gyroscopic terms kept), dense
   *  QZ (LAPACK dggev); eigenvalues s = ±iω, a real s > 0 is a divergence. */
  CSUB_STIFFNESS_GYROSCOPIC,
  /** K_eff x = ω² M x with K_eff = K_t(q) + (centrifugal and Ω̇ terms), symmetrized, and
   *  Coriolis dropped; ARPACK shift-invert with KLU (any size). */
  CSUB_STIFFNESS_SYMMETRIC
} csub_study_stiffness_method;

/** One linearization, handed to point_cb. */
typedef struct csub_study_stiffness_sample {
  csub_study_stiffness_kind kind;
  long index;               /**< sample number (0 = first) */
  csub_real parameter;      /**< rotating: hub rate [rad/s]; path: load [N]; maneuver: time [s] */
  csub_real rate;           /**< hub rate of the state [rad/s] (0 on a static path) */
  int n;                    /**< frequencies in freq_hz */
  const csub_real *freq_hz; /**< [n] ascending; a negative value −σ/2π marks a divergence
                                  (real growth rate σ [1/s]: the state is unstable) */
  const char *const *label; /**< [n] "flapwise" (along the drive axis), "chordwise" (in the
                                  rotation plane, across the span), "axial", "torsion", or the
                                  tube class of csub_fe_mode_classify on static paths */
  const char *point_type;   /**< path: the point's type ("start", "regular", "limit_max",
                                  "limit_min", "bifurcation"); NULL for the other kinds */
  csub_real deflection;     /**< path: tip deflection along the load [m]; else 0 */
} csub_study_stiffness_sample;

/** Options of csub_study_stiffness (zero fields take the defaults in brackets). */
typedef struct csub_study_stiffness_options {
  csub_study_stiffness_kind kind;     /**< [CSUB_STIFFNESS_ROTATING] */
  csub_study_stiffness_method method; /**< [CSUB_STIFFNESS_AUTO] */
  int n_modes;                        /**< frequencies per state [6] */
  int n_points;                       /**< rotating: rates 0, rate_max/(n−1), ..., rate_max [11];
                             maneuver: snapshots at t_end k/(n−1) [21] */
  csub_real rate_max; /**< rotating: largest hub rate [rad/s]; 0: the largest |ψ'| of the
                             drive law sampled on [0, t_end] */
  int path_every;     /**< path: linearize at every k-th point (critical points always) [1] */
  /** per-sample callback (tests); nonzero return stops the study with CSUB_OK */
  int (*point_cb)(void *user, const csub_study_stiffness_sample *sample);
  void *point_user;
} csub_study_stiffness_options;

/**
 * Fill options from the model's optional parameters `stiffness_study` (string
 * rotating | path | maneuver), `stiffness_points`, `stiffness_modes`,
 * `stiffness_rate_max` [rad/s] and `stiffness_method` (auto | gyroscopic | symmetric);
 * absent parameters leave zero (the defaults).
 * @return CSUB_OK; CSUB_EINPUT (a value out of range or unknown; reported at the
 *         parameter's location).
 */
CSUB_API int csub_study_stiffness_options_from_model(csub_context *ctx, const csub_model *model,
                                                     csub_study_stiffness_options *opts);

/**
 * `corosub stiffness`: linearized natural frequencies of substructure 0 about a
 * family of states (docs/stiffness.md):
 *  - ROTATING: the relative equilibrium at constant hub rate Ω (csub_dyn_steady_state:
 *    centrifugal stretching; the mixed beam/shell axial force gives the geometric
 *    stiffening, the frame's −Ω² terms the softening), for the drive joint's axis;
 *  - PATH: the states of csub_study_path (joints fixed), K_t(z) x = ω² M x: the lowest
 *    ω² falls to zero at limit and bifurcation points and is negative beyond;
 *  - MANEUVER: the states of the run (IDA, as csub_study_run) at snapshot times,
 *    frozen-time linearization of F(t, y, y') (frequencies of the instantaneous state).
 * Writes into dir: `stiffness_<kind>.csv` (parameter columns, then f01_hz, class01, ...,
 * then flapwise1_hz and chordwise1_hz: the lowest of each class, NaN if none) and
 * `summary.json` (study, method, parameter name, lowest frequency per sample, wall time).
 * @param dir   existing folder, or NULL (no files; point_cb only)
 * @param opts  may be NULL (defaults)
 * @return CSUB_OK; CSUB_EUNAVAIL (ROTATING/MANEUVER without one prescribed_rotation joint
 *         on the first interface's node, or a reduced substructure); CSUB_EINPUT;
 *         CSUB_ECONV (steady state, path or integration failed: message names the
 *         sample; files so far stay); CSUB_ESOLVER (eigen solver); CSUB_EIO; CSUB_ENOMEM.
 */
CSUB_API int csub_study_stiffness(csub_context *ctx, const csub_model *model, const char *dir,
                                  const csub_study_stiffness_options *opts);

/* ------------------------------------------------------------------ sweep
 * Instability-threshold search (`corosub sweep`, docs/sweep.md). */

/** The instability criterion of a sweep point. */
typedef enum csub_sweep_criterion {
  /** |u_tip| (the first relative_displacement output, its component if it names one)
   *  reaches bound × the distance frame origin–tip reference point (bound ≤ 0.25, the
   *  run's own stop; default 0.25) */
  CSUB_SWEEP_TIP = 0,
  /** the strain energy of the whole structure exceeds bound [J] (bound required) */
  CSUB_SWEEP_ENERGY,
  /** the instantaneous state loses stability for longer than a dwell time [s]: from the
   *  run's own tangent information (reduced: λ_1 of the reduced tangent, an IDA root
   *  function; full: the det sign of the tangent at sampled output rows), or, for a full
   *  model that declares `stiffness_points`, the `maneuver` stiffness study's frozen-time
   *  linearization. csub_sweep_options has no dwell field: for this criterion its
   *  `bound` is the dwell (`--set sweep.dwell=S`; default 0: the first crossing). The
   *  point's run ends once the verdict is decided (csub_run_options.stop_on_instability).
   *  Unstable also when the run fails after the criterion was met (docs/sweep.md) */
  CSUB_SWEEP_TANGENT
} csub_sweep_criterion;

/** Verdict of one sweep point. A numerical failure is never an instability. */
typedef enum csub_sweep_verdict {
  CSUB_SWEEP_STABLE = 0,
  CSUB_SWEEP_UNSTABLE,
  CSUB_SWEEP_FAILED /**< the run did not converge (IDA failure): no verdict on stability */
} csub_sweep_verdict;

/** Criterion name ("tip", "energy", "tangent") or NULL for an unknown value. */
CSUB_API const char *csub_sweep_criterion_name(int criterion);
/** Criterion by name; CSUB_OK or CSUB_EINPUT (unknown name, *out untouched). */
CSUB_API int csub_sweep_criterion_parse(const char *name, int *out);
/** "stable", "unstable", "failed". */
CSUB_API const char *csub_sweep_verdict_name(int verdict);

/** The outcome of one point (one dynamics run). */
typedef struct csub_sweep_point {
  csub_real value; /**< parameter value */
  int verdict;     /**< csub_sweep_verdict */
  /** instability indicator (< 1 stable, ≥ 1 unstable; NaN if failed): for model runs
   *  the peak measure / bound, plus (t_end − t_stop) / t_end when the run stopped at its
   *  own tip bound before t_end (its peak is capped there) */
  csub_real indicator;
  csub_real tip_max_m;       /**< peak |tip displacement| (as the criterion measures it) [m] */
  csub_real t_instability_s; /**< time the criterion was first met [s]; NaN if never */
  csub_real wall_time_s;     /**< wall time of the run [s] */
  long steps;                /**< integrator steps */
  char message[256];         /**< why the point failed ("" otherwise) */
  /** UNSTABLE points whose run failed after the criterion was met (tangent criterion,
   *  docs/sweep.md "Verdict rule with failures"): seconds from t_instability_s to the
   *  run's failure [s] (sweep.csv column failure_after_s); NaN otherwise
   *  (csub_sweep_search sets NaN before calling an evaluator, which sets it) */
  csub_real failure_after_s;
} csub_sweep_point;

/**
 * Evaluates one point: fills *out (verdict FAILED for a numerical failure, with
 * message) and returns CSUB_OK; any other return (bad input, I/O) stops the sweep.
 * @param point_dir existing folder of this point (DIR/points/<k>)
 * Called in a worker process when workers > 1 (its side effects stay there).
 */
typedef int (*csub_sweep_eval_fn)(void *user, csub_real value, const char *point_dir,
                                  csub_sweep_point *out);

/** Options of a sweep (zero fields take the value in brackets). */
typedef struct csub_sweep_options {
  char param[CSUB_MODEL_NAME_MAX]; /**< parameter to vary ["accel_scale"] */
  csub_real lo, hi;                /**< initial bracket [1, 1.5]; expanded if it does not bracket */
  csub_real tol;   /**< stop when bracket_hi − bracket_lo ≤ tol (parameter units) [0.01] */
  int criterion;   /**< csub_sweep_criterion [CSUB_SWEEP_TIP] */
  csub_real bound; /**< criterion bound: TIP fraction of the tip distance [0.25];
                              ENERGY [J] (required) */
  int workers;     /**< worker processes [number of online cores]; 1 = serial, in
                              this process */
  /** interior points per refinement round [3]: a round is a (per_round+1)-section of
   *  the bracket. The sequence of points depends on this, never on workers or timing */
  int per_round;
  int max_expand; /**< bracket expansion rounds [4] */
  int max_rounds; /**< refinement rounds [40] */
  /** 1: continue the sweep recorded in dir/sweep.journal: its points are taken from the
   *  journal instead of being evaluated again (the search replays the same sequence), the
   *  rest is evaluated; the journal must have been written with the same options (all
   *  but workers) and the same `inputs` [0: start afresh, the journal is rewritten] */
  int resume;
  /** what the evaluator's results depend on besides these options (csub_study_sweep: the
   *  SHA-256 of the resolved model with its overrides); written into the journal and
   *  compared on resume [""] */
  char inputs[128];
} csub_sweep_options;

/** Result of a sweep. */
typedef struct csub_sweep_result {
  int bracketed;        /**< 1 if a stable point lies below an unstable one */
  csub_real bracket_lo; /**< highest stable value below bracket_hi (NaN if none) */
  csub_real bracket_hi; /**< lowest unstable value (NaN if none) */
  /** critical value: where the indicator, interpolated linearly between the bracket
   *  ends, reaches 1 (inside the bracket); NaN if not bracketed */
  csub_real critical_value;
  int n_points, n_failed, n_rounds;
  const char *stop; /**< "converged", "not_bracketed", "failed_points", "max_rounds" */
  csub_real wall_time_s;
} csub_sweep_result;

/**
 * The search engine, for any evaluator: round 0 evaluates lo and hi; expansion rounds
 * add per_round points beyond the failing end (hi + w·2^j, or lo − w·2^j, halving
 * towards 0 instead for a positive lo; w = hi − lo); refinement rounds evaluate the
 * per_round interior points of the bracket [highest stable below the lowest unstable,
 * lowest unstable]. Failed points are skipped (logged) and never bound the bracket;
 * a round whose interior points all fail stops the search ("failed_points").
 * Points of a round run in up to opts->workers processes (fork per point, results
 * over pipes); the sequence and all results are identical for any worker count.
 * Writes into dir (existing): points/<k>/ per point (k = 0, 1, ... in order of the
 * rounds, ascending values within a round), sweep.csv (point, round, value, verdict,
 * indicator, tip_max_m, t_instability_s, wall_time_s, steps, failure_after_s;
 * sweep.csv.partial until
 * complete, rewritten after every round) and summary.json (parameter, criterion, bound,
 * tolerance, critical_value, bracket_lo, bracket_hi, bracketed, stop, points, failed points
 * with messages). Every finished point is appended to sweep.journal (one text line,
 * values in %.17g, flushed and fsync'ed) before the next one is started, so a sweep
 * killed at any moment loses at most the points then running; opts->resume continues it.
 * @param result may be NULL
 * @return CSUB_OK (also when not bracketed or stopped by failed points: see
 *         result->stop); CSUB_EINVAL (bad options: lo ≥ hi, tol ≤ 0); CSUB_EINPUT
 *         (resume: the journal was written for other options or inputs, or does not
 *         follow this search; the message names the file and the difference); CSUB_EIO
 *         (resume without a journal, I/O); an evaluator's fatal code. The files
 *         written so far stay.
 */
CSUB_API int csub_sweep_search(csub_context *ctx, const csub_sweep_options *opts,
                               csub_sweep_eval_fn eval, void *user, const char *dir,
                               csub_sweep_result *result);

/**
 * `corosub sweep`: csub_sweep_search where each point is `corosub run` of the model
 * file with the overrides `sets` plus "<param>=<value>" (csub_study_run into the
 * point's folder, so `reduction: model1/model2` use the cached reduced file). The
 * verdict is computed from the point's history.csv and summary.json by the chosen
 * criterion; an IDA failure (CSUB_ECONV, CSUB_ESOLVER) makes the point FAILED.
 * opts->inputs is set to the SHA-256 of the model loaded with `sets` (the swept
 * parameter's own --set removed), so a resume with another model or another override is
 * refused.
 * @return as csub_sweep_search; CSUB_EINPUT (unknown parameter, a non-numeric one,
 *         a TIP bound above 0.25, an ENERGY criterion without bound); model codes.
 */
CSUB_API int csub_study_sweep(csub_context *ctx, const char *model_path, int n_sets,
                              const char *const *sets, const csub_sweep_options *opts,
                              const char *dir, csub_sweep_result *result);

/* ------------------------------------------------------------------ accuracy
 * Adaptive-step accuracy benchmark (docs/accuracy.md). */

/** Which equations every run of csub_study_accuracy solves (docs/accuracy.md). */
typedef enum csub_accuracy_controller {
  CSUB_ACCURACY_CONTROLLER_MODEL = 0, /**< the model parameter `accuracy_controller`
                                           ("undamped" or "run"), else UNDAMPED */
  CSUB_ACCURACY_UNDAMPED,             /**< every coordinate dynamic, undamped, in the error
                                           test; no switch at the crossing */
  CSUB_ACCURACY_RUN /**< the equations of `corosub run` with its defaults: its dyn options
                         (solver.*, damping), a reduced model's quasi-static coordinates
                         made dynamic at the first located zero of λ_1, out of the error test
                         and damped with ζ = 1 (docs/dynamics.md §4d, §4h); a full model's
                         stiffness-proportional damping switched on at the first sample
                         whose tangent has a negative eigenvalue. Generalized-α rows switch
                         at the reference's switch time (the step containing it split
                         there: one step more) */
} csub_accuracy_controller;

/** Options of csub_study_accuracy (zero fields take the defaults in brackets). */
typedef struct csub_accuracy_options {
  int n_rtol;            /**< IDA relative tolerances in rtol [7] */
  const csub_real *rtol; /**< [n_rtol]; NULL: 1e-2, 1e-3, ..., 1e-8. atol = 1e-2 rtol */
  csub_real ref_rtol;    /**< reference IDA run [1e-10, atol 1e-12] */
  int n_ga;              /**< generalized-α runs [4] */
  const long *ga_steps;  /**< [n_ga] steps over [0, t_end]; NULL: 1, 2, 4, 8 × the samples */
  csub_real rho_inf;     /**< generalized-α spectral radius at infinity [0.9] */
  csub_real t_end;       /**< end time [s] [the model's solver.t_end] */
  int n_samples;         /**< sample times t_end k / n_samples of the tip history [200] */
  /** start every run (reference, IDA, generalized-α) from this checkpoint.bin written by
   *  `corosub run --checkpoint-every` (csub_study_run_ex) of the same model and reduction,
   *  at its time t0 < t_end, instead of from rest at 0: the samples are then
   *  t0 + (t_end − t0) k / n_samples and ga_steps count steps over [t0, t_end]. A reduced
   *  model's state is read in the run's modal coordinates and every coordinate is made
   *  dynamic there. NULL: the model parameter `accuracy_start_checkpoint` (a string path)
   *  if the model declares one, else from rest [NULL] */
  const char *start_checkpoint;
  csub_accuracy_controller controller; /**< [CSUB_ACCURACY_CONTROLLER_MODEL] */
  /** generalized-α's Newton test: |δ_i| ≤ ga_newton_rtol max(|y_i|) + 1e-14 [1e-10]. A full
   *  shell model needs ~1e-6: its mixed iteration matrix is too ill-conditioned for the
   *  increments to reach 1e-10 (measured on the 12 × 24 tube, docs/accuracy.md) */
  csub_real ga_newton_rtol;
} csub_accuracy_options;

/** One row of the work-precision table. */
typedef struct csub_accuracy_row {
  const char *method; /**< "ida" or "genalpha" */
  csub_real rtol;     /**< IDA: relative tolerance; genalpha: NaN */
  csub_real step;     /**< genalpha: step [s]; IDA: mean step t_end / steps */
  /** max over the sample times of |u_tip − u_tip,ref|, relative to max |u_tip,ref| */
  csub_real err_tip;
  /** ‖q(t_end) − q_ref(t_end)‖∞ / ‖q_ref(t_end)‖∞ over the fe unknowns q */
  csub_real err_final;
  csub_real wall_time_s;
  long steps, residual_evals, jacobian_evals, newton_iters;
  int failed; /**< 1 if the run did not reach t_end (errors are NaN) */
  /** max over the samples of |B(t) − B(t0)|, B = T + W − W_drive + D (the energy balance of
   *  the modelled part, zero for the exact solution) [J] */
  csub_real energy_residual_j;
  csub_real energy_max_j; /**< max of T + W over the samples (the residual's scale) [J] */
  csub_real dissipated_j; /**< D(t_end) − D(t0) [J] */
  csub_real tip_peak_m;   /**< max |u_tip| over the samples [m] */
  csub_real tip_peak_s;   /**< its time [s] */
  csub_real switch_s;     /**< time of the controller's switch (NaN: none) [s] */
  csub_real deviation_s;  /**< first sample time with |u_tip − u_tip,ref| > 1 % of
                                 max |u_tip,ref| (NaN: never) [s] */
} csub_accuracy_row;

/** Result of csub_study_accuracy: rows of IDA runs first, then generalized-α. */
typedef struct csub_accuracy_result {
  int n_rows;
  csub_accuracy_row rows[32];
  csub_real ref_wall_time_s; /**< wall time of the reference run [s] */
  long ref_steps;
  csub_real tip_ref_max_m; /**< max |u_tip,ref| over the samples [m] */
  csub_real t_start_s;     /**< start time of every run [s]: 0, or the checkpoint's t0 */
  csub_accuracy_row ref;   /**< the reference run's row (its errors are 0) */
  int controller;          /**< the csub_accuracy_controller used (UNDAMPED or RUN) */
} csub_accuracy_result;

/**
 * Work-precision benchmark of the model's maneuver (the `run` set-up: one full
 * substructure on a prescribed frame): IDA at each tolerance and the fixed-step
 * generalized-α method (first-order form of Jansen, Whiting & Hulbert 2000 with
 * Chung & Hulbert's parameters, Newton with KLU on csub_dyn_residual /
 * csub_dyn_jacobian) against a tight-tolerance IDA reference. The tip measure is the
 * first relative_displacement output (its component).
 * Writes into dir (existing; NULL: no files) accuracy.csv (method, rtol, step_s,
 * err_tip_rel, err_final_rel, wall_time_s, steps, residual_evals, jacobian_evals,
 * newton_iters, err_tip_end_rel, energy_residual_J, energy_max_J, dissipated_J, tip_peak_m,
 * tip_peak_s, switch_s, deviation_s), reference.csv (time_s, tip_ref_m: the reference's tip
 * samples) and summary.json (the same rows, the reference's statistics, t_start_s and
 * start_checkpoint). With opts->start_checkpoint (or the model parameter
 * accuracy_start_checkpoint) every run starts from that checkpoint's state and time.
 * @param result may be NULL
 * @return CSUB_OK (a failed run is a row with failed = 1); CSUB_ECONV (the reference
 *         failed); CSUB_EUNAVAIL (a model `run` cannot run); CSUB_EINVAL (more than 32
 *         rows, a step count not a multiple of n_samples, a checkpoint at or after t_end);
 *         CSUB_EIO (checkpoint unreadable); CSUB_EINPUT (not a checkpoint of this model's
 *         run set-up: the message names the file); build codes.
 */
CSUB_API int csub_study_accuracy(csub_context *ctx, const csub_model *model,
                                 const csub_accuracy_options *opts, const char *dir,
                                 csub_accuracy_result *result);

#ifdef __cplusplus
}
#endif
#endif
