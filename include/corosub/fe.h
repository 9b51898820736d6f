/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file fe.h
 * @brief Finite-element model of one substructure: dofs, constraints, assembly, studies.
 *
 * A model joins a mesh, one element family (e.g. "shell_mixed", "beam_mixed")
 * and one section, then collects constraints, rigid cross-sections, point
 * masses and loads, and is frozen by csub_fe_model_finalize(). After that the
 * unknown vector z (seed Eq. 12) is fixed:
 *
 *   z = [free node dofs | reference-node dofs | element stress unknowns]
 *
 * (the order inside z is an implementation detail: use csub_fe_dof_index()).
 * Node dofs are ux uy uz [m] and rx ry rz [rad] in GLOBAL axes; stress
 * unknowns are the element resultants of the mixed Hellinger–Reissner form
 * (membrane forces [N/m] for shells, axial force [N] for beams).
 *
 * The strain energy is W(z) = ½ zᵀA_lin z + ⅙ zᵀA1(z) z (seed Eq. 12), so
 * f_int(z) = A_lin z + ½A1(z) z (Eq. 13) and K(z) = A_lin + A1(z) (Eq. 15).
 * All loads are collected into ONE reference load vector p; the static
 * residual is R(z, λ) = f_int(z) − λ p.
 *
 * Points: mesh nodes are numbered 0..n_nodes-1; each rigid cross-section
 * adds a reference node numbered n_nodes + k (k = 0, 1, ...). Constraints,
 * masses and loads take such point numbers.
 *
 * Matrices live in the model's one CSC pattern (computed once at finalize,
 * both triangles stored, all diagonal entries present): make a csub_sparse
 * with csub_fe_matrix_create() and refill it as often as needed; the raw
 * arrays are available through csub_fe_pattern() (e.g. for a SUNSparseMatrix).
 *
 * Thread safety: a model holds its element workspaces, so calls on the same
 * model must not run concurrently.
 */
#ifndef COROSUB_FE_H
#define COROSUB_FE_H

#include "corosub/core.h"
#include "corosub/factor.h"
#include "corosub/sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct csub_fe_model csub_fe_model;
struct csub_mesh;

/** Material and section data (SI units); mirrors the element families' needs. */
typedef struct csub_fe_section {
  csub_real young;        /**< E [Pa] */
  csub_real poisson;      /**< nu [-] */
  csub_real density;      /**< rho [kg/m^3] */
  csub_real thickness;    /**< shell thickness t [m] */
  csub_real drill_factor; /**< shell drilling stabilisation (dimensionless); 0 = family default */
  csub_real area;         /**< beam: A [m^2] */
  csub_real iy, iz;       /**< beam: second moments about local y, z [m^4] */
  csub_real torsion_j;    /**< beam: torsion constant [m^4] */
  csub_real shear_area_y, shear_area_z; /**< beam: 0 = Euler–Bernoulli */
  csub_real orientation[3];             /**< beam: vector in the local x-y plane (global axes) */
} csub_fe_section;

/** Dof bits for constraints (node dofs in global axes). */
enum csub_fe_dof_bits {
  CSUB_FE_UX = 1,
  CSUB_FE_UY = 2,
  CSUB_FE_UZ = 4,
  CSUB_FE_RX = 8,
  CSUB_FE_RY = 16,
  CSUB_FE_RZ = 32,
  CSUB_FE_ALL = 63
};

/** Value of csub_fe_dof_index() for a dof that is not an unknown. */
#define CSUB_FE_ELIMINATED (-1)
/** Value of csub_fe_dof_index() for a dof that follows a reference node (rigid section). */
#define CSUB_FE_SLAVE (-2)

/** Unknown counts by kind (valid after finalize). */
typedef struct csub_fe_counts {
  csub_index total;        /**< length of z */
  csub_index displacement; /**< translational unknowns (nodes and reference nodes) */
  csub_index rotation;     /**< rotational unknowns */
  csub_index stress;       /**< element stress unknowns */
  csub_index eliminated;   /**< clamped / symmetry dofs removed from z */
  csub_index slave;        /**< node dofs expressed through reference nodes */
} csub_fe_counts;

