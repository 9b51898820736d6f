/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file rigid.h
 * @brief Rigid multibody dynamics on R³ × SO(3): bodies, joints, springs, integrated
 *        with SUNDIALS IDA and a sparse KLU Jacobian (docs/rigid.md).
 *
 * Each body b has a centre of mass x_b (global axes, m), an orientation
 * R_b = R_ref,b · exp(θ̃_b) (body → global; so3.h conventions: row-major 3×3),
 * a COM velocity v_b = ẋ_b (global, m/s) and a left-invariant (body-frame)
 * angular velocity Ω_b = T(θ_b) θ̇_b (rad/s). The equations of motion are
 * Newton–Euler with the constraint forces −Gᵀλ,
 *
 *     m v̇ = f − G_vᵀ λ,      J Ω̇ + Ω × JΩ = τ − G_Ωᵀ λ,
 *
 * and the constraints enter in the stabilized index-2 form of
 * Gear–Gupta–Leimkuhler: g(q) = 0 and G(q) w = 0 with a second multiplier μ in
 * the kinematic equations ẋ = v − G_vᵀ μ, T(θ)θ̇ = Ω − G_Ωᵀ μ (μ = 0 on the exact
 * solution). λ and μ are algebraic variables kept out of IDA's error test.
 * A chart is re-based (R_ref ← R_ref exp(θ̃), θ ← 0) after any step that leaves
 * |θ| above `rebase_angle`; IDA is then re-initialised from the same state.
 *
 * Workflow: csub_rigid_create → add bodies, joints, springs → csub_rigid_init
 * (layout, Jacobian pattern, consistent initial conditions, IDA) →
 * csub_rigid_advance as often as needed → outputs → csub_rigid_free.
 *
 * Units: SI throughout. Thread safety: one thread per object.
 */
#ifndef COROSUB_RIGID_H
#define COROSUB_RIGID_H

#include "corosub/core.h"
#include "corosub/sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque rigid multibody system with its integrator. */
typedef struct csub_rigid csub_rigid;

/** Body index standing for the fixed ground in joint and spring descriptions. */
#define CSUB_RIGID_GROUND (-1)

/** A rigid body: inertia data, initial state and constant applied loads. */
typedef struct csub_rigid_body_desc {
  csub_real mass;             /**< mass m > 0 [kg] */
  csub_real inertia[9];       /**< inertia tensor about the COM in body axes, symmetric
                                   positive definite, row-major [kg m²] */
  csub_real position[3];      /**< initial COM position x, global [m] */
  csub_real rotation[9];      /**< initial orientation R (body → global), row-major,
                                   orthogonal with det 1 (re-orthonormalized at add) */
  csub_real velocity[3];      /**< initial COM velocity, global [m/s] */
  csub_real omega[3];         /**< initial angular velocity Ω, BODY axes [rad/s] */
  csub_real force[3];         /**< constant force at the COM, global [N] */
  csub_real torque_global[3]; /**< constant torque, global axes [N m] */
  csub_real torque_body[3];   /**< constant follower torque, body axes [N m] */
} csub_rigid_body_desc;

/** Joint kinds (rows of g each adds). */
typedef enum csub_rigid_joint_kind {
  CSUB_RIGID_CLAMP = 0,          /**< 6 rows: points coincide, relative rotation frozen */
  CSUB_RIGID_REVOLUTE = 1,       /**< 5 rows: points coincide, axes stay parallel */
  CSUB_RIGID_SPHERICAL = 2,      /**< 3 rows: points coincide */
  CSUB_RIGID_PLANAR_REVOLUTE = 3 /**< 2 rows: points coincide in the plane normal to the
                                      axis (fixed in body a); for closing loops of planar
                                      mechanisms whose out-of-plane motion is already held */
} csub_rigid_joint_kind;

/**
 * A joint between body_a and body_b (or CSUB_RIGID_GROUND), given in the
 * configuration at the time it is added: the body-fixed data are computed
 * from the bodies' current poses, so the joint is satisfied there exactly.
 */
