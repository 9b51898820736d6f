/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: modal coordinates of a reduced system and the error test without its stiff modes. */
#ifndef CSUB_DYN_MODAL_H
#define CSUB_DYN_MODAL_H

#include "corosub/dyn.h"
#include "corosub/reduce.h"

/*
 * Switch a reduced system (csub_dyn_create_reduced) to the modal coordinates of its
 * linear pencil (Ā_lin φ = ω² M̄ φ: the same subspace, the same equations) and leave
 * the coordinates with ω/2π > f_cut_hz out of IDA's error test (their q and v get an
 * absolute tolerance of 1e20, so the step is no longer set by them). BDF2 with a step
 * h ≫ 1/ω then integrates those components with strong numerical damping: they follow
 * their quasi-static response and their own vibration is filtered out — an
 * approximation that removes the reduced frequencies above f_cut_hz (docs/dynamics.md §4c).
 * Call after creation, before csub_dyn_init.
 *   f_cut_hz  cutoff frequency [Hz]; ≤ 0 or ∞: modal coordinates, nothing filtered
 *   n_stiff   out (may be NULL): number of coordinates left out of the error test
 *   f_max_hz  out (may be NULL): highest reduced frequency [Hz]
 * Returns CSUB_OK; CSUB_EINVAL (not a reduced system, or already modal),
 * CSUB_EINPUT (massless coordinates: SPLIT stresses), CSUB_ESINGULAR (pencil), CSUB_ENOMEM,
 * CSUB_ESOLVER (IDA: then the coordinates are modal, the tolerances unchanged); on the
 * other failures the system is unchanged.
 */
int csub_dyn_modal_filter(csub_dyn *dyn, csub_real f_cut_hz, int *n_stiff, csub_real *f_max_hz);

/*
 * As csub_dyn_modal_filter, but the coordinates with ω/2π > f_cut_hz become QUASI-STATIC:
 * algebraic variables without relative inertia, whose rows (stiffness, the rigid-body,
 * centrifugal and Coriolis loads) are solved at every step — the static-correction
 * reading of the static modes (their 1–20 kHz vibration is removed, their quasi-static
 * response kept exactly). Rebuilds the Jacobian pattern and IDA. Call after creation,
 * before csub_dyn_init. Returns as csub_dyn_modal_filter (CSUB_EINVAL also after init).
 */
int csub_dyn_modal_condense(csub_dyn *dyn, csub_real f_cut_hz, int *n_stiff, csub_real *f_max_hz);

/*
 * Make the quasi-static coordinates of csub_dyn_modal_condense dynamic again at the
 * current output state (e.g. at a tangent crossing, where the quasi-static equations
 * become singular): their velocities are set to their current rates, IDA is rebuilt and
 * re-initialized there (IDACalcIC for the accelerations); drive work, dissipation and
 * the step counters continue. n_changed (may be NULL) receives their number (0: none,
 * nothing done). Returns CSUB_OK; CSUB_EINVAL (not a reduced system, not initialized);
 * the codes of csub_dyn_init (then the system must be initialized again).
 */
int csub_dyn_modal_dynamic(csub_dyn *dyn, int *n_changed);

/* Ψ's non-frame coordinates q [n] (csub_reduced_expand, participation factors) of the
 * state's coordinates y[0..n−1]: q = V η after csub_dyn_modal_filter, else a copy.
 * Full systems: a copy. */
void csub_dyn_basis_coords(const csub_dyn *dyn, const csub_real *y, csub_real *q);

/* The default cutoff [Hz]: 1.5 × the highest natural-mode frequency among the basis'
 * columns (the static and derivative modes sit above it); 0 if there is none
 * (nothing filtered). */
csub_real csub_dyn_modal_auto_cutoff(const csub_reduced *red);

/* The default quasi-static cutoff of `corosub run` [Hz]: 0.9 × the lowest fixed-interface
 * natural frequency among the basis' columns, so every internal mode (natural, static,
 * critical) responds quasi-statically and the pencil modes carried by the interface motion
 * below it stay dynamic (docs/dynamics.md §4d); 0 if the basis has no natural mode. */
