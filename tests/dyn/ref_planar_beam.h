/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Independent reference for the spin-up beam: geometrically exact planar beam, explicit. */
#ifndef CSUB_TEST_REF_PLANAR_BEAM_H
#define CSUB_TEST_REF_PLANAR_BEAM_H

typedef struct ref_beam {
  double L, EA, GA, EI, rhoA, rhoI; /* SI */
  double omega_s, t_s;              /* spin-up law */
} ref_beam;

/* Spin-up law ψ(t) of Simo & Vu-Quoc (1986) with ψ, ψ', ψ'' into out[3]. */
void ref_spinup_law(const ref_beam *b, double t, double out[3]);

/**
 * Transverse tip deflection relative to the rotating undeformed axis, v(t) =
 * (R(ψ)ᵀ r_tip)·e_y, of a geometrically exact planar (Simo–Reissner) beam in
 * absolute nodal coordinates (x, y, θ): n_el two-node elements with one-point
 * (reduced) quadrature, lumped translational and rotary mass, root node driven
 * by ψ(t), integrated with the explicit central-difference (velocity Verlet)
 * scheme with step dt. Samples v at t = k·sample_dt, k = 0..n_samples-1.
 * Returns 0, or -1 on allocation failure or a non-finite state (dt too large).
 */
int ref_spinup_tip(const ref_beam *b, int n_el, double dt, double sample_dt, int n_samples,
                   double *v);
#endif