typedef struct csub_rigid_joint_desc {
  csub_rigid_joint_kind kind;
  csub_index body_a;  /**< first body (not ground) */
  csub_index body_b;  /**< second body or CSUB_RIGID_GROUND */
  csub_real point[3]; /**< joint point, global [m] */
  csub_real axis[3];  /**< joint axis, global (revolute, planar revolute; normalized) [-] */
} csub_rigid_joint_desc;

/**
 * A linear spring–damper along the line between two body points (or a body
 * point and a ground point): force magnitude k (L − L0) + c L̇, L the distance.
 */
typedef struct csub_rigid_spring_desc {
  csub_index body_a;     /**< first body (not ground) */
  csub_index body_b;     /**< second body or CSUB_RIGID_GROUND */
  csub_real point_a[3];  /**< attachment on body_a, global, at the current pose [m] */
  csub_real point_b[3];  /**< attachment on body_b (or the ground point), global [m] */
  csub_real stiffness;   /**< k ≥ 0 [N/m] */
  csub_real rest_length; /**< L0 [m]; negative = the current distance */
  csub_real damping;     /**< c ≥ 0 [N s/m] */
} csub_rigid_spring_desc;

/** Options (zero fields take the value in brackets). */
typedef struct csub_rigid_options {
  csub_real rtol;         /**< IDA relative tolerance [1e-8] */
  csub_real atol;         /**< IDA absolute tolerance on x, θ, v, Ω [1e-10] */
  csub_real rebase_angle; /**< chart re-basing threshold on |θ| [1 rad]; at most 3 */
  csub_real max_step;     /**< largest step [s], 0 = unlimited */
  long max_steps;         /**< steps per csub_rigid_advance call [1000000] */
  int max_order;          /**< largest BDF order [5] */
  csub_real gravity[3];   /**< gravitational acceleration, global [m/s²] */
  csub_real ic_tol;       /**< tolerance of the initial projection on |g|, |G w| [1e-13 m] */
} csub_rigid_options;

/** Counters of a run (since csub_rigid_init). */
typedef struct csub_rigid_stats {
  long steps, residual_evals, jacobian_evals, newton_iters, error_test_fails, newton_fails;
  long rebases;             /**< chart re-basings (IDA re-initialisations) */
  long klu_factor;          /**< fresh KLU factorizations */
  long klu_refactor;        /**< KLU refactorizations with the old pivots */
  long ic_projection_iters; /**< Gauss–Newton iterations of the initial position projection */
} csub_rigid_stats;

/**
 * Create an empty system.
 * @param ctx   context for errors (may be NULL); must outlive the object
 * @param opts  options (NULL = all defaults); copied
 * @param out   receives the system (NULL on failure)
 * @return CSUB_OK, CSUB_EINVAL (out NULL, negative tolerances), CSUB_ENOMEM
 */
CSUB_API int csub_rigid_create(csub_context *ctx, const csub_rigid_options *opts, csub_rigid **out);

/** Free the system (IDA, KLU, all arrays) and set *sys to NULL; accepts NULL. */
CSUB_API void csub_rigid_free(csub_rigid **sys);

/**
 * Add a body (before csub_rigid_init).
 * @param id  receives the body index 0, 1, ... (may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (mass ≤ 0, inertia not symmetric positive definite,
 *         rotation not orthogonal to 1e-6, non-finite data); CSUB_EINVAL (already
 *         initialised); CSUB_ENOMEM. Nothing is added on failure.
 */
CSUB_API int csub_rigid_add_body(csub_rigid *sys, const csub_rigid_body_desc *desc, csub_index *id);

/**
 * Add a joint (before csub_rigid_init), in the bodies' current poses.
 * @param id  receives the joint index (may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (unknown kind or body, body_a == body_b, zero axis);
 *         CSUB_EINVAL (already initialised); CSUB_ENOMEM. Nothing added on failure.
 */
CSUB_API int csub_rigid_add_joint(csub_rigid *sys, const csub_rigid_joint_desc *desc,
                                  csub_index *id);