csub_real csub_dyn_modal_auto_quasistatic(const csub_reduced *red);

/**
 * The step controller through an instability (docs/dynamics.md §4h): the DYNAMIC modal
 * coordinates whose linear-pencil frequency is above f_cut_hz leave IDA's error test
 * (displacements and velocities), as the algebraic quasi-static coordinates of
 * csub_dyn_modal_condense are out of it; set at set-up, it acts once csub_dyn_modal_dynamic
 * (or a checkpoint's layout) has made them dynamic: they keep their inertia, so the DAE
 * stays regular where their static equations turn singular. Persists through
 * csub_dyn_relayout; 0 = none. After csub_dyn_modal_condense (the frequencies), before
 * csub_dyn_init. energy ≠ 0: from then on the dynamic coordinates below f_cut_hz are weighed
 * in the energy norm of their motion (tolerance rtol·V + atol_v on each velocity,
 * (rtol·V + atol_v)/ω_i on each displacement, V² = Σ v_i² + ω_i² η_i²), not each by itself;
 * before that every weight is IDA's usual 1/(rtol |y_i| + atol_i).
 * Returns CSUB_OK, CSUB_EINVAL (no modal coordinates, or initialized).
 */
int csub_dyn_modal_error_cut(csub_dyn *dyn, csub_real f_cut_hz, int energy);

/**
 * Freeze λ_1's root function (csub_dyn_options.tangent_root) at the sign `sign` (±1) once
 * no more zeros are wanted (the run's verdict is decided): the buckled state's tangent
 * changes sign at kHz rates and every located zero costs a stop; 0 unfreezes.
 * Returns CSUB_OK or CSUB_EINVAL.
 */
int csub_dyn_tangent_root_hold(csub_dyn *dyn, int sign);

/**
 * Modal damping ratio `zeta` on the modal coordinates whose linear-pencil frequency is above
 * f_cut_hz (docs/dynamics.md §4h): c_i = 2 ζ ω_i on the diagonal of the reduced damping
 * (M̄ = I), added to a Rayleigh damping if there is one; the dissipated energy is a state
 * (csub_dyn_quantities.dissipated). It acts only while those coordinates are dynamic
 * (quasi-static coordinates carry no velocity), i.e. after csub_dyn_modal_dynamic. Before
 * csub_dyn_init, after csub_dyn_modal_condense. Returns CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM.
 */
int csub_dyn_modal_damp_above(csub_dyn *dyn, csub_real f_cut_hz, csub_real zeta, int *n_damped);

/*
 * The full kind's stiffness-proportional damping β K_lin set to beta during a run: the
 * post-critical step controller of full models (docs/dynamics.md §4h). The system must
 * have been created with csub_dyn_options.damping_beta_switch = 1 (the damping's pattern,
 * A_lin and the dissipated-energy state exist from the start: one pattern, one symbolic
 * analysis); before csub_dyn_init it only sets β, after
 * it IDA restarts at the current state with consistent accelerations and stresses
 * (velocities, drive work and dissipated energy continuous). Meant for the full kind (a
 * reduced kind's set_damping would reset its modal damping). CSUB_OK, CSUB_EINVAL (no
 * damping_beta_switch, no damping in the kind, beta < 0), CSUB_ENOMEM, CSUB_ECONV.
 */
int csub_dyn_damping_beta_set(csub_dyn *dyn, csub_real beta);

/*
 * Restart IDA at time t and state y_in (ny values: positions, velocities, w_hub and the
 * dissipated energy are taken from it; stresses, quasi-static coordinates and all
 * derivatives made consistent by csub_dyn_init), the counters continued. For a switch of
 * the equations at a state that another integrator reached (a generalized-α run of the
 * accuracy study switching the post-critical controller). yp_in (may be NULL): the rates
 * of the algebraic coordinates, which csub_dyn_init does not compute and
 * csub_dyn_modal_dynamic turns into the velocities of quasi-static coordinates made
 * dynamic, are taken from it. CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM, the codes of csub_dyn_init.
 */
int csub_dyn_restart(csub_dyn *dyn, csub_real t, const csub_real *y_in, const csub_real *yp_in);

#endif
