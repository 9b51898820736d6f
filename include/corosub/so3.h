/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file so3.h
 * @brief Rotations: hat/vee, exponential and logarithm of SO(3), the tangent
 *        operator T(θ), its inverse and their derivatives (seed Appendix, Eqs. A8–A16).
 *
 * Storage: a 3×3 matrix is a flat `csub_real[9]` in ROW-major order,
 * `R[3*i + j] = R_ij`. Vectors are `csub_real[3]`. Angles in radians.
 * All functions are pure (no allocation, no state) and allow the output to
 * alias an input unless stated otherwise.
 *
 * Convention (left-invariant, "material" angular velocity, seed Eq. A14):
 * a node's orientation is
 *
 *     R(t) = R_ref · exp(θ̃(t)),        Ω̃ = Rᵀ Ṙ  (left-invariant, body frame)
 *
 * with the chart vector θ (rotation vector, φ = |θ|, axis n = θ/φ). Then
 *
 *     Ω = T(θ) θ̇,   T(θ) = I − (1 − cos φ)/φ² θ̃ + (φ − sin φ)/φ³ θ̃²,
 *
 * i.e. exp(−θ̃) d exp(θ̃) = hat(T(θ) dθ) (T is the "right Jacobian" of SO(3)).
 * The spatial (right-invariant, Eq. A13) velocity is ω = R Ω = R_ref T(θ)ᵀ θ̇.
 * T(θ) is invertible for φ < 2π; T⁻¹ is
 *
 *     T⁻¹(θ) = I + ½ θ̃ + (1/φ² − cot(φ/2)/(2φ)) θ̃²,
 *
 * singular at φ = 2π (and its multiples). Keep |θ| ≤ π by re-basing the chart
 * (R_ref ← R_ref exp(θ̃), θ ← 0; Ω is unchanged by re-basing).
 *
 * Near φ = 0 every coefficient is evaluated from its Taylor series, so the
 * functions are smooth and accurate to rounding through θ = 0.
 */
#ifndef COROSUB_SO3_H
#define COROSUB_SO3_H

#include "corosub/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Skew matrix: out = ṽ with ṽ w = v × w. */
CSUB_API void csub_so3_hat(const csub_real v[3], csub_real out[9]);

/** Axial vector of the skew part of S: out = vee(½(S − Sᵀ)). */
CSUB_API void csub_so3_vee(const csub_real S[9], csub_real out[3]);

/**
 * Exponential map (Rodrigues, seed Eq. A9):
 * R = I + (sin φ/φ) θ̃ + (1 − cos φ)/φ² θ̃². Any θ (no range restriction).
 */
CSUB_API void csub_so3_exp(const csub_real theta[3], csub_real R[9]);

/**
 * Logarithm: the rotation vector θ with exp(θ̃) = R and |θ| ∈ [0, π].
 * R must be orthogonal with det 1 (to rounding). Near φ = 0 the skew part is
 * used; for φ > π/2 the axis comes from the symmetric part R + Rᵀ (well
 * conditioned up to φ = π) and only its sign from the skew part. At φ = π
 * exactly both ±θ are logarithms; either may be returned.
 */
CSUB_API void csub_so3_log(const csub_real R[9], csub_real theta[3]);

/** Tangent operator T(θ) (see the file comment). Any θ. */
CSUB_API void csub_so3_tangent(const csub_real theta[3], csub_real T[9]);

/**
 * Inverse tangent operator T⁻¹(θ).
 * @return CSUB_OK; CSUB_ERANGE if |θ| ≥ 2π − 1e-6 (T singular; Tinv is then
 *         left unchanged). Re-base the chart long before that.
 */
CSUB_API int csub_so3_tangent_inv(const csub_real theta[3], csub_real Tinv[9]);

/** out = T(θ) v without forming T. */
CSUB_API void csub_so3_tangent_apply(const csub_real theta[3], const csub_real v[3],
                                     csub_real out[3]);

/** out = T⁻¹(θ) v. Returns CSUB_OK or CSUB_ERANGE as csub_so3_tangent_inv (out unchanged). */
CSUB_API int csub_so3_tangent_inv_apply(const csub_real theta[3], const csub_real v[3],
                                        csub_real out[3]);

/**
 * Derivative of T(θ)·v with respect to θ at fixed v:
 * D_ij = ∂(T(θ) v)_i / ∂θ_j (row-major 3×3). Used in Jacobians of Ω = T(θ) θ̇.
 * D may not alias theta or v.
 */
CSUB_API void csub_so3_tangent_apply_deriv(const csub_real theta[3], const csub_real v[3],
                                           csub_real D[9]);

/**
 * Derivative of T⁻¹(θ)·v with respect to θ at fixed v (Jacobian of θ̇ = T⁻¹Ω).
 * D may not alias theta or v.
 * @return CSUB_OK or CSUB_ERANGE (|θ| ≥ 2π − 1e-6; D unchanged).
 */
CSUB_API int csub_so3_tangent_inv_apply_deriv(const csub_real theta[3], const csub_real v[3],
                                              csub_real D[9]);

/** out = A B. */
CSUB_API void csub_so3_compose(const csub_real A[9], const csub_real B[9], csub_real out[9]);
/** out = Aᵀ B (relative rotation from A to B). */
CSUB_API void csub_so3_compose_tn(const csub_real A[9], const csub_real B[9], csub_real out[9]);
/** out = A Bᵀ. */
CSUB_API void csub_so3_compose_nt(const csub_real A[9], const csub_real B[9], csub_real out[9]);
/** out = R exp(θ̃): the pose update / chart re-basing of the file comment. */
CSUB_API void csub_so3_compose_exp(const csub_real R[9], const csub_real theta[3],
                                   csub_real out[9]);
/** out = R v. */
CSUB_API void csub_so3_rotate(const csub_real R[9], const csub_real v[3], csub_real out[3]);
/** out = Rᵀ v. */
CSUB_API void csub_so3_rotate_t(const csub_real R[9], const csub_real v[3], csub_real out[3]);

#ifdef __cplusplus
}
#endif
#endif