/**
 * Add a spring–damper (before csub_rigid_init), in the bodies' current poses.
 * @return CSUB_OK; CSUB_EINPUT (unknown body, negative k or c, coincident points
 *         with L0 < 0); CSUB_EINVAL; CSUB_ENOMEM. Nothing added on failure.
 */
CSUB_API int csub_rigid_add_spring(csub_rigid *sys, const csub_rigid_spring_desc *desc,
                                   csub_index *id);

/**
 * Finish the set-up at time t0 [s]: state layout, the one CSC Jacobian pattern,
 * consistent initial conditions (positions projected onto g = 0 and velocities
 * onto G w = 0 by minimum-norm corrections, M-weighted for velocities; then
 * accelerations and λ from [M Gᵀ; G 0], μ = 0), and IDA.
 * @return CSUB_OK; CSUB_EINPUT (no body); CSUB_ESINGULAR (redundant constraints:
 *         G without full row rank); CSUB_ECONV (projection did not converge);
 *         CSUB_ESOLVER (IDA set-up); CSUB_ENOMEM; CSUB_EINVAL (called twice).
 *         On failure the system cannot be advanced; free it.
 */
CSUB_API int csub_rigid_init(csub_rigid *sys, csub_real t0);

/**
 * Integrate to time tout [s] (> current time); IDA steps exactly to tout.
 * @return CSUB_OK; CSUB_EINVAL (not initialised, tout not ahead); CSUB_ECONV
 *         (IDA error/convergence failures, too much work), CSUB_ESOLVER. On
 *         failure the state is IDA's last successful step (csub_rigid_time).
 */
CSUB_API int csub_rigid_advance(csub_rigid *sys, csub_real tout);

/** Current time of the state [s]. */
CSUB_API csub_real csub_rigid_time(const csub_rigid *sys);

/** Number of bodies / joints. */
CSUB_API csub_index csub_rigid_num_bodies(const csub_rigid *sys);
CSUB_API csub_index csub_rigid_num_joints(const csub_rigid *sys);

/**
 * State of body b: any output may be NULL.
 * @param x      COM position, global [m]
 * @param R      orientation, row-major (body → global)
 * @param v      COM velocity, global [m/s]
 * @param omega  angular velocity, BODY axes [rad/s]
 * @return CSUB_OK, CSUB_EINVAL (b out of range)
 */
CSUB_API int csub_rigid_body_state(const csub_rigid *sys, csub_index b, csub_real x[3],
                                   csub_real R[9], csub_real v[3], csub_real omega[3]);

/**
 * Reaction of joint j on its body_a, from the multipliers: the force F (global, N)
 * and the moment M about the joint point (global, N m) that the joint applies to
 * body_a (body_b receives −F, and −M about the same point). Valid after
 * csub_rigid_init (at the consistent initial state) and after each advance.
 * @return CSUB_OK, CSUB_EINVAL (j out of range or not initialised)
 */
CSUB_API int csub_rigid_joint_reaction(const csub_rigid *sys, csub_index j, csub_real F[3],
                                       csub_real M[3]);

/**
 * Energies: kinetic T = Σ ½ m v² + ½ Ωᵀ J Ω and potential V (springs ½k(L−L0)²,
 * gravity −m g·x, constant global forces −f·x) [J]. Either output may be NULL.
 */
CSUB_API void csub_rigid_energy(const csub_rigid *sys, csub_real *kinetic, csub_real *potential);

/**
 * Total linear momentum p = Σ m v and angular momentum about the global origin
 * L = Σ (x × m v + R J Ω), global [kg m/s, kg m²/s]. Either may be NULL.
 */
CSUB_API void csub_rigid_momentum(const csub_rigid *sys, csub_real p[3], csub_real L[3]);

/** Largest |g_i| [m or -] and |(G w)_i| of the current state (constraint drift). */
CSUB_API void csub_rigid_constraint_error(const csub_rigid *sys, csub_real *g_max,
                                          csub_real *gv_max);

/** Counters. Returns CSUB_OK or CSUB_EINVAL (not initialised). */
CSUB_API int csub_rigid_get_stats(const csub_rigid *sys, csub_rigid_stats *stats);

/* ---------------------------------------------------- for tests and tools */

