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
  const csub_model *model;   /**< not owned */
  int substructure;          /**< index into model->substructures */
  csub_mesh *mesh;           /**< owned */
  csub_fe_model *fe;         /**< owned, finalized */
  csub_index *node_point;    /**< model node index -> fe point, -1 if not attached (owned) */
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
/** Free a built substructure (accepts NULL; clears the pointer). */
CSUB_API void csub_study_fe_free(csub_study_fe **sub);

/**
 * `corosub check`: build every substructure and print the model's size to `out`
 * (elements, nodes, unknowns by kind) as `check: key = value` lines.
 */
CSUB_API int csub_study_check(csub_context *ctx, const csub_model *model, FILE *out);

/**
 * `corosub modes`: lowest natural frequencies of each substructure with the
 * joints fixed (for the tube: the cantilever on the hub at rest). Writes
 * `modes.csv` (mode, frequency_hz, classification), `mode_<k>.vtu` for the
 * first modes and `summary.json` (`frequencies_hz`, ascending) into dir.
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
  int resume;            /**< 1: continue from DIR/path.ckpt (the last converged point) */
  int vtu_every;         /**< write a VTU state every this many points, besides the
                              limit and bifurcation points [10; < 0: none at all] */
  /** stop when λ falls below this fraction of the maximum after a limit maximum
   *  [0.5; < 0: never] */
  csub_real load_drop;
  int eigenvalue;        /**< 1: lowest eigenvalue of the tangent at each point (costly) [0] */
  long max_points;       /**< overrides solver.path.max_points if > 0 */
  /** per-point callback for tests and benchmarks (NULL: none); a nonzero return stops
   *  the path (stop "user") */
  int (*point_cb)(void *user, const csub_study_path_sample *sample);
  void *point_user;
} csub_study_path_options;

/** Summary of a path study. Loads in N are λ times the reference load magnitude. */
typedef struct csub_study_path_result {
  csub_index n_unknowns;   /**< length of z (of the CSUB_SUPPORT_JOINTS_FIXED build) */
  csub_real load_ref;      /**< reference load magnitude [N per unit λ] */
  csub_real lambda_ref;    /**< load-factor scale of the steps */
  long n_points;           /**< points written (start and located points included) */
  const char *stop;        /**< why the path ended (csub_path_stop_name) */
  csub_real max_load;      /**< largest load magnitude reached [N] */
  int n_limit, n_bifurcation;      /**< critical points (the first 16 kept) */
  csub_real limit_load[16];        /**< [N] */
  csub_real limit_deflection[16];  /**< tip deflection along the load [m] */
  int limit_is_max[16];            /**< 1 for a load maximum, 0 for a minimum */
  csub_real bifurcation_load[16];  /**< [N] */
  csub_real bifurcation_deflection[16]; /**< [m] */
  int have_c, have_d;      /**< state C (first limit maximum) / D found */
  csub_real lambda_c, deflection_c, lambda_d, deflection_d; /**< their λ and tip deflection [m] */
  csub_real max_ovalization;   /**< ovalization of largest magnitude along the path (signed) */
  csub_real max_ovalization_x; /**< its ring's x [m] */
  long newton_iters;       /**< corrector iterations (all steps and locations) */
  long failed_steps;       /**< steps cut */
  csub_real time_s;        /**< wall time of the tracing [s] */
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
                             const csub_study_path_options *opts,
                             csub_study_path_result *result);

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
CSUB_API int csub_study_path_states(csub_context *ctx, const csub_model *model, int isub,
                                    int sign, csub_index n, csub_real *z_C, csub_real *z_D,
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

#ifdef __cplusplus
}
#endif
#endif
