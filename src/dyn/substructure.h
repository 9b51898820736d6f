/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The interface a substructure kind (full FE, reduced) offers to the dynamic system. */
#ifndef CSUB_DYN_SUBSTRUCTURE_H
#define CSUB_DYN_SUBSTRUCTURE_H

#include "corosub/core.h"
#include "corosub/fe.h"
#include "corosub/reduce.h"

/* Motion of the substructure's frame, components in the frame (seed Eqs. 9, 17):
 * v0 = T_0ᵀ Ẏ_0, omega = left-invariant Ω_0 (A14), and the time derivatives of
 * these components. */
typedef struct csub_dyn_frame_state {
  csub_real v0[3], omega[3];
  csub_real a0[3], omega_dot[3];
} csub_dyn_frame_state;

/*
 * A substructure kind: a static const table of functions on an opaque `self`.
 * Coordinates q (n of them) are the substructure's generalized coordinates in
 * its frame; the full kind has q = z (fe unknowns, first interface clamped), the
 * reduced kind z = Ψ q and the same frame. All matrices are value arrays in the
 * kind's own CSC pattern (square n × n, structurally symmetric, every diagonal entry
 * present). Nothing allocates after create (the optional slots' set-ups aside).
 *
 * The first twelve slots every kind has; the optional ones after them may be NULL
 * (the kind does not support it), and the system (system.c, modal.c, integrator.c,
 * checkpoint.c) asks for the slot, never for the kind. Tables are written with
 * designated initializers, so a new slot is NULL in every kind that does not name it.
 */
struct csub_worker;

/* What the det-sign factorization of the tangent may use (csub_dyn_options). */
typedef struct csub_dyn_tangent_env {
  int threads;                /* csub_dyn_options.threads */
  int split;                  /* 1: the condensed tangent as two KLU substructures */
  struct csub_worker *worker; /* the run's fe worker (may be NULL) */
} csub_dyn_tangent_env;

typedef struct csub_dyn_sub_kind {
  const char *name;
  csub_index (*n_coords)(const void *self);
  /* 1 if coordinate i carries no inertia (stress unknowns): an algebraic variable */
  int (*algebraic)(const void *self, csub_index i);
  int (*pattern)(const void *self, csub_index *nnz, const csub_index **colptr,
                 const csub_index **rowind);
  /* f = f_int(q) + f_iner(q, v, v̇; frame), the left side of seed Eq. 24 in the
   * coordinates; Ldot (may be NULL) receives the time derivative of the
   * components of the linear and angular momentum (about the frame origin,
   * frame components) [6]. Returns CSUB_OK or CSUB_ERECOVERABLE. */
  int (*forces)(void *self, const csub_dyn_frame_state *fr, const csub_real *q, const csub_real *v,
                const csub_real *vdot, csub_real *f, csub_real Ldot[6]);
  /* Kq = ∂f/∂q, Dv = ∂f/∂v + c_j ∂f/∂v̇ (values in the kind's pattern). */
  int (*jacobian)(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                  const csub_real *v, csub_real c_j, csub_real *Kq, csub_real *Dv);
  /* Kinetic and strain energy [J]; linear and angular momentum [6] (may be NULL). */
  int (*energies)(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                  const csub_real *v, csub_real *kinetic, csub_real *strain, csub_real L[6]);
  /* Generalized force of a uniform acceleration field g (frame components) [N]. */
  int (*body_force)(void *self, const csub_real g[3], csub_real *f);
  /* Displacement [m] and small rotation [rad] of fe point p in the frame. */
  int (*point_value)(const void *self, const csub_real *q, csub_index point, csub_real u[6]);
  void (*destroy)(void *self);
  /* Rayleigh damping C = α M + β K_lin on the massive coordinates (may be NULL: the kind
   * has none). After it, forces add C v̂ and jacobian adds C to Dv (v̂ = v with the
   * algebraic entries zeroed; the full kind's stress rows get the Kelvin–Voigt term β ε̇,
   * the rate of the nonlinear strain). Call before the pattern is used; the full kind
   * takes a new β during a run (csub_dyn_damping_beta_set). */
  int (*set_damping)(void *self, csub_real alpha, csub_real beta);
  /* Dissipation rate [W] at (q, v): the power of the damping forces the residual applies
   * (v̂ᵀ C v̂ for a linear C; 0 without damping; NaN if it cannot be evaluated). */
  csub_real (*dissipation)(void *self, const csub_real *q, const csub_real *v);

  /* ---- optional slots: NULL = not supported ---- */

  /* Stability by eigenvalues (csub_dyn_tangent_eig, the tangent_root function): set-up once
   * (CSUB_EINPUT: massless coordinates), then lambda[n] ← the ascending eigenvalues
   * [1/s²] of sym(K(q) + Σ ω_m ω_l E_ml) relative to the mass (seed Fig. 9). */
  int (*tangent_setup)(csub_context *ctx, void *self);
  int (*tangent_eig)(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                     csub_real *lambda);
  /* Stability by the determinant (csub_dyn_tangent_eig of a kind without tangent_eig):
   * sign ← sign of det K_q(q, v) at c_j = 0 relative to its sign at rest, 0 if singular.
   * The factorization is set up at the first call from env (and kept by the kind). */
  int (*det_sign)(void *self, const csub_dyn_tangent_env *env, const csub_dyn_frame_state *fr,
                  const csub_real *q, const csub_real *v, int *sign);
  /* Separator size of det_sign's split factorization (csub_dyn_stats.tangent_separator). */
  long (*det_separator)(const void *self);

  /* Modal coordinates (modal.c): q = V η, V the mass-orthonormal eigenvectors of the
   * linear pencil; omega2[n] ← ω² ascending. CSUB_EINVAL if already modal, CSUB_EINPUT
   * with massless coordinates (unchanged). */
  int (*modal)(csub_context *ctx, void *self, csub_real *omega2);
  /* Basis coordinates (point expansion, participation factors) of the state's
   * coordinates: q = V η (NULL: the state's coordinates are the basis coordinates). */
  void (*to_basis)(const void *self, const csub_real *eta, csub_real *q);
  /* Modal coordinate i quasi-static (algebraic, no relative inertia); after modal only. */
  int (*quasistatic)(void *self, csub_index i);
  /* Every quasi-static coordinate dynamic again; returns their number (0: unchanged).
   * Also what a checkpoint's layout restores (checkpoint.c). */
  int (*all_dynamic)(void *self);
  /* Add c [1/s] to the damping of modal coordinate i (post-critical damping, modal.c). */
  int (*modal_damping)(void *self, csub_index i, csub_real c);
} csub_dyn_sub_kind;