/* ---------------------------------------------------------------- create */

/**
 * Create a model from a mesh (the mesh is copied; it may be freed afterwards).
 * @param ctx     context for errors (not owned; must outlive the model)
 * @param mesh    shell or beam mesh
 * @param kind    element family name: "shell_mixed" (4-node) or "beam_mixed" (2-node)
 * @param section material and section data (copied)
 * @param out     receives the new model; NULL on failure
 * @return CSUB_OK, CSUB_EINVAL (NULL argument), CSUB_ENOTFOUND (unknown kind),
 *         CSUB_EINPUT (mesh element size does not match the family), CSUB_ENOMEM.
 */
CSUB_API int csub_fe_model_create(csub_context *ctx, const struct csub_mesh *mesh, const char *kind,
                                  const csub_fe_section *section, csub_fe_model **out);

/**
 * Create a model from plain arrays (copied).
 * @param X     node coordinates [m], n_nodes x 3, row per node
 * @param conn  element connectivity, n_elem x nodes_per_elem, 0-based node numbers
 * Other arguments and returns as csub_fe_model_create().
 */
CSUB_API int csub_fe_model_create_arrays(csub_context *ctx, csub_index n_nodes, const csub_real *X,
                                         csub_index n_elem, int nodes_per_elem,
                                         const csub_index *conn, const char *kind,
                                         const csub_fe_section *section, csub_fe_model **out);

/** Free a model and set *model to NULL; accepts NULL and *model == NULL. */
CSUB_API void csub_fe_model_free(csub_fe_model **model);

/* --------------------------------------- constraints, masses and loads
 * All return CSUB_OK, CSUB_EINVAL (after finalize, NULL, or a point out of
 * range), CSUB_EINPUT (inconsistent request) or CSUB_ENOMEM; on failure the
 * model is unchanged. */

/**
 * Rigid cross-section (linearized, moderate rotations): every listed mesh node i
 * follows a new reference node r with u_i = u_r + θ_r × (X_i − X_r), θ_i = θ_r.
 * The reference node's 6 dofs become unknowns instead of the slaves' dofs.
 * @param nodes   mesh nodes (each may belong to at most one section)
 * @param X_ref   reference point [m] (e.g. the centre of the cross-section)
 * @param point   receives the reference node's point number (n_nodes + k)
 */
CSUB_API int csub_fe_add_rigid_section(csub_fe_model *model, const csub_index *nodes, csub_index n,
                                       const csub_real X_ref[3], csub_index *point);

/** Clamp the dofs in `dofs` (csub_fe_dof_bits) of each listed point (node or
 *  reference node). A clamp on a slave of a rigid section is applied to its
 *  reference node at finalize (exact for a symmetry plane through the reference point). */
CSUB_API int csub_fe_clamp(csub_fe_model *model, const csub_index *points, csub_index n,
                           unsigned dofs);

/** Symmetry plane with normal along global axis `normal_axis` (0 x, 1 y, 2 z):
 *  fixes the normal displacement and the two rotations about the in-plane axes
 *  (z = 0: uz, rx, ry). */
CSUB_API int csub_fe_symmetry_plane(csub_fe_model *model, const csub_index *points, csub_index n,
                                    int normal_axis);

/** Point mass [kg] with optional rotary inertia (diagonal, global axes) [kg m^2]
 *  on a point; `inertia` may be NULL. A mass on a slave node acts through its
 *  reference node (it gains the rigid-body coupling). */
CSUB_API int csub_fe_add_point_mass(csub_fe_model *model, csub_index point, csub_real mass,
                                    const csub_real inertia[3]);

/** Nodal load on a point: force [N] (load[0..2]) and moment [N m] (load[3..5]), global axes. */
CSUB_API int csub_fe_add_nodal_load(csub_fe_model *model, csub_index point,
                                    const csub_real load[6]);

/** Force distributed over a node set: `per_node[0..5]` (force [N], moment [N m])
 *  is added at every listed point. */
CSUB_API int csub_fe_add_node_set_load(csub_fe_model *model, const csub_index *points, csub_index n,
                                       const csub_real per_node[6]);

