/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file path.h
 * @brief Static equilibrium paths R(z, λ) = f(z) − λ p = 0 by pseudo-arclength
 *        continuation: KINSOL corrector on the bordered system, stability along
 *        the path, limit and bifurcation points, branch switching, checkpoints.
 *
 * The module is generic: it sees the problem only through callbacks for the
 * force f(z) and the tangent K(z) = ∂f/∂z (values in a fixed CSC pattern) and
 * the constant reference load p. It serves the full finite-element model
 * (csub_fe_internal_force / csub_fe_tangent / csub_fe_load_vector) as well as a
 * reduced model. Seed: Global Approximation, Figs. 2, 5–7.
 *
 * Method (docs/path.md):
 *  - unknowns y = (z, λ), n + 1 of them; arc length in the weighted norm
 *    ‖dy‖² = Σ w_i dz_i² + ψ² dλ² (w from csub_path_problem.weights, ψ from
 *    csub_path_options.psi);
 *  - tangent predictor y + h t; corrector: KINSOL (Newton, exact Jacobian at
 *    every iteration) on [f(z) − λp ; aᵀ(y − y_pred)] = 0 whose Jacobian is the
 *    bordered matrix B = [K −p ; a_zᵀ a_λ]. For arc length a = (w∘t_z, ψ² t_λ)
 *    (the hyperplane through the predictor normal to the tangent), for load
 *    control a = e_λ, for displacement control a = e_dof. B lives in one CSC
 *    pattern (K's pattern + a dense last row and column) built once; it is
 *    factored by the la room's KLU wrapper, plugged into KINSOL as a custom
 *    SUNLinearSolver (symbolic analysis once for the whole path);
 *  - new tangent: solve [K −p ; t_oldᵀW] x = e_{n+1}, t = x/‖x‖; the border row
 *    keeps the direction (t_oldᵀW t > 0) and, by Cramer's rule,
 *    x_λ = det K / det B, so sign det K = sign det B · sign x_λ comes for free
 *    even where K is singular;
 *  - critical points: a sign change of dλ/ds (t_λ) is a limit point, a sign
 *    change of det K without one of t_λ is a bifurcation point; both are
 *    located on the arc length by Illinois regula falsi (t_λ resp. det K as
 *    smooth test functions) to csub_path_options.locate_tol.
 *
 * Callback contract (as SUNDIALS): return 0 on success, CSUB_ERECOVERABLE for a
 * state the model refuses (the step is cut and retried), any other nonzero
 * code to abort the path (returned by the driving function).
 *
 * Thread safety: distinct objects may be used from distinct threads.
 */
#ifndef COROSUB_PATH_H
#define COROSUB_PATH_H

#include "corosub/core.h"
#include "corosub/factor.h"
#include "corosub/sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Maximal number of limit (resp. bifurcation) points kept in a csub_path_result. */
#define CSUB_PATH_MAX_CRITICAL 16

/** Force callback: f = f(z) (n entries; units of the model, e.g. N, N m). */
typedef int (*csub_path_force_fn)(void *user, const csub_real *z, csub_real *f);
/** Tangent callback: overwrite the values of K (pattern fixed, as given in the problem)
 *  with ∂f/∂z at z. */
typedef int (*csub_path_tangent_fn)(void *user, const csub_real *z, csub_sparse *K);
/** Named outputs of a point (e.g. tip deflection [m]): write n_outputs values. */
typedef int (*csub_path_output_fn)(void *user, const csub_real *z, csub_real lambda,
                                   csub_real *values);

/** Description of the problem R(z, λ) = f(z) − λ p = 0 (all arrays copied at creation). */
typedef struct csub_path_problem {
  csub_index n;                 /**< number of unknowns z (≥ 1) */
  csub_path_force_fn force;     /**< f(z), required */
  csub_path_tangent_fn tangent; /**< K(z) = ∂f/∂z, required */
  const csub_sparse *pattern;   /**< n × n pattern of K (values ignored), required */
  const csub_real *load;        /**< p [n], the reference load, required (not all zero) */
  /** number of stress unknowns of a mixed (saddle-point) formulation: the number of
   *  unstable directions is n_neg(K) − n_stress (0 for displacement models) */
  csub_index n_stress;
  /** optional [n]: nonzero marks a stress unknown. Used for the eigenvalue of the
   *  displacement problem (K x = μ M x with M = 1 on the other unknowns, 0 on these)
   *  and as default arc-length weights (0 on stress unknowns). NULL: none marked. */
  const unsigned char *stress_mask;
  /** optional [n] arc-length weights w_i ≥ 0 (NULL: 1, or 0 on marked stress unknowns) */
  const csub_real *weights;
  int n_outputs;                   /**< number of named outputs (0: none) */
  const char *const *output_names; /**< [n_outputs] names with units, or NULL */
  csub_path_output_fn outputs;     /**< output callback, or NULL if n_outputs == 0 */
  void *user;                      /**< passed to every callback */
  /** 1: K(z) is symmetric at every z (conservative loads, no follower terms): the path
   *  may then factor K by LDLᵀ (MUMPS) and count its negative eigenvalues at every
   *  point. 0 (default): K is treated as unsymmetric (KLU on the bordered matrix). */
  int symmetric;
} csub_path_problem;

/** Step control: what the constraint row of the corrector prescribes. */
typedef enum csub_path_control {
  CSUB_PATH_ARCLENGTH = 0,   /**< pseudo-arclength (default): passes limit points */
  CSUB_PATH_LOAD = 1,        /**< λ prescribed: fails at limit points */
  CSUB_PATH_DISPLACEMENT = 2 /**< z[control_dof] prescribed: fails at its turning points */
} csub_path_control;

/** Type of a path point. */
typedef enum csub_path_point_type {
  CSUB_PATH_REGULAR = 0,     /**< an ordinary converged point */
  CSUB_PATH_START = 1,       /**< the start point (or the point restored from a checkpoint) */
  CSUB_PATH_LIMIT_MAX = 2,   /**< limit point, λ maximal (dλ/ds from + to −) */
  CSUB_PATH_LIMIT_MIN = 3,   /**< limit point, λ minimal (dλ/ds from − to +) */
  CSUB_PATH_BIFURCATION = 4, /**< det K changes sign while dλ/ds does not */
  CSUB_PATH_SWITCHED = 5     /**< first point on a branch entered by branch switching */
} csub_path_point_type;

/** Why a run stopped. */
typedef enum csub_path_stop {
  CSUB_PATH_RUNNING = 0,      /**< not stopped */
  CSUB_PATH_MAX_POINTS = 1,   /**< options.max_points reached */
  CSUB_PATH_LAMBDA_BOUND = 2, /**< |λ| ≥ options.lambda_max */
  CSUB_PATH_DEFLECTION = 3,   /**< |z[monitor_dof]| ≥ options.max_deflection */
  CSUB_PATH_LOAD_DROP = 4,    /**< λ < load_drop · max_load after a maximum */
  CSUB_PATH_STEP_FAILED = 5,  /**< step cut below ds_min without convergence */
  CSUB_PATH_USER = 6          /**< the point callback returned nonzero */
} csub_path_stop;

/** One point of the path, handed to the point callback (pointers valid during the call). */
typedef struct csub_path_point {
  long step;  /**< index of the point (0 = start), located points included */
  int branch; /**< 0 = starting branch, incremented by each branch switch */
  csub_path_point_type type;
  csub_real lambda;      /**< load factor λ */
  csub_real arc;         /**< arc length s from the start (weighted norm) */
  csub_real ds;          /**< arc length of the step that reached this point */
  int newton_iters;      /**< corrector iterations of that step */
  int det_sign;          /**< sign of det K: +1, −1, or 0 if K is singular */
  csub_real log_abs_det; /**< ln|det K| (−inf if singular) */
  /** number of unstable directions n_neg(K) − n_stress (Sylvester: the negative pivots
   *  of an LDLᵀ of K, or a dense count up to options.inertia_max_n), or −1 if not
   *  computed (an unsymmetric or KLU-factored K above inertia_max_n) */
  csub_index n_unstable;
  /** eigenvalue nearest zero of the displacement problem K x = μ M x (units of K),
   *  if options.eigenvalue; NaN otherwise */
  csub_real eig_min;
  const csub_real *z;       /**< [n] state */
  const csub_real *tangent; /**< [n+1] unit tangent (t_z, t_λ) in the weighted norm */
  const csub_real *outputs; /**< [n_outputs] named outputs, or NULL */
} csub_path_point;

/** Point callback: return 0 to continue, nonzero to stop the run (CSUB_PATH_USER). */
typedef int (*csub_path_point_fn)(void *user, const csub_path_point *point);

/** The corrector's Newton iteration. */
typedef enum csub_path_corrector {
  /** MODIFIED where K has its own LDLᵀ (symmetric K on MUMPS), FULL otherwise (KLU on
   *  the bordered matrix) */
  CSUB_PATH_CORRECTOR_AUTO = 0,
  CSUB_PATH_CORRECTOR_FULL, /**< a tangent evaluation and a factorization every iteration */
  /** the factorization of K at the last point (the tangent's) reused with the corrector's
   *  border; refreshed at the iterate by KINSOL's residual monitoring (when the residual
   *  norm falls by less than its factor ω over two iterations) or after 10 iterations; the
   *  step controller's target and limit are twice opt_iters and max_iters */
  CSUB_PATH_CORRECTOR_MODIFIED
} csub_path_corrector;

/** Options (zero fields take the defaults in brackets). */
typedef struct csub_path_options {
  csub_path_control control; /**< [CSUB_PATH_ARCLENGTH] */
  csub_index control_dof;    /**< unknown prescribed under displacement control */
  /** first step: load increment Δλ (arc length and load control) or increment of
   *  z[control_dof] (displacement control); its sign sets the direction [required, ≠ 0] */
  csub_real step0;
  /** largest step, in units of the control (arc length: the weighted norm)
   *  [100 × the first step converted to those units] */
  csub_real ds_max;
  csub_real ds_min;      /**< smallest step before giving up [1e-8 × the first step] */
  csub_real dlambda_max; /**< largest |Δλ| of a predictor [unbounded] */
  csub_real psi;         /**< λ weight ψ of the arc length [‖w∘x_z‖/|x_λ| of the first
                                    tangent: z and λ parts equal at the start] */
  int opt_iters;         /**< target corrector iterations: steps grow below, shrink above [4] */
  int max_iters;         /**< corrector iterations before a step is cut [12] */
  csub_real ftol;        /**< KINSOL's scaled residual tolerance [1e-10] (see docs/path.md) */
  int line_search;       /**< 1: KINSOL line search; 0: plain Newton [0] */
  csub_path_corrector corrector; /**< full or modified Newton [AUTO], read at creation */
  csub_real max_turn;            /**< largest angle between successive tangents [0.5 rad] */
  long max_points;               /**< converged points after the start [100] */
  csub_real lambda_max;          /**< stop when |λ| ≥ this [0: no bound] */
  csub_index monitor_dof;        /**< unknown of the deflection bound [-1: none] */
  csub_real max_deflection;      /**< stop when |z[monitor_dof]| ≥ this [0: none] */
  csub_real load_drop;           /**< stop when λ < load_drop · max λ after a maximum [0: off] */
  int no_limit_detection;        /**< 1: do not locate limit points */
  int no_bifurcation_detection;  /**< 1: do not locate bifurcation points */
  csub_real locate_tol;     /**< location tolerance, relative to the step's arc length [1e-10] */
  csub_index inertia_max_n; /**< count negative eigenvalues densely up to this n [400; <0: never] */
  int eigenvalue;           /**< 1: eig_min by inverse iteration at each point [0] */
  int switch_branch;        /**< 1: switch at bifurcation number switch_index (run only) */
  int switch_index;         /**< 0-based index of the bifurcation to switch at [0] */
  int branch_choice;        /**< +1 / −1: side of the null vector to follow [+1] */
  csub_real ds_switch;      /**< first step along the null vector [ds of the last step] */
  const char *checkpoint_file; /**< write the last converged point here (atomic) [NULL] */
  int checkpoint_every;        /**< every this many points [1] */
  /** backend of the linear solves, read at creation [CSUB_FACTOR_AUTO: MUMPS LDLᵀ of K for a
   *  symmetric problem of n ≥ 1 000 (csub_factor_choose) or n > inertia_max_n (so that
   *  n_unstable is counted at every size), else KLU on the bordered matrix] */
  csub_factor_backend factorization;
  csub_path_point_fn point_cb; /**< per-point callback [NULL] */
  void *point_user;            /**< passed to point_cb */
} csub_path_options;

/** A located critical point. */
typedef struct csub_path_critical {
  csub_path_point_type type; /**< LIMIT_MAX, LIMIT_MIN or BIFURCATION */
  csub_real lambda;          /**< load factor */
  csub_real arc;             /**< arc length */
  long step;                 /**< point index */
  int branch;                /**< branch number */
  csub_real monitor;         /**< z[monitor_dof] (0 without monitor) */
} csub_path_critical;

/** Results and statistics of a run (cumulative since csub_path_start). */
typedef struct csub_path_result {
  csub_path_stop stop;        /**< why the run ended */
  long n_points;              /**< points delivered (start and located points included) */
  csub_real lambda;           /**< λ of the last point */
  csub_real max_load;         /**< largest λ met */
  csub_real max_load_arc;     /**< its arc length */
  int n_limit, n_bifurcation; /**< critical points found (arrays keep the first 16) */
  csub_path_critical limit_points[CSUB_PATH_MAX_CRITICAL];
  csub_path_critical bifurcation_points[CSUB_PATH_MAX_CRITICAL];
  long newton_iters;             /**< corrector iterations, all steps and locations */
  long corrector_calls;          /**< KINSol calls */
  long failed_steps;             /**< steps cut (non-convergence or excessive turn) */
  long factorizations;           /**< numeric factorizations of the bordered matrix (or of K) */
  long n_analyze;                /**< symbolic analyses (1 for the whole path) */
  csub_factor_backend backend;   /**< the backend used: KLU or MUMPS */
  int inertia;                   /**< 1: n_unstable counted by the factorization at every point */
  csub_path_corrector corrector; /**< the corrector used: FULL or MODIFIED (AUTO resolved) */
} csub_path_result;

/** Opaque continuation object. */
typedef struct csub_path csub_path;

/**
 * Create a continuation object: copies the problem's arrays, builds the
 * bordered pattern and its KLU symbolic analysis, and sets up KINSOL.
 * @param ctx   context for errors (may be NULL; must outlive the object)
 * @param prob  problem (arrays copied; callbacks and user pointer kept)
 * @param opts  options (copied; NULL: defaults, but step0 then must be set with
 *              csub_path_set_options before csub_path_start)
 * @param out   receives the object (NULL on failure)
 * @return CSUB_OK, CSUB_EINVAL (NULL arguments), CSUB_EINPUT (sizes, pattern not
 *         n × n, zero load, bad options: message says which), CSUB_ENOMEM, CSUB_ESOLVER
 */
CSUB_API int csub_path_create(csub_context *ctx, const csub_path_problem *prob,
                              const csub_path_options *opts, csub_path **out);

/** Free and set *path to NULL; accepts NULL and *path == NULL. */
CSUB_API void csub_path_free(csub_path **path);

/**
 * Replace the options (copied, defaults applied); the state is kept, so a path can
 * continue with other step bounds, stops or detection settings.
 * @return CSUB_OK, CSUB_EINVAL, CSUB_EINPUT (bad option; old options kept)
 */
CSUB_API int csub_path_set_options(csub_path *path, const csub_path_options *opts);

/**
 * Converge the start point at λ = lambda0 from the guess z0 (load-controlled
 * Newton), compute its tangent and stability, deliver it (type START), and reset
 * the result. Must precede csub_path_step / csub_path_run.
 * @param z0  [n] initial guess (e.g. zeros at λ0 = 0)
 * @return CSUB_OK; CSUB_ECONV (no convergence: message gives the residual);
 *         CSUB_ESINGULAR (bordered matrix singular at the start); callback codes.
 *         On failure no start point is set.
 */
CSUB_API int csub_path_start(csub_path *path, const csub_real *z0, csub_real lambda0);

/**
 * Advance by one converged point: predictor, corrector (cut and retried on
 * failure or on a turn sharper than max_turn), new tangent and stability,
 * location of limit and bifurcation points inside the step (delivered first),
 * then the point itself; checks the stops and writes the checkpoint.
 * @param stop  receives the stop reason (CSUB_PATH_RUNNING to continue); may be NULL
 * @return CSUB_OK (also when a stop was reached); CSUB_EINVAL (not started);
 *         callback codes (fatal); CSUB_ENOMEM. A step that fails below ds_min
 *         returns CSUB_OK with stop = CSUB_PATH_STEP_FAILED and the state unchanged.
 */
CSUB_API int csub_path_step(csub_path *path, csub_path_stop *stop);

/**
 * Step until a stop; switches branch at the requested bifurcation if
 * options.switch_branch is set.
 * @param result  receives the results (may be NULL)
 * @return as csub_path_step
 */
CSUB_API int csub_path_run(csub_path *path, csub_path_result *result);

/**
 * Switch to the branch through the last located bifurcation point: the null
 * vector φ of K there (inverse iteration with KLU, made orthogonal to the old
 * tangent), a step of options.ds_switch along choice·φ (φ's largest weighted
 * component positive) and a corrector on the hyperplane normal to φ. The new
 * point is delivered (type SWITCHED) and becomes the current point.
 * @param choice  +1 or −1: the side of the null vector
 * @return CSUB_OK; CSUB_EINVAL (no bifurcation located on the current branch,
 *         bad choice); CSUB_ESINGULAR; CSUB_ECONV (the corrector failed even
 *         after halving the step: state unchanged); callback codes
 */
CSUB_API int csub_path_switch_branch(csub_path *path, int choice);

/** Results so far (copied into *result). */
CSUB_API void csub_path_get_result(const csub_path *path, csub_path_result *result);

/**
 * Current point: z [n] and λ (either output may be NULL).
 * @return CSUB_OK; CSUB_EINVAL (not started)
 */
CSUB_API int csub_path_get_state(const csub_path *path, csub_real *z, csub_real *lambda);

/**
 * Write the current point (z, λ, tangent, step size, arc length, ψ, branch and
 * the maximum load) to a binary file atomically (a temporary file renamed).
 * @return CSUB_OK; CSUB_EINVAL (not started); CSUB_EIO (message names the file)
 */
CSUB_API int csub_path_checkpoint_write(const csub_path *path, const char *file);

/**
 * Restart from a checkpoint written for a problem of the same n: the saved point
 * becomes the current point (delivered with type START) and stepping goes on
 * exactly as it would have from there.
 * @return CSUB_OK; CSUB_EIO (unreadable); CSUB_EINPUT (not a checkpoint, other n,
 *         truncated); state unchanged on failure
 */
CSUB_API int csub_path_resume(csub_path *path, const char *file);

/** Name of a point type ("regular", "start", "limit_max", ...). */
CSUB_API const char *csub_path_point_type_name(csub_path_point_type type);
/** Name of a stop reason ("running", "max_points", ...). */
CSUB_API const char *csub_path_stop_name(csub_path_stop stop);

#ifdef __cplusplus
}
#endif
#endif