/** Size of the DAE state y = [bodies (x, θ, v, Ω) × 12, λ (nc), μ (nc)]; 0 before init. */
CSUB_API csub_index csub_rigid_state_size(const csub_rigid *sys);

/**
 * Copy the current state: y, yp (each csub_rigid_state_size entries; may be NULL).
 * @return CSUB_OK, CSUB_EINVAL (not initialised)
 */
CSUB_API int csub_rigid_get_state(const csub_rigid *sys, csub_real *y, csub_real *yp);

/**
 * Residual F(t, y, y') of the DAE at any (y, y') in the CURRENT charts.
 * @return CSUB_OK; CSUB_ERECOVERABLE (non-finite or degenerate state, e.g. a
 *         spring of zero length); CSUB_EINVAL (not initialised)
 */
CSUB_API int csub_rigid_residual(csub_rigid *sys, csub_real t, const csub_real *y,
                                 const csub_real *yp, csub_real *F);

/**
 * Jacobian dF/dy + c_j dF/dy' at (t, y, y') into the system's fixed CSC
 * pattern; *J points to it (owned by the system, overwritten by later calls).
 * @return as csub_rigid_residual
 */
CSUB_API int csub_rigid_jacobian(csub_rigid *sys, csub_real t, const csub_real *y,
                                 const csub_real *yp, csub_real c_j, const csub_sparse **J);

/**
 * Write the integration state to `path` atomically (a temporary file in the same folder,
 * renamed when complete): t, y, y', the chart bases of every body, IDA's running counters
 * and n_extra caller values (e.g. output bookkeeping). Native binary, same machine kind.
 * @return CSUB_OK; CSUB_EINVAL (NULL, not initialised); CSUB_EIO (the message names the
 *         file; an earlier checkpoint at `path` is left intact); CSUB_ENOMEM.
 */
CSUB_API int csub_rigid_checkpoint_write(csub_rigid *sys, const char *path, const csub_real *extra,
                                         int n_extra);

/**
 * Continue from a checkpoint of the SAME system (built the same way, then csub_rigid_init):
 * restores t, y, y', chart bases and counters and re-initialises IDA there (IDAReInit:
 * order 1 with a quarter of the last step, so the continuation agrees with an
 * uninterrupted run to the tolerance, not bit for bit). Up to max_extra caller values go
 * to extra, their number to *n_extra (may be NULL).
 * @return CSUB_OK; CSUB_EINVAL (not initialised, NULL); CSUB_EIO (cannot open);
 *         CSUB_EINPUT (not a multibody checkpoint, another state size or body count, more
 *         than max_extra values, truncated): the system is unchanged; CSUB_ESOLVER.
 */
CSUB_API int csub_rigid_checkpoint_read(csub_rigid *sys, const char *path, csub_real *extra,
                                        int max_extra, int *n_extra);

/* ====================================================================================
 * FLEXIBLE BODIES: reduced elastic substructures on free frames (docs/rigid.md
 * "Flexible bodies", docs/dynamics.md "Free frames"). Implemented in src/dyn/flex/flex_*.c.
 *
 * A flexible body is a body whose pose (x, R) is the FRAME (Y_0, T_0) of a reduced
 * substructure (seed Eqs. 1–2): x = the frame origin (the frame interface's reference
 * point, NOT the centre of mass), R = frame → global. It carries the coordinates q of
 * the basis columns after the frame columns (constraint modes of the other interfaces,
 * then internal modes; the frame columns are clamped, the body carries the rigid
 * motion). With ξ = (v_0 = Rᵀẋ, Ω) the kinetic energy is the fe model's ½ wᵀ M w with the
 * corotated total velocity w = Γ ξ + P q̇ + S(Ω) P q (seed Eqs. 17–19, 22–23), the strain
 * energy the reduced W(q) of csub_reduced_energy. The frame equations are the
 * Euler–Poincaré equations of that Lagrangian (seed A16), docs/dynamics.md.
 * State per flexible body: the body's 12 entries (x, θ, v global, Ω body) plus q, q̇.
 * Interfaces attach to joints through their pose: frame pose ∘ the interface's rigid
 * motion u_I(q), exp(θ̃_I(q)).
 * ==================================================================================== */

