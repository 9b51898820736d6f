/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file dyn.h
 * @brief Corotational dynamics of a substructure on a moving frame, integrated
 *        with SUNDIALS IDA and a sparse KLU Jacobian (docs/dynamics.md).
 *
 * The substructure rides on a frame (Y_0, T_0) attached to its first interface
 * (seed Eqs. 1–2). Its coordinates q are the elastic unknowns in that frame:
 * for a full finite-element substructure q = z, the fe unknown vector of a model
 * whose first interface reference point is clamped (its 6 dofs are the frame).
 * The kinetic energy uses the corotated total velocities of seed Eqs. 17–19,
 *
 *     ẏ = q̇ + H ξ + S(Ω) q,    T = ½ ẏᵀ M ẏ,     ξ = (v_0, Ω_0)
 *
 * (H: rigid-body velocity field at the reference positions; S(Ω): Ω̃ acting on
 * every point's displacement), and the Lagrange equations (seed Eq. 24) are
 *
 *     M (q̈ + H ξ̇ + S(Ω̇) q + S(Ω) q̇) + S(Ω) M ẏ + f_int(q) = f_ext,
 *
 * posed for IDA as F(t, y, y') = 0 with y = [q, v = q̇, w_hub]: q' − v = 0 for
 * massive coordinates, the equation above, and the stress unknowns (massless)
 * as algebraic variables f_int,σ(q) = 0. w_hub is the work done by the drive
 * (w_hub' = τ ψ'), so energy balance is checkable: T + W − w_hub = const.
 *
 * This version prescribes the frame: it turns about a fixed axis through a fixed
 * origin with the angle ψ(t) of a motion law (seed Eq. 25, the spin-up law),
 * Ω_0 = ψ' a, Ω̇_0 = ψ'' a, v_0 = 0. The drive torque τ (the reaction moment
 * about the axis) is the rate of the angular momentum about the axis.
 *
 * The Jacobian dF/dy + c_j dF/dy' lives in ONE CSC pattern built at creation
 * from the fe pattern; SUNLinSol_KLU analyses it once and refactors it at every
 * Jacobian evaluation. Residual and Jacobian callbacks allocate nothing; a bad
 * state (non-finite values, an element refusing the state) makes them return
 * +1 so IDA cuts the step.
 *
 * Thread safety: a csub_dyn uses its fe model's workspaces; one thread per object.
 */
#ifndef COROSUB_DYN_H
#define COROSUB_DYN_H

#include <signal.h>

#include "corosub/core.h"
#include "corosub/factor.h"
#include "corosub/fe.h"
#include "corosub/reduce.h"
#include "corosub/sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque dynamic system with its integrator. */
typedef struct csub_dyn csub_dyn;

/**
 * A prescribed rotation law: writes the angle psi [rad], rate [rad/s] and
 * acceleration [rad/s²] at time t [s] into out[0..2]. Returns 0 (CSUB_OK) or a
 * status (treated as a fatal error of the run).
 */
typedef int (*csub_dyn_motion_fn)(void *user, csub_real t, csub_real out[3]);

/**
 * Who solves IDA's Newton systems with the iteration matrix ∂F/∂y + c_j ∂F/∂y'
 * (csub_dyn_options.linear_solver). The ordering and the stress condensation of the KLU
 * factorization are the separate options csub_dyn_options.ordering and .condense, named
 * as in factor.h.
 */
typedef enum csub_dyn_linsol {
  CSUB_DYN_LINSOL_KLU = 0,          /**< "klu": the velocities eliminated, csub_klu on the
                                        n × n matrix Kq + c_j Dv as IDA's linear solver
                                        (symbolic analysis once, refactorizations, a fresh
                                        factorization only when the pivots degrade; with
                                        threads ≥ 2 two KLU substructures at once when the
                                        matrix is large and splits; default) */
  CSUB_DYN_LINSOL_SUNDIALS_KLU = 1, /**< "sundials-klu": SUNLinSol_KLU on the whole
                                        Jacobian, which re-factors from scratch whenever
                                        rcond < 4e-11 (every setup on shells); AUTO
                                        ordering and no condensation only, no β damping */
  /* 2 and 3 were KLU variants (now `condense` and `ordering`): refused by name */
  CSUB_DYN_LINSOL_MUMPS = 4 /**< "mumps": the velocities eliminated as for "klu", the
                                 n × n matrix by MUMPS's unsymmetric multifrontal LU
                                 (csub_factor; AUTO or AMD ordering, no condensation) */
} csub_dyn_linsol;

/** "klu", "sundials-klu", "mumps" (NULL for a value out of range). */
CSUB_API const char *csub_dyn_linsol_name(csub_dyn_linsol v);
/** Value from its name (case-sensitive). @return CSUB_OK; CSUB_EINPUT (unknown; *v untouched) */
CSUB_API int csub_dyn_linsol_parse(const char *name, csub_dyn_linsol *v);

/** The prescribed frame motion: rotation about a fixed axis through a fixed origin. */
typedef struct csub_dyn_frame_motion {
  csub_real axis[3];       /**< rotation axis, global axes (normalized at creation) [-] */
  csub_real origin[3];     /**< frame origin on the axis, model coordinates [m]: the
                                clamped (first) interface's reference point */
  csub_dyn_motion_fn eval; /**< the law ψ(t); NULL = at rest (ψ = 0) */
  void *user;              /**< passed to eval */
} csub_dyn_frame_motion;

/** Integrator options (zero fields take the value in brackets; csub_dyn_create refuses
 *  negative or out-of-range values with CSUB_EINVAL instead of replacing them). */
typedef struct csub_dyn_options {
  csub_real rtol;                /**< IDA relative tolerance [1e-6] */
  csub_real atol;                /**< IDA absolute tolerance (m, rad, m/s, J) [1e-8] */
  csub_real atol_velocity;       /**< absolute tolerance of the velocity coordinates v alone
                               (m/s, rad/s; modal rates for reduced systems) [0: atol].
                               One atol for q and v = q̇ holds a mode of frequency ω to a
                               displacement error atol/ω in v: on a fine shell mesh the
                               error test then resolves its highest modes (docs/dynamics.md
                               "Velocity tolerance") */
  csub_real max_step;            /**< largest step [s], 0 = unlimited */
  csub_real initial_step;        /**< first step [s], 0 = IDA's choice */
  long max_steps;                /**< steps per csub_dyn_advance call [100000] */
  int max_order;                 /**< largest BDF order [2]. BDF1–2 are A-stable; orders 3–5 are
                               not, and the undamped stiff modes of a structure (axial,
                               shear, rotary: |λ| ~ 1e5 rad/s for the spin-up beam) sit
                               on the imaginary axis where they are unstable: with order 5
                               IDA took 70 times more steps on the spin-up beam. */
  csub_index tip_point;          /**< fe point whose displacement is reported, -1 = none (the
                               default of csub_dyn_options_default; 0 is a valid point) */
  csub_real tip_bound;           /**< root function: stop when |u_tip| reaches this [m]; 0 = none */
  csub_real gravity[3];          /**< gravity, global axes [m/s²] (zeros: none) */
  csub_dyn_linsol linear_solver; /**< who solves the Newton systems [CSUB_DYN_LINSOL_KLU];
                                  the integers 2 and 3 of earlier versions are refused
                                  with a message naming their replacements (condense
                                  LOCAL, ordering COLAMD) */
  csub_factor_ordering ordering; /**< ordering of the KLU factorization [AUTO = AMD]: AMD or
                                  COLAMD (the ordering of earlier versions); the MUMPS
                                  orderings are refused */
  csub_factor_condense condense; /**< [NONE]; LOCAL: the element-local algebraic blocks
                                  (mixed element stresses) condensed before KLU
                                  (csub_klu_schur, AMD): cheaper factorizations, but
                                  ill-conditioned on thin shells (IDA's error test may
                                  stall, docs/dynamics.md) */
  csub_real share;               /**< modelled fraction of the structure (½ for a half model by
                               symmetry); torque and work are divided by it [1] */
  csub_real min_step;            /**< smallest step [s] (IDASetMinStep), 0 = none */
  csub_real nonlin_conv_coef;    /**< Newton convergence test: the iteration error must fall
                               below this × the local error tolerance (IDASetNonlinConvCoef)
                               [0.05; IDA's own default 0.33]. With 0.33 the full tube
                               models stalled after the hub reached constant rate (14×24:
                               step 1e-5 s at t = 2.15 s, error-test failures on every
                               second step, the unconverged Newton noise seen by the error
                               estimate); 0.05: 0–3 s in 6 265 steps (docs/dynamics.md) */
  csub_real dcj_lsetup;          /**< relative change of c_j that triggers a new Jacobian and KLU
                               refactorization (IDASetDeltaCjLSetup) [IDA's 0.25]; a larger
                               value means fewer Jacobians (docs/dynamics.md §6) */
  csub_real damping_alpha;       /**< Rayleigh damping C = αM + βK_lin on the elastic coordinates
                               (never on the frame motion): α [1/s] [0] */
  csub_real damping_beta;        /**< β [s] [0]. Reduced kind: β Ā_lin (the condensed linear
                               stiffness for CONDENSED bases); full mixed kind: Kelvin–Voigt
                               form β A_lin,σu u̇ in the stress rows (its uu block, zero for
                               the mixed elements, on the displacement rows), which after
                               condensation is exactly β K_lin u̇ (docs/dynamics.md §4e).
                               With α or β > 0 the state gains the dissipated energy D
                               (y[2n+1], D' = u̇ᵀ C u̇ including, for the full kind, the
                               stress-row Kelvin–Voigt part β u̇ᵀK_σu̇). CSUB_DYN_LINSOL_SUNDIALS_KLU
                               refuses β > 0. */
  /** 1: β may change during the run (full kind, csub_dyn_damping_beta_set in the private
   *  dyn/modal.h: the post-critical damping of docs/dynamics.md §4h): the pattern of β K_lin,
   *  A_lin and the dissipated-energy state exist from the start, β = damping_beta (may be
   *  0) until changed [0] */
  int damping_beta_switch;
  int threads;      /**< threads of CSUB_DYN_LINSOL_KLU with AMD [2]: with 2, a large iteration
                               matrix (n ≥ 2000) that a thin separator splits in two is
                               factored and solved as two KLU substructures at once
                               (csub_klu_dd, docs/la.md), and csub_dyn_create splits the
                               fe model's element loop over two threads
                               (csub_fe_set_threads); 1 = one KLU on one thread */
  int tangent_root; /**< 1: root function on the lowest eigenvalue λ_1 of the reduced
                               tangent (reduced systems only, csub_dyn_tangent_eig); IDA
                               locates its sign changes (CSUB_DYN_TANGENT_CROSSING) [0] */
} csub_dyn_options;

/** Default options (tolerances as in brackets above, tip_point = -1, share = 1). */
CSUB_API void csub_dyn_options_default(csub_dyn_options *opts);

/** Counters of the integration so far (IDA's counters, KLU's through IDA). */
typedef struct csub_dyn_stats {
  long steps;             /**< time steps taken */
  long residual_evals;    /**< residual evaluations (IDA's own, not FD) */
  long jacobian_evals;    /**< Jacobian evaluations = KLU numeric (re)factorizations */
  long linsolv_setups;    /**< linear solver setups */
  long newton_iters;      /**< nonlinear (Newton) iterations */
  long newton_fails;      /**< nonlinear convergence failures */
  long error_test_fails;  /**< local error test failures */
  long bad_states;        /**< residual/Jacobian calls refused as a bad state (+1 to IDA) */
  long klu_factor;        /**< fresh KLU factorizations (-1: SUNLinSol_KLU, not counted) */
  long klu_refactor;      /**< KLU refactorizations with the old pivots (-1 as above) */
  long klu_separator;     /**< separator unknowns of the two-substructure KLU (threads ≥ 2,
                                csub_klu_dd); 0 = one KLU */
  long tangent_separator; /**< the same for the det-sign factorizations of a full system's
                                condensed tangent (csub_dyn_tangent_eig, csub_klu_schur_split);
                                0 = one KLU or none yet */
  int last_order;         /**< order of the last step */
  csub_real last_step;    /**< size of the last step [s] */
  csub_real time;         /**< current internal time of IDA [s] */
} csub_dyn_stats;

/** Quantities of the current output state. */
typedef struct csub_dyn_quantities {
  csub_real t;                /**< time [s] */
  csub_real psi, rate, accel; /**< drive angle [rad], rate [rad/s], acceleration [rad/s²] */
  csub_real torque;           /**< drive torque about the axis, whole structure [N m] */
  csub_real kinetic;          /**< kinetic energy T, modelled part [J] */
  csub_real strain;           /**< strain energy W, modelled part [J] */
  csub_real work;             /**< work of the drive ∫τψ'dt, modelled part [J] */
  csub_real tip[3];           /**< tip point's displacement in the frame (components in the
                               rotating frame, relative to the undeformed rotating axis) [m] */
  csub_real dissipated; /**< energy dissipated by the Rayleigh damping ∫u̇ᵀCu̇ dt, modelled
                               part [J] (0 without damping) */
} csub_dyn_quantities;

/**
 * Create the system of a full fe substructure on a prescribed frame.
 * @param ctx    context (must outlive the object)
 * @param fe     finalized fe model whose first interface reference point is clamped
 *               (not owned; must outlive the object; its workspaces are used)
 * @param motion frame motion (copied)
 * @param opts   options (copied); NULL = defaults
 * @param out    receives the system (NULL on failure)
 * @return CSUB_OK; CSUB_EINVAL (NULL, not finalized, zero axis); CSUB_EINTERNAL
 *         (fe pattern not closed under point blocks); CSUB_ESOLVER (SUNDIALS set-up
 *         failed); CSUB_ENOMEM. Nothing is left allocated on failure.
 */
CSUB_API int csub_dyn_create(csub_context *ctx, csub_fe_model *fe,
                             const csub_dyn_frame_motion *motion, const csub_dyn_options *opts,
                             csub_dyn **out);

/**
 * Create the system of a REDUCED substructure (z = Ψ q, seed Eqs. 20–23) on a
 * prescribed frame. The coordinates are the columns of Ψ after its frame columns
 * (coordinate i = column csub_reduced_n_frame(red) + i: constraint modes of the other
 * interfaces [m, rad], then internal modes [participation factors η]); the frame
 * columns stay 0 (the substructure rides its frame). The kinetic energy is the full
 * model's T = ½ ẏᵀ M ẏ with ẏ = Ψ q̇ + H ξ + S(Ω) Ψ q (seed Eq. 22 projected): its
 * constant matrices Ψᵀ M Ψ, Ψᵀ M S(a) Ψ, Ψᵀ S(a) M S(a) Ψ, Ψᵀ M H, Ψᵀ S(a) M H are
 * computed here once from fe's mass (O(N n²)); forces and tangents then cost O(n³)
 * (csub_reduced_force_tangent). Columns without mass (stress-only columns) are
 * algebraic variables. The Jacobian block is dense n × n.
 * With Ψ = identity on fe this system equals the one of csub_dyn_create (tested).
 * @param red  reduced substructure (not owned; must outlive the object)
 * @param fe   the finalized fe model the basis was built on (same unknowns N; the
 *             frame interface may be free or clamped in it); its mass is read here, its
 *             points later for csub_dyn_options.tip_point (not owned, must outlive)
 * Other arguments and returns as csub_dyn_create; in addition CSUB_EINPUT (N of red
 * differs from fe's, or Ψ has no non-frame column).
 */
CSUB_API int csub_dyn_create_reduced(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                                     const csub_dyn_frame_motion *motion,
                                     const csub_dyn_options *opts, csub_dyn **out);

/** Free the system and its integrator; accepts NULL and clears the pointer. */
CSUB_API void csub_dyn_free(csub_dyn **dyn);

/** Number of substructure coordinates n (the state y has 2n + 1 entries, 2n + 2 with
 *  damping: y = [q, v, w_hub, D]). */
CSUB_API csub_index csub_dyn_n_coords(const csub_dyn *dyn);
/** Length of the IDA state y (2n + 1, or 2n + 2 with Rayleigh damping). */
CSUB_API csub_index csub_dyn_n_state(const csub_dyn *dyn);

/**
 * Start the integration at t0 from q0 (n values, NULL = zeros) and q̇0 (NULL =
 * zeros). The algebraic unknowns (stresses) and all derivatives are made
 * consistent by IDACalcIC (IDA_YA_YDP_INIT); w_hub starts at 0.
 * @return CSUB_OK; CSUB_ECONV (no consistent initial condition: message gives
 *         IDA's flag); CSUB_ESOLVER. On failure the object may only be freed or
 *         initialized again.
 */
CSUB_API int csub_dyn_init(csub_dyn *dyn, csub_real t0, const csub_real *q0,
                           const csub_real *qdot0);

/** Result of csub_dyn_advance. */
typedef enum csub_dyn_event {
  CSUB_DYN_REACHED = 0,     /**< tout reached */
  CSUB_DYN_TIP_BOUND,       /**< the tip displacement reached opts.tip_bound (root located) */
  CSUB_DYN_TANGENT_CROSSING /**< λ_1 of the reduced tangent changed sign at *tret (root
                               located; opts.tangent_root); advance again to continue */
} csub_dyn_event;

/**
 * Integrate up to tout (IDA_NORMAL; the state at *tret is interpolated).
 * @param tret  receives the time reached (tout, or an event time)
 * @param event receives the reason (may be NULL)
 * @return CSUB_OK; CSUB_ECONV (IDA failed: the message names the time, the step
 *         size and IDA's flag, e.g. IDA_CONV_FAIL); CSUB_ESOLVER (other IDA
 *         failure); CSUB_EINVAL (not initialized). The state stays the last one
 *         IDA accepted.
 */
CSUB_API int csub_dyn_advance(csub_dyn *dyn, csub_real tout, csub_real *tret, int *event);

/** The current output state: y = [q, v, w_hub] and y' (2n + 1 each; read-only). */
CSUB_API int csub_dyn_state(const csub_dyn *dyn, const csub_real **y, const csub_real **yp);

/** Quantities (energies, torque, tip displacement) of the current output state. */
CSUB_API int csub_dyn_get_quantities(csub_dyn *dyn, csub_dyn_quantities *q);

/** Quantities of an arbitrary state (t, y, y'); same meaning as above. */
CSUB_API int csub_dyn_eval_quantities(csub_dyn *dyn, csub_real t, const csub_real *y,
                                      const csub_real *yp, csub_dyn_quantities *q);

/**
 * Write a checkpoint of the current output state into `path` (atomically: a
 * temporary file in the same folder, renamed): t, y, y', the counters, and n_extra
 * caller values (e.g. the run's output index and running maxima). Step size and order
 * are not stored (IDA re-derives them on restart).
 * @return CSUB_OK; CSUB_EINVAL (not initialized, NULL); CSUB_EIO (message names the file).
 *         The state of dyn is unchanged either way.
 */
CSUB_API int csub_dyn_checkpoint_write(csub_dyn *dyn, const char *path, const csub_real *extra,
                                       int n_extra);

/**
 * Restart from a checkpoint written by csub_dyn_checkpoint_write for a system of the
 * same size: sets (t, y, y') and re-initializes IDA there (IDAReInit, no new consistent
 * initial condition: the stored state already is one); the counters continue from the
 * stored ones. Format 2 files also restore which coordinates are algebraic, so a run
 * checkpointed after its switch to all-dynamic coordinates resumes dynamic
 * (docs/dynamics.md §4b).
 * @param extra     receives the caller values (up to max_extra)
 * @param n_extra   receives their number (may be NULL)
 * @return CSUB_OK; CSUB_EIO (unreadable); CSUB_EINPUT (not a checkpoint, another size,
 *         more than max_extra values, truncated); CSUB_ESOLVER. On failure dyn is
 *         unchanged when the file was refused before reading the state, else it must be
 *         initialized again.
 */
CSUB_API int csub_dyn_checkpoint_read(csub_dyn *dyn, const char *path, csub_real *extra,
                                      int max_extra, int *n_extra);

/**
 * Stability of the tangent at the current output state (seed Fig. 9: a bifurcation is
 * passed where it changes). Reduced systems: λ_1, the lowest eigenvalue of
 * sym(K̄(q) + Σ ω_m ω_l E_ml) φ = λ M̄ φ [1/s²] (reduced tangent with the centrifugal
 * softening, relative to the reduced mass; dense LAPACK dsygv), and det_sign = the sign
 * of ∏λ. Full systems: lowest_eig = NaN (not computed) and det_sign = the sign of
 * det(K(q) + ω̇ M S + ω² S M S) relative to its sign at rest, from a KLU factorization
 * (the stress block of the mixed tangent is constant, so this is (−1)^(number of negative
 * eigenvalues of the condensed tangent): a crossing shows as a sign flip, two crossings
 * between output rows cancel). Either pointer may be NULL.
 * @return CSUB_OK; CSUB_EINVAL (not initialized); CSUB_ESINGULAR; CSUB_EINPUT (massless
 *         reduced coordinates); CSUB_ENOMEM. The integration state is unchanged.
 */
CSUB_API int csub_dyn_tangent_eig(csub_dyn *dyn, csub_real *lowest_eig, int *det_sign);

/**
 * Number of unstable directions of the system's tangent at the output state: the
 * negative eigenvalues of sym K_t = (K_t + K_tᵀ)/2 (K_t = ∂f/∂q, as in
 * csub_dyn_tangent_eig) less those at rest (the stress unknowns of the mixed form),
 * counted by Sylvester's law from the negative pivots of a MUMPS LDLᵀ, exact at any size.
 * For a full shell system the skew part ω̇ M S drops out, so this counts the negative
 * eigenvalues of K(q) + ω² S M S, the full-model counterpart of the reduced tangent's
 * λ_1 < 0; the first call also factors the tangent at rest, one symbolic analysis per
 * system. Reduced systems: the number of negative λ of csub_dyn_tangent_eig's pencil
 * (dense dsygv; M̄ > 0, so by Sylvester's law the negative eigenvalues of sym K̄).
 * @param n_unstable  receives the count (−1 on failure)
 * @return CSUB_OK; CSUB_EUNAVAIL (a structurally unsymmetric pattern); CSUB_EINVAL (not
 *         initialized); CSUB_ENOMEM; CSUB_ESOLVER. The integration state is unchanged.
 */
CSUB_API int csub_dyn_tangent_unstable(csub_dyn *dyn, csub_index *n_unstable);

/** Integration counters so far. */
CSUB_API void csub_dyn_get_stats(const csub_dyn *dyn, csub_dyn_stats *stats);

/**
 * The residual F(t, y, y') (2n + 1 values) exactly as IDA sees it.
 * @return CSUB_OK; CSUB_ERECOVERABLE (bad state); CSUB_EINVAL
 */
CSUB_API int csub_dyn_residual(csub_dyn *dyn, csub_real t, const csub_real *y, const csub_real *yp,
                               csub_real *F);

/**
 * The iteration matrix J = dF/dy + c_j dF/dy' at (t, y, y') in the system's fixed
 * CSC pattern, as IDA sees it (for tests). *J points to storage owned by dyn,
 * valid until the next call or csub_dyn_free.
 * The row of w_hub holds only c_j (its coupling to the other unknowns is left
 * out: an inexact Newton step for a variable that feeds back into nothing).
 * @return CSUB_OK; CSUB_ERECOVERABLE (bad state); CSUB_EINVAL
 */
CSUB_API int csub_dyn_jacobian(csub_dyn *dyn, csub_real t, const csub_real *y, const csub_real *yp,
                               csub_real c_j, const csub_sparse **J);

/**
 * Relative equilibrium in the frame spinning at the constant rate ψ'(t) of the
 * law at time t (ψ'' taken as 0): solves f_int(q) + S(Ω) M (Hξ + S(Ω) q) = f_ext
 * for q by Newton's method with KLU on the system's own Jacobian (c_j = 0):
 * centrifugal stretching and stiffening, no velocity in the frame.
 * @param q in: start (n values, e.g. zeros); out: the steady state
 * @return CSUB_OK; CSUB_ECONV (30 iterations without ‖Δq‖∞ ≤ 1e-12 (1 + ‖q‖∞));
 *         CSUB_ESINGULAR; CSUB_ENOMEM
 */
CSUB_API int csub_dyn_steady_state(csub_dyn *dyn, csub_real t, csub_real *q);

#ifdef __cplusplus
}
#endif
#endif