/** Uniform traction q [N/m^2] in global axes on shell elements (e.g. a weight
 *  per unit area), consistent nodal loads ∫ N_i q dA over the bilinear surface.
 *  @param elems listed elements, or NULL for all; n ignored if elems is NULL. */
CSUB_API int csub_fe_add_surface_traction(csub_fe_model *model, const csub_index *elems,
                                          csub_index n, const csub_real q[3]);

/** Uniform pressure p [N/m^2] on shell elements along the element normal
 *  n = ∂x/∂ξ × ∂x/∂η (node order 0-1-2-3 counter-clockwise about n); consistent
 *  nodal loads on the reference geometry (no follower terms). */
CSUB_API int csub_fe_add_pressure(csub_fe_model *model, const csub_index *elems, csub_index n,
                                  csub_real p);

/** Uniform FOLLOWER pressure p [N/m^2] on shell elements: it acts along the normal
 *  n = x_ξ × x_η of the DEFORMED surface x = X + u (same sign convention as
 *  csub_fe_add_pressure; rotations do not enter). Its reference-geometry nodal loads
 *  are part of the reference load vector p; csub_fe_solve_static adds the change
 *  λ(f_p(z) − f_p(0)) and its load stiffness, csub_fe_buckle the load stiffness at
 *  the reference state. Calls accumulate per element; dead and follower pressure may
 *  be mixed. @param elems listed elements, or NULL for all; n ignored if elems is NULL.
 *  @return as the other loads; CSUB_EINPUT also for a non-finite p or a beam model. */
CSUB_API int csub_fe_add_follower_pressure(csub_fe_model *model, const csub_index *elems,
                                           csub_index n, csub_real p);

/** Kind of element mass matrix assembled at finalize. */
typedef enum csub_fe_mass_kind {
  CSUB_FE_MASS_CONSISTENT = 0, /**< ∫ρ NᵀN (default) */
  CSUB_FE_MASS_LUMPED = 1      /**< diagonal: shell row sums, beam HRZ-type (see docs/fe.md);
                                    total mass and rigid-body inertia are those of the consistent matrix */
} csub_fe_mass_kind;

/** Choose the element mass matrix (before finalize; consistent is the default).
 *  Point masses are added unchanged in either case.
 *  @return CSUB_OK, CSUB_EINVAL (NULL model, after finalize, or an unknown kind);
 *          on failure the model is unchanged. */
CSUB_API int csub_fe_set_mass_kind(csub_fe_model *model, csub_fe_mass_kind kind);

/** Backend of the model's sparse factorizations (linear statics, modes, buckling, and the
 *  studies built on the model: path, reduce, stiffness) [CSUB_FACTOR_AUTO, factor.h].
 *  May be set at any time. @return CSUB_OK, CSUB_EINVAL (NULL model, unknown backend) */
CSUB_API int csub_fe_set_factorization(csub_fe_model *model, csub_factor_backend backend);
/** The backend set by csub_fe_set_factorization (AUTO for NULL). */
CSUB_API csub_factor_backend csub_fe_factorization(const csub_fe_model *model);

/**
 * Freeze the model: number the unknowns, compute the one sparse pattern, the
 * element scatter maps and workspaces, A_lin, the mass matrix and the load vector.
 * @return CSUB_OK, CSUB_EINPUT (conflicting constraints, degenerate element:
 *         the message names it), CSUB_ENOMEM. On failure the model may only be freed.
 */
CSUB_API int csub_fe_model_finalize(csub_fe_model *model);

/* ------------------------------------------------------------ accessors */

CSUB_API csub_index csub_fe_n_nodes(const csub_fe_model *model);
CSUB_API csub_index csub_fe_n_elements(const csub_fe_model *model);
/** Number of points (mesh nodes + reference nodes). */
CSUB_API csub_index csub_fe_n_points(const csub_fe_model *model);
/** Length of z (0 before finalize). */
CSUB_API csub_index csub_fe_n_unknowns(const csub_fe_model *model);
/** Unknown counts by kind; CSUB_EINVAL before finalize. */
CSUB_API int csub_fe_counts_get(const csub_fe_model *model, csub_fe_counts *counts);
/** Index in z of dof `dof` (0..5 = ux..rz) of `point`, or CSUB_FE_ELIMINATED /
 *  CSUB_FE_SLAVE; CSUB_FE_ELIMINATED also for bad arguments. */