/** Forward declarations (reduce.h, fe.h): a flexible body refers to them, not owned. */
struct csub_reduced;
struct csub_fe_model;

/** A time law: writes a value, its rate and its second rate at time t [s] into out[0..2]
 *  (an angle [rad] for drivers, a torque [N m] for torque laws: out[1], out[2] unused
 *  there). Returns 0 or a status (treated as a fatal error of the residual). */
typedef int (*csub_rigid_law_fn)(void *user, csub_real t, csub_real out[3]);

/** A flexible body. */
typedef struct csub_rigid_flex_desc {
  const struct csub_reduced *reduced; /**< basis with leading frame columns (csub_reduce_build on
                                           the fe model with the frame interface FREE); not owned,
                                           must outlive the system */
  struct csub_fe_model *fe;   /**< the finalized fe model it was built on (mass, points); not
                                    owned, must outlive the system */
  csub_real origin[3];        /**< frame origin in model coordinates: the frame interface's
                                    reference point [m] */
  csub_real position[3];      /**< initial frame origin, global [m] */
  csub_real rotation[9];      /**< initial frame orientation (frame → global), row-major */
  csub_real velocity[3];      /**< initial velocity of the frame origin, global [m/s] */
  csub_real omega[3];         /**< initial angular velocity of the frame, frame axes [rad/s] */
  const csub_real *q0;        /**< initial coordinates (n values; NULL = 0) [m, rad, -] */
  const csub_real *qdot0;     /**< initial rates (n values; NULL = 0) */
  csub_real hub_mass;         /**< extra rigid mass at the frame origin (a hub) ≥ 0 [kg] */
  csub_real hub_inertia[9];   /**< its inertia about the origin, frame axes, symmetric
                                    positive semi-definite [kg m²] */
  csub_real force[3];         /**< constant force at the frame origin, global [N] */
  csub_real torque_global[3]; /**< constant torque, global [N m] */
  csub_real torque_body[3];   /**< constant follower torque, frame axes [N m] */
  csub_real damping_alpha;    /**< Rayleigh damping of the elastic coordinates: the force
                                    (α M̄ + β Ā_lin) q̇ on the q rows, α ≥ 0 [1/s] (0: none) */
  csub_real damping_beta;     /**< β ≥ 0 [s]; Ā_lin = the reduced linear stiffness (frame
                                    clamped). Relative motion only: rigid motion is undamped */
} csub_rigid_flex_desc;

/**
 * Add a flexible body (before csub_rigid_init). It is also a body: its index serves in
 * csub_rigid_add_joint / add_spring (attached to the frame) and csub_rigid_body_state
 * (x = the frame origin). Gravity (csub_rigid_options.gravity) acts through the
 * potential −gᵀ(m x + R ν(q)), ν = the first mass moment about the frame origin (frame
 * axes, from the fe mass: the q-force is the prescribed-frame kind's body force PᵀMΓ_t g_0).
 * @param id receives the body index (may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (no basis or fe model, N of the basis differs from the fe
 *         model's, not exactly 6 frame columns (a symmetry half model cannot float), no
 *         elastic column, a massless coordinate (TIED stress columns), rotation not
 *         orthogonal, negative hub
 *         mass, non-finite data); CSUB_EINVAL (initialised); CSUB_ENOMEM. Nothing added
 *         on failure.
 */
CSUB_API int csub_rigid_add_flex_body(csub_rigid *sys, const csub_rigid_flex_desc *desc,
                                      csub_index *id);

/** A joint between two sides, each a body's frame or an interface of a flexible body. */
typedef struct csub_rigid_flex_joint_desc {
  csub_rigid_joint_kind kind; /**< CLAMP, REVOLUTE or SPHERICAL */
  csub_index body_a;          /**< first body (not ground) */
  csub_index point_a;         /**< fe point (interface reference node) of flexible body_a, or
                                   −1: body_a's frame itself */
  csub_index body_b;          /**< second body or CSUB_RIGID_GROUND */
  csub_index point_b;         /**< as point_a for body_b (−1 for a rigid body or the ground) */
  csub_real point[3];         /**< joint point, global, in the initial configuration [m] */
  csub_real axis[3];          /**< joint axis, global (revolute) */
} csub_rigid_flex_joint_desc;