/* The full finite-element kind. `axes` (n_axes = 1 or 3, orthonormal) spans the
 * angular velocities the frame will have: the inertia couplings M S(b) and
 * S(b) M S(b') are precomputed for these directions only. `origin` is the frame
 * origin in model coordinates [m]. */
extern const csub_dyn_sub_kind csub_dyn_sub_full;
int csub_dyn_sub_full_create(csub_context *ctx, csub_fe_model *fe, const csub_real origin[3],
                             int n_axes, const csub_real axes[][3], void **self);

/* The reduced kind (sub_reduced.c): q = the non-frame columns of Ψ (q_frame = 0),
 * fe = the model the basis was built on (its mass gives the inertia couplings at
 * creation; its points the output). Neither red nor fe is owned; both must
 * outlive the object. */
extern const csub_dyn_sub_kind csub_dyn_sub_reduced;
int csub_dyn_sub_reduced_create(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                                const csub_real origin[3], int n_axes, const csub_real axes[][3],
                                void **self);

/* Modal coordinates of the reduced kind (sub_reduced.c): η with q = V η, V the
 * M̄-orthonormal eigenvectors of (Ā_lin, M̄); omega2[n] ← ω² ascending. Call before
 * the system is integrated. CSUB_EINPUT with massless coordinates (unchanged). */
int csub_dyn_sub_reduced_modal(csub_context *ctx, void *self, csub_real *omega2);
/* q = V η (Ψ's non-frame coordinates of the state's coordinates; a copy if not modal). */
void csub_dyn_sub_reduced_to_basis(const void *self, const csub_real *eta, csub_real *q);

/* Modal coordinate i of the reduced kind becomes quasi-static (algebraic, no relative
 * inertia); after csub_dyn_sub_reduced_modal only (CSUB_EINVAL otherwise). */
int csub_dyn_sub_reduced_quasistatic(void *self, csub_index i);
/* Undo it for every coordinate; returns their number (0: nothing changed). */
int csub_dyn_sub_reduced_all_dynamic(void *self);
/* Add c [1/s] to the modal damping of coordinate i (after csub_dyn_sub_reduced_modal). */
int csub_dyn_sub_reduced_modal_damping(void *self, csub_index i, csub_real c);

/* Tangent eigenvalues of the reduced kind (sub_reduced.c): lambda[n] ← ascending eigenvalues
 * [1/s²] of sym(K̄(q) + Σ ω_m ω_l E_ml) relative to M̄ in the state's coordinates. Call
 * csub_dyn_sub_reduced_tangent_setup once first (CSUB_EINPUT: massless coordinates). */
int csub_dyn_sub_reduced_tangent_setup(csub_context *ctx, void *self);
int csub_dyn_sub_reduced_tangent_eig(void *self, const csub_dyn_frame_state *fr, const csub_real *q,
                                     csub_real *lambda);

#endif