CSUB_API csub_index csub_fe_dof_index(const csub_fe_model *model, csub_index point, int dof);
/** Index in z of stress unknown k of element e (−1 for bad arguments). */
CSUB_API csub_index csub_fe_stress_index(const csub_fe_model *model, csub_index elem, int k);
/** Reference coordinates [m] of a point (3 values). */
CSUB_API int csub_fe_point_coords(const csub_fe_model *model, csub_index point, csub_real X[3]);
/** Copy the reference load vector p (length n_unknowns). */
CSUB_API int csub_fe_load_vector(const csub_fe_model *model, csub_real *p);

/** The CSC pattern (n_unknowns columns): *colptr has n+1 entries, *rowind nnz
 *  entries, rows sorted in each column. Pointers valid for the model's life. */
CSUB_API int csub_fe_pattern(const csub_fe_model *model, csub_index *nnz, const csub_index **colptr,
                             const csub_index **rowind);

/* ------------------------------------------------------------- assembly
 * z, f have n_unknowns entries; matrices must come from csub_fe_matrix_create
 * (their values are overwritten). Return CSUB_OK, CSUB_EINVAL (not finalized,
 * NULL, or a matrix of another pattern), or CSUB_ERECOVERABLE for a bad state
 * (non-finite values, a kernel refusing the state); outputs are then
 * unspecified. Nothing is allocated. */

/** New matrix with the model's pattern and zero values (free with csub_sparse_free).
 *  @return CSUB_OK, CSUB_EINVAL (not finalized), CSUB_ENOMEM. */
CSUB_API int csub_fe_matrix_create(const csub_fe_model *model, csub_sparse **out);

/** f = f_int(z) = A_lin z + ½A1(z) z (seed Eq. 13). Units: N, N m, and for the
 *  stress rows the conjugate strain measures. */
CSUB_API int csub_fe_internal_force(csub_fe_model *model, const csub_real *z, csub_real *f);

/**
 * Split the element loop of forces and tangents over two threads (threads ≥ 2): the
 * second half of the elements runs on a worker thread with its own workspaces and
 * outputs, added afterwards (results independent of timing; they differ from one
 * thread's only by the order of the additions). Call after finalize, once; threads < 2
 * leaves the model as it is. The model must then be used from one thread at a time.
 * @return CSUB_OK (also when no thread could be started: the loop stays serial);
 *         CSUB_EINVAL (not finalized); CSUB_ENOMEM
 */
CSUB_API int csub_fe_set_threads(csub_fe_model *model, int threads);
/** K = A_lin + A1(z) (seed Eq. 15). */
CSUB_API int csub_fe_tangent(csub_fe_model *model, const csub_real *z, csub_sparse *K);
/** As csub_fe_tangent, into nnz values in pattern order (e.g. SUNSparseMatrix data). */
CSUB_API int csub_fe_tangent_values(csub_fe_model *model, const csub_real *z, csub_real *K);
/** A_lin. */
CSUB_API int csub_fe_linear_matrix(const csub_fe_model *model, csub_sparse *K);
/** A1(z) alone; used for linear buckling. */
CSUB_API int csub_fe_cubic_matrix(csub_fe_model *model, const csub_real *z, csub_sparse *A1);
/** Mass matrix (consistent or lumped, csub_fe_set_mass_kind) with point masses
 *  [kg, kg m^2]; zero rows for stress unknowns. */
CSUB_API int csub_fe_mass(const csub_fe_model *model, csub_sparse *M);
/** Follower pressure forces f_p(z) at state z (λ = 1), n_unknowns entries [N, N m]
 *  (zero if the model has no follower pressure). f_p(0) is their part of p. */
CSUB_API int csub_fe_follower_force(csub_fe_model *model, const csub_real *z, csub_real *f);
/** Load stiffness K_L = ∂f_p/∂z at z (λ = 1) into KL: NOT symmetric in general (the
 *  antisymmetric part integrates to boundary terms of the loaded surface, so it vanishes
 *  on a closed surface or one whose edges are held suitably). The static tangent of
 *  R = f_int − λ(p + f_p(z) − f_p(0)) is A_lin + A1(z) − λ K_L(z). */
