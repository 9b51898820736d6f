/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file reduce.h
 * @brief Component mode synthesis of one substructure with static equilibrium
 *        modes (seed "Global Approximation", Eqs. 20–23; model 1 / model 2).
 *
 * A reduced substructure replaces the finite-element unknowns z (displacements
 * AND stress resultants of the mixed form, seed Eq. 12) by z = Ψ q (Eq. 20).
 * Every column ψ_i of Ψ is a full z vector, stress part included, so the cubic
 * strain energy stays cubic in q (Eq. 21):
 *
 *   W(q) = ½ qᵀ Ā_lin q + ⅙ Σ_ijk T_ijk q_i q_j q_k,
 *   Ā_lin = Ψᵀ A_lin Ψ,   T_ijk = ψ_iᵀ A1(ψ_j) ψ_k   (A1 is linear in z),
 *   f̄(q) = Ā_lin q + ½ B(q) q,   K̄(q) = Ā_lin + B(q),   B(q) = Σ_j q_j T_·j·,
 *
 * so force and tangent cost O(n³) for n modes, independent of the mesh.
 *
 * Column order of Ψ (the convention the dynamics room relies on):
 *   1. FRAME modes (CSUB_MODE_FRAME): the rigid-body fields Γ of the first
 *      interface (the substructure's moving frame): unit translation along
 *      global x, y, z and unit (linearized) rotation about global x, y, z
 *      through the frame interface's reference point, for each of those six
 *      dofs that is an unknown of the fe model (3 with a symmetry plane, 0 if
 *      the frame is clamped in the fe model). Γ has no strain (A_lin Γ = 0),
 *      so these columns carry only inertia: Ā_lin and T vanish on them to
 *      round-off, and a dynamics model that rides the frame keeps q_frame = 0
 *      (the frame interface clamped) and gets the frame's motion through the
 *      rigid coupling blocks of M̄. Together with (2) they span exactly the
 *      seed's 12 unit displacement/rotation modes of both end sections.
 *   2. CONSTRAINT modes (CSUB_MODE_CONSTRAINT): for each unknown dof of the
 *      other interfaces' reference nodes, unit value of that dof with all
 *      other interface dofs held at zero (static condensation of A_lin with
 *      KLU). Their coordinates are the interfaces' relative displacements
 *      c_i [m] and rotations Θ_rel,i [rad] of the seed.
 *   3. INTERNAL modes, zero on every interface dof: fixed-interface natural
 *      modes (CSUB_MODE_NATURAL, ARPACK shift-invert), static equilibrium
 *      modes (CSUB_MODE_STATIC, states C and D of the lowest path for ±P with
 *      their constraint-mode part removed) and modal derivatives
 *      (CSUB_MODE_DERIVATIVE, Idelsohn–Cardona). The internal modes are made
 *      orthonormal in the mass inner product ψ_iᵀ M ψ_j = δ_ij (M is zero on
 *      stress unknowns; a whole z vector is combined, so stress parts stay
 *      consistent); constraint and frame modes are kept as unit modes so their
 *      coordinates stay physical.
 *
 * The reduced mass M̄ = Ψᵀ M Ψ is what seed Eqs. (22)–(23) need: with the
 * corotated total velocity ẏ = Ψ ṙ (Eq. 22, the frame columns carrying the
 * frame's translational velocity and left-invariant angular velocity, the rest
 * the relative rates), T = ½ ṙᵀ M̄ ṙ. Its frame block is the rigid-body mass
 * about the frame point, its frame/elastic block the rigid-body coupling
 * integrals Ψᵀ M Γ; csub_reduced_rigid_coupling() gives those couplings for
 * all six rigid fields (also when Γ is not part of Ψ).
 *
 * Thread safety: a csub_reduced is read-only after creation; the evaluation
 * functions use caller workspaces, so one object may serve several threads.
 */
#ifndef COROSUB_REDUCE_H
#define COROSUB_REDUCE_H

#include "corosub/core.h"
#include "corosub/fe.h"
#include "corosub/path.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Kind of a column of Ψ. Values are stored in reduced-substructure files (stable). */
typedef enum csub_mode_kind {
  CSUB_MODE_FRAME = 0,      /**< rigid-body field of the frame interface */
  CSUB_MODE_CONSTRAINT = 1, /**< unit displacement/rotation of an interface dof */
  CSUB_MODE_NATURAL = 2,    /**< fixed-interface natural mode */
  CSUB_MODE_STATIC = 3,     /**< static equilibrium mode (state C or D, ±P) */
  CSUB_MODE_DERIVATIVE = 4, /**< modal derivative ∂φ_a/∂η_b */
  CSUB_MODE_CUSTOM = 5,     /**< supplied by the caller */
  CSUB_MODE_STRESS = 6,     /**< stress-only column (a caller's basis; no longer made by
                                 CSUB_STRESS_SPLIT, whose stress space is eliminated) */
  CSUB_MODE_CRITICAL = 7    /**< critical mode of state C: eigenvector of smallest |μ| of
                                 K(z_C) x = μ M x, frame clamped (the buckling direction) */
} csub_mode_kind;

/** Capacity of a mode label (provenance text, e.g. "natural 3 f=41.2Hz"). */
#define CSUB_MODE_LABEL_MAX 56

/** One column of Ψ. */
typedef struct csub_mode_info {
  csub_mode_kind kind;
  csub_index point;                /**< frame/constraint: fe point of the interface; else -1 */
  int dof;                         /**< frame/constraint: 0..5 = ux..rz; else -1 */
  csub_real value;                 /**< natural: frequency [Hz]; static: load factor λ; else 0 */
  char label[CSUB_MODE_LABEL_MAX]; /**< provenance */
} csub_mode_info;

/** Where the static equilibrium states come from. */
typedef enum csub_static_source {
  CSUB_STATIC_AUTO = 0,    /**< arc-length path if available, else load stepping */
  CSUB_STATIC_STEPPING = 1 /**< PROVISIONAL: load stepping to the limit, D extrapolated
                                along the critical mode (see docs/reduction.md) */
} csub_static_source;

/**
 * How the stress unknowns of the mixed form enter a reduced model (docs/reduction.md,
 * "Why the tied model is too soft").
 *
 * CONDENSED: the reduced coordinates describe the displacement field u = Φq only; the
 *   element stress resultants are condensed element by element, σ*(u) = H⁻¹ε(u) with
 *   ε(u) = Bu + ½Q(u,u) the element strains and H the element flexibility. Since the
 *   stresses are element-local this is exactly the full model's energy W(u, σ*(u)) as a
 *   function of u, so the reduced model is a Rayleigh–Ritz approximation of a minimum
 *   principle (stiffer than the full model, a state in the span is an exact
 *   equilibrium). The energy is QUARTIC in q, not cubic:
 *     W = ½qᵀĀq + ⅙T(q,q,q) + (1/24)T4(q,q,q,q),  T4 from ⅛‖Q(Φq,Φq)‖²_{H⁻¹};
 *   force and tangent cost O(n⁴). The stress parts of Ψ's columns are set to the
 *   linear stresses H⁻¹Bφ_i (so Ā and T equal Ψᵀ A_lin Ψ and ψ_iᵀA1(ψ_j)ψ_k).
 * TIED: the seed's Eq. 20–21 read literally: z = Ψq with each column's stress part
 *   carried at the amplitude of its displacement part; cubic energy, O(n³). The
 *   stresses are confined to the span of the modes' stress parts and the functional is
 *   a maximum in the stresses, so the model is SOFTER than the full one (measured).
 * SPLIT (the mixed reduced model, the `auto` default of the studies): displacement
 *   columns Φ and a stress space Σ of their own: H⁻¹Bφ_i of every column plus the columns'
 *   own stress parts for static, critical, derivative and custom columns (the states'
 *   nonlinear stresses σ_C, σ_D), H-orthonormalized. In (q, p) the energy is cubic; the
 *   massless stress coordinates enter quadratically and are eliminated exactly,
 *   p*(q) = Σᵀε(Φq), so the object has the same n coordinates as Ψ:
 *     W = ½qᵀĀq + ⅙T(q,q,q) + ½Σ_a g_a(q)²,  g_a = ½qᵀR_a q,  R_a,ij = s_aᵀQ(φ_i,φ_j),
 *   force and tangent O(m n²) (m = dim Σ). Ā = ΦᵀKΦ (positive definite at rest) and T
 *   equal the CONDENSED ones; z_C ∈ span ⇒ q_C is an exact equilibrium; energy between
 *   TIED and CONDENSED. Ψ's stress parts are the linear stresses (as CONDENSED).
 */
typedef enum csub_reduce_stress {
  CSUB_STRESS_CONDENSED = 0,
  CSUB_STRESS_TIED = 1,
  CSUB_STRESS_SPLIT = 2
} csub_reduce_stress;

/**
 * The pair stresses of a SPLIT stress space (docs/reduction.md, "Never softer than the full
 * model"). With the second-order stresses of the pairs of constraint columns in Σ the full
 * model's stress under interface displacements c is in Σ to O(c²), so the mixed model is not
 * softer than the full one (model 1: measured never below it; without them −1.9 % at
 * v = 0.125 m on the 20×40 tube). With static modes the states' own stresses σ_C, σ_D are in
 * Σ already and the pairs make model 2 worse (+0.86 %, −0.72 % on 20×40, against +0.16 %,
 * −0.33 % without), so AUTO leaves them out there.
 */
typedef enum csub_stress_pairs {
  CSUB_PAIRS_AUTO = 0,      /**< CONSTRAINT without static modes, NONE with static modes */
  CSUB_PAIRS_NONE = 1,      /**< no pair stresses: Σ spanned by the basis columns alone */
  CSUB_PAIRS_CONSTRAINT = 2 /**< the pairs of the constraint columns (6 on the half tube) */
} csub_stress_pairs;

/** Options of csub_reduce_build (zero fields take the defaults in brackets). */
typedef struct csub_reduce_options {
  int natural_modes; /**< fixed-interface natural modes [0] */
  /** static equilibrium modes: 0, 2 (±C) or 4 (±C, ±D) [0]; they need the fe
   *  model's reference load p (the tip force P, seed Fig. 5) */
  int static_modes;
  int modal_derivatives;            /**< modal derivatives of the lowest natural modes [0] */
  csub_real d_factor;               /**< state D at d_factor × C's deflection [1.5] */
  csub_static_source static_source; /**< [CSUB_STATIC_AUTO] */
  int no_orthonormalize;            /**< 1: keep internal modes as computed (tests) [0] */
  /** how the element stress resultants enter the reduced model
   *  [CSUB_STRESS_CONDENSED]; see csub_reduce_stress and docs/reduction.md */
  csub_reduce_stress stress;
  /** critical modes per state C (+P and −P, so 2 × critical_modes columns) [0]: the
   *  eigenvectors of smallest |μ| of the full tangent at C, K(z_C) x = μ M x with the
   *  frame clamped (subspace inverse iteration with KLU), interface part removed like
   *  the static modes; the first is the null vector at the limit point, i.e. the
   *  buckling direction that span{C, D} misses on a snapping path (docs/reduction.md,
   *  "Critical modes"). Needs static_modes ≥ 2; 0 ≤ critical_modes ≤ 8. */
  int critical_modes;
  /** SPLIT only: which pairs of columns bring their second-order stresses σ(θ_ab) into the
   *  stress space Σ (θ_ab the static derivative A_II θ_ab = −[A1(ψ_a)ψ_b]_I with the
   *  interfaces held; docs/reduction.md, "Never softer than the full model")
   *  [CSUB_PAIRS_AUTO]; see csub_stress_pairs */
  csub_stress_pairs stress_pairs;
  /** with CSUB_PAIRS_CONSTRAINT: the first this many natural modes join the constraint
   *  columns in the pairs [0] (an experiment: more pairs, stiffer; docs/reduction.md) */
  int stress_pair_natural;
  /** the corrector of the static states' two paths (csub_path_options.corrector, model
   *  key solver.path.corrector) [CSUB_PATH_CORRECTOR_AUTO: modified Newton on MUMPS];
   *  the states agree with either to the path's tolerances, so it is no part of the key */
  int path_corrector;
} csub_reduce_options;

/** Statistics and measured numbers of a build (all outputs). */
typedef struct csub_reduce_stats {
  int n_frame, n_constraint, n_natural, n_static, n_derivative; /**< columns by kind */
  int n_dropped;           /**< internal candidates dropped as linearly dependent */
  double time_constraint;  /**< [s] condensation (KLU) incl. frame fields */
  double time_natural;     /**< [s] ARPACK */
  double time_static;      /**< [s] static states */
  double time_operators;   /**< [s] Ā_lin, T, M̄, couplings */
  double frame_residual;   /**< max ‖A_lin Γ‖∞ / ‖A_lin‖ scale (0 exact rigid fields) */
  double tensor_asymmetry; /**< max |T_ijk − T_kji|, |T_ijk − T_jik| / max |T| */
  csub_real lambda_c[2];   /**< load factor of C for +P, −P (0 if not computed) */
  csub_real deflection_c[2]; /**< deflection pᵀz/‖p‖ of C for +P, −P [m] */
  int static_provisional;    /**< 1 if the static states came from load stepping */
  int n_critical;            /**< critical-mode columns kept */
  /** Rayleigh quotient μ_1 = x₁ᵀK(z_C)x₁ (x₁ M-normalized) [1/s²] of the lowest
   *  critical mode at C for +P, −P (≈ 0 at an exact limit point; 0 if not computed) */
  csub_real critical_mu[2];
} csub_reduce_stats;

/** Norm of csub_reduced_projection_error. */
typedef enum csub_reduce_norm {
  CSUB_NORM_MASS = 0,  /**< ‖e‖² = e_uᵀ M e_u (displacement part) [kg m²] */
  CSUB_NORM_ENERGY = 1 /**< ‖e‖² = e_uᵀ S e_u, S = A_uu − A_uσ A_σσ⁻¹ A_σu the
                            stiffness condensed on the displacements [J·2] */
} csub_reduce_norm;

/** Opaque reduced substructure. */
typedef struct csub_reduced csub_reduced;

/**
 * Build a reduced substructure of a finalized fe model.
 * @param ctx          context for errors (may be NULL; must outlive the object)
 * @param fe           finalized fe model; its reference load vector p is used for
 *                     the static modes and reduced to Ψᵀp. It is only used during
 *                     the call (workspaces are written: not concurrently with others).
 * @param n_interfaces number of interfaces (≥ 1)
 * @param interfaces   fe points (reference nodes of rigid sections) of the
 *                     interfaces; interfaces[0] is the frame
 * @param opts         options, may be NULL (defaults: constraint modes only)
 * @param out          receives the object; NULL on failure
 * @param stats        may be NULL
 * @return CSUB_OK; CSUB_EINVAL (NULL, not finalized); CSUB_EINPUT (interface
 *         point out of range, static modes without a load, bad counts);
 *         CSUB_ESINGULAR (the structure is a mechanism with its interfaces
 *         held); CSUB_ECONV (ARPACK or the static states); CSUB_ENOMEM.
 */
CSUB_API int csub_reduce_build(csub_context *ctx, csub_fe_model *fe, int n_interfaces,
                               const csub_index *interfaces, const csub_reduce_options *opts,
                               csub_reduced **out, csub_reduce_stats *stats);

/**
 * Reduced operators for a basis given by the caller (no mode computation).
 * @param psi    N × n column-major (N = fe unknowns), copied; any full-rank set
 *               of z vectors (e.g. the identity for a test)
 * @param info   n mode descriptions (copied) or NULL (all CSUB_MODE_CUSTOM)
 * @param n_frame number of leading columns that are frame modes (0..n)
 * @param stress  CSUB_STRESS_TIED: the columns are used as given (stress parts
 *               included, cubic energy); CSUB_STRESS_CONDENSED: only their displacement
 *               parts count, the stresses are condensed (quartic energy; the stored
 *               columns get the linear stresses H⁻¹Bφ); CSUB_STRESS_SPLIT: the mixed
 *               model, its stress space from the linear stresses of all columns and the
 *               given stress parts of the non-frame/constraint/natural ones (e.g. a TIED
 *               basis' static and critical columns). Other values: CSUB_EINPUT.
 * Other arguments and returns as csub_reduce_build.
 */
CSUB_API int csub_reduced_create(csub_context *ctx, csub_fe_model *fe, int n, const csub_real *psi,
                                 const csub_mode_info *info, int n_frame, csub_reduce_stress stress,
                                 csub_reduced **out);

/**
 * csub_reduced_create with the formulation and the SPLIT pair stresses of opts (opts->stress,
 * opts->stress_pairs, opts->stress_pair_natural; the other fields are not used; NULL:
 * CONDENSED). The pairs need the columns' kinds (info with the frame and constraint columns'
 * point and dof; AUTO looks for CSUB_MODE_STATIC columns).
 */
CSUB_API int csub_reduced_create_with(csub_context *ctx, csub_fe_model *fe, int n,
                                      const csub_real *psi, const csub_mode_info *info, int n_frame,
                                      const csub_reduce_options *opts, csub_reduced **out);

/** Name of a csub_reduce_stress value ("condensed", "tied", "split"; "?" out of range). */
CSUB_API const char *csub_reduce_stress_name(int stress);
/** Name of a csub_stress_pairs value ("auto", "none", "constraint"; "?" out of range). */
CSUB_API const char *csub_stress_pairs_name(int pairs);

/** Dimension m of a SPLIT object's stress space Σ (0 for other formulations and NULL). */
CSUB_API int csub_reduced_stress_dim(const csub_reduced *red);

/**
 * The same reduced substructure in new coordinates q' with q = E Φ q': E places the
 * n − first trailing columns (the leading `first`, e.g. the frame columns, stay zero) and
 * Φ (n − first) × k column-major (NULL: the identity, k = n − first) maps q' to them.
 * Every operator is transformed once (Ψ' = Ψ_e Φ, Ā' = ΦᵀĀ_eeΦ, T' = T ×₁Φ ×₂Φ ×₃Φ,
 * T4 and the split tensor alike, M̄, Ψᵀp, C), so W'(q') = W(EΦq') exactly and an
 * evaluation costs O(k³) (dyn's reduced kind: the internal forces without the frame
 * columns and the modal transformation). The result has no frame columns; its mode
 * descriptions are copied (Φ = NULL) or CSUB_MODE_CUSTOM.
 * @return CSUB_OK, CSUB_EINVAL (NULL, first or k out of range), CSUB_ENOMEM.
 */
CSUB_API int csub_reduced_transform(csub_context *ctx, const csub_reduced *red, int first, int k,
                                    const csub_real *Phi, csub_reduced **out);

/** Free and set *red to NULL; accepts NULL and *red == NULL. */
CSUB_API void csub_reduced_free(csub_reduced **red);

/** Number of modes n (0 for NULL). */
CSUB_API int csub_reduced_size(const csub_reduced *red);
/** Number of leading frame columns. */
CSUB_API int csub_reduced_n_frame(const csub_reduced *red);
/** Length N of the full z (fe unknowns). */
CSUB_API csub_index csub_reduced_n_full(const csub_reduced *red);
/** Stress formulation of the object (CSUB_STRESS_TIED for NULL). */
CSUB_API csub_reduce_stress csub_reduced_stress_kind(const csub_reduced *red);
/** Description of column i (NULL if out of range). */
CSUB_API const csub_mode_info *csub_reduced_mode(const csub_reduced *red, int i);
/** Name of a mode kind ("frame", "constraint", "natural", ...). */
CSUB_API const char *csub_mode_kind_name(csub_mode_kind kind);

/* Read-only views, valid for the object's life. Dense matrices are column-major. */
/** Ψ, N × n. */
CSUB_API const csub_real *csub_reduced_basis(const csub_reduced *red);
/** Ā_lin = Ψᵀ A_lin Ψ, n × n. */
CSUB_API const csub_real *csub_reduced_linear(const csub_reduced *red);
/** T, n³: T_ijk = ψ_iᵀ A1(ψ_j) ψ_k at tensor[i + n k + n² j] (slab j = Ψᵀ A1(ψ_j) Ψ). */
CSUB_API const csub_real *csub_reduced_tensor(const csub_reduced *red);
/** Quartic tensor T4 (n⁴, fully symmetric, T4[i + n k + n² j + n³ l]) of a CONDENSED
 *  object, NULL otherwise: T4_ijkl = b_ijkl + b_ikjl + b_iljk, b_ijkl = E_ijᵀH⁻¹E_kl,
 *  E_ij = Q(φ_i, φ_j) the quadratic element strains of two modes. */
CSUB_API const csub_real *csub_reduced_quartic(const csub_reduced *red);
/** M̄ = Ψᵀ M Ψ, n × n [kg, kg m, kg m² by column kinds]. */
CSUB_API const csub_real *csub_reduced_mass(const csub_reduced *red);
/** Ψᵀ p, n (p the fe model's reference load). */
CSUB_API const csub_real *csub_reduced_load_vector(const csub_reduced *red);
/**
 * Rigid-body coupling integrals: C = Ψᵀ M Γ (n × 6) and the rigid-body mass
 * Γᵀ M Γ (6 × 6) with Γ the unit translations x, y, z and rotations about
 * x, y, z through the frame point (global axes). mask[k] = 1 if rigid field k
 * is representable in the fe unknowns (its frame dof is an unknown); columns
 * with mask 0 are zero. Any output may be NULL.
 */
CSUB_API void csub_reduced_rigid_coupling(const csub_reduced *red, const csub_real **C,
                                          const csub_real **rigid_mass, const int **mask);

/* -------------------------------------------------------------- evaluation
 * q has n entries; no allocation; cost O(n³) (TIED, SPLIT) or O(n⁴) (CONDENSED:
 * the quartic terms ⅙T4(·,q,q,q) in the force, ½T4(·,·,q,q) in the tangent and
 * (1/24)T4(q,q,q,q) in the energy are added to the formulas below). Return CSUB_OK,
 * CSUB_EINVAL (NULL), CSUB_ERECOVERABLE (non-finite q; outputs unspecified). */

/** Minimal workspace length (reals) of the evaluation functions: n² (TIED), n² + mn + m
 *  (SPLIT, m = dim of its stress space) or n³ + 2n² (CONDENSED). */
CSUB_API csub_index csub_reduced_work_size(const csub_reduced *red);
/** f̄(q) = Ā_lin q + ½ B(q) q, B(q) = Σ_j q_j T_·j· (seed Eqs. 13, 21). */
CSUB_API int csub_reduced_force(const csub_reduced *red, const csub_real *q, csub_real *f,
                                csub_real *work);
/** K̄(q) = Ā_lin + B(q) into K (n × n column-major); the tangent of f̄ (Eq. 15).
 *  work: csub_reduced_work_size() reals for CONDENSED and SPLIT objects, may be NULL for TIED. */
CSUB_API int csub_reduced_tangent(const csub_reduced *red, const csub_real *q, csub_real *K,
                                  csub_real *work);
/** Force and tangent together (one tensor contraction); f or K may be NULL. */
CSUB_API int csub_reduced_force_tangent(const csub_reduced *red, const csub_real *q, csub_real *f,
                                        csub_real *K, csub_real *work);
/** W(q) = ½ qᵀĀ_lin q + ⅙ qᵀB(q)q [J] (Eq. 21). */
CSUB_API int csub_reduced_energy(const csub_reduced *red, const csub_real *q, csub_real *W,
                                 csub_real *work);
/** z = Ψ q (N entries: displacements, rotations and stress resultants for output).
 *  CONDENSED objects: the stresses are the linear part H⁻¹BΦq only (exact
 *  displacements; the quadratic stresses need the fe model: csub_reduced_expand_condensed). */
CSUB_API int csub_reduced_expand(const csub_reduced *red, const csub_real *q, csub_real *z);

/**
 * z = (Φq, σ*(Φq)) with the stresses condensed element by element from the
 * displacements (σ* = H⁻¹ε(u), the full model's stress equations solved exactly):
 * the state a CONDENSED model represents. Works for any object (only Ψ's displacement
 * parts are used). Factorizes the stress block of A_lin (KLU) at each call.
 * @param fe the fe model the basis was built on
 * @return CSUB_OK; CSUB_EINPUT (N differs); CSUB_ENOMEM; the fe/KLU codes.
 */
CSUB_API int csub_reduced_expand_condensed(csub_context *ctx, const csub_reduced *red,
                                           csub_fe_model *fe, const csub_real *q, csub_real *z);

/**
 * How well the basis represents a full state z* (e.g. a state of the full
 * model's path): q* = argmin ‖z* − Ψq‖ in the chosen norm, rel = ‖z* − Ψq*‖ / ‖z*‖.
 * @param fe    the fe model the basis was built on (same N)
 * @param q     out (n) or NULL: the best coordinates q*
 * @param rel   out: relative error (0 = z* in the span; 1 = orthogonal)
 * @return CSUB_OK; CSUB_EINPUT (N differs, ‖z*‖ = 0); CSUB_ESINGULAR; CSUB_ENOMEM.
 */
CSUB_API int csub_reduced_projection_error(csub_context *ctx, const csub_reduced *red,
                                           csub_fe_model *fe, const csub_real *zstar,
                                           csub_reduce_norm norm, csub_real *q, csub_real *rel);

/* ------------------------------------------------- verbs on a reduced model */

/**
 * Natural frequencies of the reduced model with its frame clamped (q_frame = 0):
 * Ā_lin x = ω² M̄ x on the other coordinates (dense, LAPACK dsygv). Rayleigh–Ritz
 * upper bounds of the full model's frequencies (root clamped).
 * @param n_modes  1 ≤ n_modes ≤ n − n_frame
 * @param freq_hz  out, n_modes frequencies [Hz], ascending (negative ω² as −|f|)
 * @param vectors  out (n × n_modes, M̄-normalized, frame entries 0) or NULL
 * @return CSUB_OK; CSUB_EINVAL; CSUB_EINPUT (count); CSUB_ESINGULAR (dsygv failed:
 *         M̄ not positive definite, e.g. SPLIT stress columns are massless); CSUB_ENOMEM.
 */
CSUB_API int csub_reduced_modes(csub_context *ctx, const csub_reduced *red, int n_modes,
                                csub_real *freq_hz, csub_real *vectors);

/** A reduced model set up as a static path problem (opaque). */
typedef struct csub_reduced_path csub_reduced_path;

/**
 * Fill a csub_path_problem for the reduced model with its frame clamped: unknowns
 * x = the m = n − n_frame non-frame coordinates [m, rad, mode amplitudes], force
 * f̄(q) and tangent K̄(q) restricted to them, load Ψᵀp (the fe model's reference load at
 * build time, e.g. the tip force P). The tangent is dense in a CSC container with the
 * full m × m pattern (fine for m ≤ a few hundred). n_stress = number of SPLIT stress
 * columns (0 for CONDENSED and TIED). Use: csub_path_create(ctx, pb, opts, &P), then
 * csub_reduced_path_expand + csub_reduced_expand[_condensed] for output states.
 * @param red  must outlive the object and the problem
 * @param out  receives the object owning the problem's arrays; free it after the path
 * @param pb   filled (its user pointer is *out)
 * @return CSUB_OK; CSUB_EINVAL; CSUB_EINPUT (no coordinates besides the frame); CSUB_ENOMEM.
 */
CSUB_API int csub_reduced_path_create(csub_context *ctx, const csub_reduced *red,
                                      csub_reduced_path **out, csub_path_problem *pb);
/** Free and clear; accepts NULL. */
CSUB_API void csub_reduced_path_free(csub_reduced_path **p);
/** q (n) ← path unknowns x (m) with q_frame = 0. */
CSUB_API int csub_reduced_path_expand(const csub_reduced_path *p, const csub_real *x, csub_real *q);

/* ------------------------------------------------------------------ files
 * Format in docs/reduction.md: little-endian binary, magic "CSUBRED\0",
 * version 1, model hash, sizes, mode list, Ψ, Ā_lin, T, M̄, couplings, Ψᵀp,
 * end marker. */

/**
 * Write the object atomically (temporary file in the same folder, renamed).
 * @param hash   model hash (up to 64 characters) stored for cache checks, or NULL
 * @param name   substructure name (up to 63 characters) or NULL
 * @return CSUB_OK; CSUB_EIO (message names the file); CSUB_EINVAL.
 */
CSUB_API int csub_reduced_write(csub_context *ctx, const csub_reduced *red, const char *file,
                                const char *hash, const char *name);
/**
 * Read a file written by csub_reduced_write.
 * @param hash_out  receives the stored hash (65 bytes) or NULL
 * @return CSUB_OK; CSUB_EIO (unreadable); CSUB_EINPUT (not a reduced file, other
 *         version, truncated: message says which); CSUB_ENOMEM. *out NULL on failure.
 */
CSUB_API int csub_reduced_load(csub_context *ctx, const char *file, csub_reduced **out,
                               char *hash_out);

#ifdef __cplusplus
}
#endif
#endif