/**
 * Add a joint on interfaces (before csub_rigid_init), in the initial configuration
 * (q0 of the flexible bodies). An interface's pose is x_I = x + R (X_I − O + u_I(q)),
 * R_I = R exp(θ̃_I(q)); its velocity is the exact time derivative, so g = 0 and G w = 0
 * are consistent (GGL index-2 form as the rigid joints).
 * @param id receives the joint index among the flexible joints (may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (kind, unknown body, point on a non-flexible body, point
 *         with a slave or eliminated translation, same side twice, zero axis);
 *         CSUB_EINVAL; CSUB_ENOMEM.
 */
CSUB_API int csub_rigid_add_flex_joint(csub_rigid *sys, const csub_rigid_flex_joint_desc *desc,
                                       csub_index *id);

/**
 * Prescribe the rotation angle of `body` about a GLOBAL axis relative to its initial
 * orientation: one rheonomic row g = sin(φ − ψ(t)) (φ the rotation angle about the axis
 * of a body-fixed direction normal to it). Combine with a revolute joint to ground about
 * the same axis; ψ(t0) must be 0 (the body starts at its initial orientation). The
 * reaction torque is csub_rigid_driver_torque.
 * @param law  ψ(t) [rad], ψ' [rad/s], ψ'' [rad/s²]
 * @param id   receives the joint index among the flexible joints (may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (unknown body, zero axis, NULL law); CSUB_EINVAL; CSUB_ENOMEM.
 */
CSUB_API int csub_rigid_add_driver(csub_rigid *sys, csub_index body, const csub_real axis[3],
                                   csub_rigid_law_fn law, void *user, csub_index *id);

/**
 * Apply the torque τ(t) a (GLOBAL axis a, τ = out[0] of the law [N m]) to `body` (any body).
 * @return CSUB_OK; CSUB_EINPUT (unknown body, zero axis, NULL law); CSUB_EINVAL; CSUB_ENOMEM.
 */
CSUB_API int csub_rigid_add_torque_law(csub_rigid *sys, csub_index body, const csub_real axis[3],
                                       csub_rigid_law_fn law, void *user);

/** Number of coordinates n of flexible body `body` (0 if not flexible). */
CSUB_API int csub_rigid_flex_size(const csub_rigid *sys, csub_index body);

/**
 * Coordinates q and rates q̇ (n values each, either may be NULL) of flexible body `body`
 * (the initial ones before csub_rigid_init).
 * @return CSUB_OK, CSUB_EINVAL (not a flexible body)
 */
CSUB_API int csub_rigid_flex_coords(const csub_rigid *sys, csub_index body, csub_real *q,
                                    csub_real *qdot);

/**
 * Displacement [m] and small rotation [rad] of fe point `point` of flexible body `body`
 * relative to its frame (frame axes; relative to the undeformed position in the frame),
 * from the rows of P: u[0..5] (0 for eliminated dofs).
 * @return CSUB_OK, CSUB_EINVAL (not a flexible body, point out of range, slave dof)
 */
CSUB_API int csub_rigid_flex_point(const csub_rigid *sys, csub_index body, csub_index point,
                                   csub_real u[6]);

/** Strain energy W of all flexible bodies [J] (also part of csub_rigid_energy's potential). */
CSUB_API csub_real csub_rigid_flex_strain(const csub_rigid *sys);

/**
 * Torque about its global axis that driver `id` applies to its body [N m] (from the
 * multiplier of the current state; the drive torque of a prescribed rotation).
 * @return CSUB_OK, CSUB_EINVAL (not a driver, not initialised)
 */
CSUB_API int csub_rigid_driver_torque(const csub_rigid *sys, csub_index id, csub_real *tau);

#ifdef __cplusplus
}
#endif
#endif