CSUB_API int csub_fe_load_stiffness(csub_fe_model *model, const csub_real *z, csub_sparse *KL);
/** Strain energy W(z) = ½zᵀA_lin z + ⅙zᵀA1(z)z [J] (seed Eq. 12). */
CSUB_API int csub_fe_energy(csub_fe_model *model, const csub_real *z, csub_real *W);

/** Nodal displacements and rotations of every point (n_points x 6, row per point,
 *  global axes) from z, slaves included, eliminated dofs 0. */
CSUB_API int csub_fe_expand(const csub_fe_model *model, const csub_real *z, csub_real *u);
/** Value of dof `dof` (0..5) of `point` in state z (slaves included). */
CSUB_API csub_real csub_fe_point_value(const csub_fe_model *model, const csub_real *z,
                                       csub_index point, int dof);

/** Number of element output fields (0 if the family has none). */
CSUB_API int csub_fe_n_outputs(const csub_fe_model *model);
/** Name (with unit) of output field i, or NULL. */
CSUB_API const char *csub_fe_output_name(const csub_fe_model *model, int i);
/** Element output fields (membrane forces, moments...) from z: n_elements x
 *  n_outputs, row per element. CSUB_EUNAVAIL if the family has none. */
CSUB_API int csub_fe_element_output(csub_fe_model *model, const csub_real *z, csub_real *out);
/** The axes element e's outputs refer to (rows e1, e2, e3 in global components; for
 *  shells e3 is the normal and e1 the bisector of the diagonals, for a rectangle the
 *  direction of its first edge). CSUB_EUNAVAIL for a family without (beams). */
CSUB_API int csub_fe_element_axes(const csub_fe_model *model, csub_index e, csub_real axes[9]);

/* -------------------------------------------------------------- studies */

/**
 * Linear statics A_lin z = λ p (KLU, one symbolic analysis per call).
 * @param lambda load factor on the reference load vector
 * @param z      output, n_unknowns
 * @return CSUB_OK, CSUB_ESINGULAR (mechanism: missing supports), CSUB_ENOMEM.
 */
CSUB_API int csub_fe_solve_linear(csub_fe_model *model, csub_real lambda, csub_real *z);

/** Options of csub_fe_solve_static (zero fields take the default in brackets). */
typedef struct csub_fe_static_options {
  int n_steps;      /**< equal load steps from the start state to λ [10] */
  int max_iters;    /**< Newton iterations per step [50] */
  csub_real ftol;   /**< scaled residual tolerance ‖R‖∞/(‖λp‖∞ + 1e-300) [1e-9] */
  int line_search;  /**< 1: KINSOL line search (KIN_LINESEARCH); 0: full Newton steps,
                             a failed step is cut instead [0]. The line search took many
                             short steps on the mixed problem in our tests, hence the default. */
  int max_halvings; /**< a failed step is retried with half the increment this often [6] */
} csub_fe_static_options;

/** Statistics of csub_fe_solve_static. */
typedef struct csub_fe_static_stats {
  int steps;           /**< load steps completed (including retried halves) */
  long newton_iters;   /**< total nonlinear iterations */
  long residual_evals; /**< total residual evaluations */
  csub_real lambda;    /**< load factor reached */
  csub_real fnorm;     /**< final scaled residual norm (KINSOL's) */
  int kinsol_flag;     /**< last KINSOL return flag */
} csub_fe_static_stats;

/**
 * Nonlinear statics f_int(z) = λ (p + f_p(z) − f_p(0)) (f_p: follower pressure forces,
 * csub_fe_follower_force; tangent A_lin + A1(z) − λK_L(z)) with KINSOL (exact Newton, optional line search,
 * sparse KLU on the tangent) in load steps from λ = 0 and the state in z; a failed
 * step is retried with half the increment. Convergence: ‖D_F R‖∞ ≤ ftol with
 * D_F = 1/(sqrt|A_lin,ii|·r0), r0 = max_i |λ p_i|/sqrt|A_lin,ii| (energy scaling that
 * makes force rows and stress (compatibility) rows comparable).
 * @param z      in: start state at λ = 0 (usually zeros); out: state at the last
 *               converged load factor (stats->lambda)
 * @param opts   may be NULL (defaults); @param stats may be NULL
 * @return CSUB_OK, CSUB_ECONV (a step failed after all halvings: the message
 *         gives the load step, λ, the residual norm and KINSOL's message),
 *         CSUB_ESOLVER, CSUB_ENOMEM.
 */
CSUB_API int csub_fe_solve_static(csub_fe_model *model, csub_real lambda,
                                  const csub_fe_static_options *opts, csub_real *z,
                                  csub_fe_static_stats *stats);

/**
 * Lowest natural frequencies: A_lin x = ω² M x by ARPACK shift-invert about
 * σ = (2π shift_hz)²·sign(shift_hz) (use a small negative shift for free
 * structures). Stress unknowns are massless (their rows of M are zero).
 * @param n_modes number requested (1 <= n_modes < n_unknowns / 2)
 * @param freq_hz output, n_modes natural frequencies [Hz], ascending (a
 *                slightly negative ω² is reported as a negative frequency)
 * @param shapes  output or NULL: n_unknowns x n_modes, column per mode, M-normalised
 * @return CSUB_OK, CSUB_ESINGULAR (shift on an eigenvalue), CSUB_ECONV, CSUB_ENOMEM.
 */
CSUB_API int csub_fe_modes(csub_fe_model *model, int n_modes, csub_real shift_hz,
                           csub_real *freq_hz, csub_real *shapes);

/** Class of a mode shape of a tube along the global x axis (mesh convention). */
typedef enum csub_fe_mode_kind {
  CSUB_FE_MODE_BENDING_XY = 0, /**< rigid cross-sections, bending in the x–y plane */
  CSUB_FE_MODE_BENDING_XZ,     /**< rigid cross-sections, bending in the x–z plane */
  CSUB_FE_MODE_TORSION,        /**< rigid cross-sections twisting about x */
  CSUB_FE_MODE_AXIAL,          /**< rigid cross-sections moving along x */
  CSUB_FE_MODE_SECTION         /**< cross-section deformation, wave number n (2 = ovalization) */
} csub_fe_mode_kind;

typedef struct csub_fe_mode_class {
  csub_fe_mode_kind kind;
  int wave_number; /**< dominant circumferential wave number n (0 breathing, 1 beam-like, 2 ovalization...) */
  csub_real share; /**< fraction (0..1) of the shape's squared amplitude in the chosen class */
  char label[32];  /**< e.g. "bending_xy", "torsion", "section_n2_ovalization" */
} csub_fe_mode_class;

/** Classify a mode shape (n_unknowns) of a tube-like mesh from the circumferential
 *  Fourier content of the axial, radial and tangential displacements.
 *  @return CSUB_OK; CSUB_EUNAVAIL when the mesh is not a tube (a node on the x axis): the
 *          classes do not apply, and no error is reported (callers write "unclassified");
 *          CSUB_EINVAL; CSUB_ENOMEM. */
CSUB_API int csub_fe_mode_classify(const csub_fe_model *model, const csub_real *shape,
                                   csub_fe_mode_class *out);

/**
 * Linear buckling about the linear prestress state: (A_lin + λ (A1(z0) − K_L(0))) x = 0
 * with z0 the linear solution at the reference load (λ = 1) and K_L the load stiffness
 * of follower pressures (zero without), by shift-invert Arnoldi on
 * A_lin⁻¹(A1(z0) − K_L) (A_lin, A1 symmetric and indefinite in the mixed form; K_L
 * may be non-symmetric).
 * @param n       number of load factors requested
 * @param factors output: the n real load factors of smallest magnitude, sorted by
 *                |λ| (negative = buckling under the reversed load)
 * @param shapes  output or NULL: n_unknowns x n, column per mode
 * @return CSUB_OK, CSUB_ESINGULAR, CSUB_ECONV, CSUB_ENOMEM.
 */
CSUB_API int csub_fe_buckle(csub_fe_model *model, int n, csub_real *factors, csub_real *shapes);

#ifdef __cplusplus
}
#endif
#endif
