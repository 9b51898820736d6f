/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SO(3): exp/log, tangent operator T(θ), its inverse and derivatives (seed Eqs. A8–A14). */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"

#define SO3_PI 3.14159265358979323846
#define SO3_TWO_PI 6.28318530717958647692

/* Below these angles the coefficients come from their Taylor series: the
 * closed forms lose digits to cancellation (a, b, c lose ~log10(1/φ²) digits,
 * their derivatives ~log10(1/φ⁴)). The series below are truncated so that the
 * first omitted term is below 1e-16 relative at the threshold. */
#define SO3_SERIES_PHI 0.1
#define SO3_SERIES_PHI_DERIV 0.5

/* Coefficients of exp and T as functions of φ (x = φ²):
 * s = sin φ/φ, a = (1 − cos φ)/φ², b = (φ − sin φ)/φ³,
 * c = 1/φ² − cot(φ/2)/(2φ) (the θ̃² coefficient of T⁻¹). */
typedef struct {
  double s, a, b;
} so3_coef;

static double poly(const double *c, int n, double x)
{
  double r = c[n - 1];
  for (int k = n - 2; k >= 0; --k) r = r * x + c[k];
  return r;
}

static so3_coef so3_coefficients(double phi)
{
  so3_coef k;
  if (phi < SO3_SERIES_PHI) {
    double x = phi * phi;
    static const double cs[] = {1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880};
    static const double ca[] = {0.5, -1.0 / 24, 1.0 / 720, -1.0 / 40320, 1.0 / 3628800};
    static const double cb[] = {1.0 / 6, -1.0 / 120, 1.0 / 5040, -1.0 / 362880, 1.0 / 39916800};
    k.s = poly(cs, 5, x);
    k.a = poly(ca, 5, x);
    k.b = poly(cb, 5, x);
  } else {
    double h = sin(0.5 * phi);
    k.s = sin(phi) / phi;
    k.a = 2.0 * h * h / (phi * phi); /* 1 − cos φ = 2 sin²(φ/2): no cancellation */
    k.b = (phi - sin(phi)) / (phi * phi * phi);
  }
  return k;
}

static double so3_coef_c(double phi)
{
  if (phi < SO3_SERIES_PHI) {
    static const double cc[] = {1.0 / 12, 1.0 / 720, 1.0 / 30240, 1.0 / 1209600, 1.0 / 47900160};
    return poly(cc, 5, phi * phi);
  }
  return 1.0 / (phi * phi) - 0.5 / (phi * tan(0.5 * phi));
}

/* Derivatives divided by φ: a'(φ)/φ, b'(φ)/φ, c'(φ)/φ (so ∂a/∂θ = (a'/φ) θᵀ). */
static void so3_coef_deriv(double phi, double *da, double *db, double *dc)
{
  if (phi < SO3_SERIES_PHI_DERIV) {
    double x = phi * phi;
    static const double cda[] = {
        -1.0 / 12,       1.0 / 180,          -1.0 / 6720,           1.0 / 453600,
        -1.0 / 47900160, 1.0 / 7264857600.0, -1.0 / 1494484992000.0};
    static const double cdb[] = {
        -1.0 / 60,        1.0 / 1260,           -1.0 / 60480,           1.0 / 4989600,
        -1.0 / 622702080, 1.0 / 108972864000.0, -1.0 / 25406244864000.0};
    static const double cdc[] = {1.0 / 360,
                                 1.0 / 7560,
                                 1.0 / 201600,
                                 1.0 / 5987520,
                                 691.0 / 130767436800.0,
                                 1.0 / 6227020800.0,
                                 3617.0 / 762187345920000.0,
                                 43867.0 / 319318388573184000.0};
    if (da) *da = poly(cda, 7, x);
    if (db) *db = poly(cdb, 7, x);
    if (dc) *dc = poly(cdc, 8, x);
    return;
  }
  double s = sin(phi), h = sin(0.5 * phi);
  double omc = 2.0 * h * h; /* 1 − cos φ */
  double p2 = phi * phi, p3 = p2 * phi, p4 = p2 * p2;
  if (da) *da = s / p3 - 2.0 * omc / p4;
  if (db) *db = omc / p4 - 3.0 * (phi - s) / (p4 * phi);
  if (dc) {
    /* c' = −2/φ³ + cot(φ/2)/(2φ²) + 1/(4φ sin²(φ/2)) */
    double dcp = -2.0 / p3 + 0.5 / (p2 * tan(0.5 * phi)) + 0.25 / (phi * h * h);
    *dc = dcp / phi;
  }
}

static double norm3(const csub_real v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void cross3(const csub_real a[3], const csub_real b[3], csub_real out[3])
{
  csub_real t0 = a[1] * b[2] - a[2] * b[1];
  csub_real t1 = a[2] * b[0] - a[0] * b[2];
  csub_real t2 = a[0] * b[1] - a[1] * b[0];
  out[0] = t0;
  out[1] = t1;
  out[2] = t2;
}

void csub_so3_hat(const csub_real v[3], csub_real out[9])
{
  csub_real x = v[0], y = v[1], z = v[2];
  out[0] = 0.0;
  out[1] = -z;
  out[2] = y;
  out[3] = z;
  out[4] = 0.0;
  out[5] = -x;
  out[6] = -y;
  out[7] = x;
  out[8] = 0.0;
}

void csub_so3_vee(const csub_real S[9], csub_real out[3])
{
  csub_real x = 0.5 * (S[7] - S[5]);
  csub_real y = 0.5 * (S[2] - S[6]);
  csub_real z = 0.5 * (S[3] - S[1]);
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

/* M = I + p θ̃ + q θ̃², with θ̃² = θθᵀ − φ² I. */
static void so3_poly_matrix(const csub_real t[3], double p, double q, csub_real M[9])
{
  double x = t[0], y = t[1], z = t[2];
  double pp = x * x + y * y + z * z;
  M[0] = 1.0 + q * (x * x - pp);
  M[4] = 1.0 + q * (y * y - pp);
  M[8] = 1.0 + q * (z * z - pp);
  M[1] = q * x * y - p * z;
  M[3] = q * x * y + p * z;
  M[2] = q * x * z + p * y;
  M[6] = q * x * z - p * y;
  M[5] = q * y * z - p * x;
  M[7] = q * y * z + p * x;
}

void csub_so3_exp(const csub_real theta[3], csub_real R[9])
{
  csub_real t[3] = {theta[0], theta[1], theta[2]};
  so3_coef k = so3_coefficients(norm3(t));
  so3_poly_matrix(t, k.s, k.a, R);
}

void csub_so3_log(const csub_real R[9], csub_real theta[3])
{
  /* w = vee(½(R − Rᵀ)) = sin φ · n ; tr R = 1 + 2 cos φ. */
  csub_real w[3];
  csub_so3_vee(R, w);
  double sinphi = norm3(w);
  double cosphi = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  double phi = atan2(sinphi, cosphi);
  if (cosphi >= 0.0) {
    /* φ ≤ π/2: θ = φ/sin φ · w, the factor from its series near 0. */
    double f = phi < SO3_SERIES_PHI ? 1.0 / so3_coefficients(phi).s : phi / sinphi;
    if (sinphi == 0.0) f = 1.0;
    theta[0] = f * w[0];
    theta[1] = f * w[1];
    theta[2] = f * w[2];
    return;
  }
  /* φ > π/2: ½(R + Rᵀ) − cos φ I = (1 − cos φ) n nᵀ, with 1 − cos φ ∈ (1, 2]. */
  double omc = 1.0 - cosphi;
  double B[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      B[3 * i + j] = 0.5 * (R[3 * i + j] + R[3 * j + i]) - (i == j ? cosphi : 0.0);
  int kcol = 0;
  if (B[4] > B[3 * kcol + kcol]) kcol = 1;
  if (B[8] > B[3 * kcol + kcol]) kcol = 2;
  double scale = 1.0 / sqrt(B[3 * kcol + kcol] * omc);
  csub_real n[3] = {B[kcol] * scale, B[3 + kcol] * scale, B[6 + kcol] * scale};
  double nn = norm3(n);
  double sgn = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) theta[i] = sgn * phi * n[i] / nn;
}

void csub_so3_tangent(const csub_real theta[3], csub_real T[9])
{
  csub_real t[3] = {theta[0], theta[1], theta[2]};
  so3_coef k = so3_coefficients(norm3(t));
  so3_poly_matrix(t, -k.a, k.b, T);
}

int csub_so3_tangent_inv(const csub_real theta[3], csub_real Tinv[9])
{
  csub_real t[3] = {theta[0], theta[1], theta[2]};
  double phi = norm3(t);
  if (phi >= SO3_TWO_PI - 1e-6) return CSUB_ERANGE;
  so3_poly_matrix(t, 0.5, so3_coef_c(phi), Tinv);
  return CSUB_OK;
}

/* out = v + p θ×v + q θ×(θ×v). */
static void so3_poly_apply(const csub_real t[3], const csub_real v[3], double p, double q,
                           csub_real out[3])
{
  csub_real tv[3], ttv[3];
  cross3(t, v, tv);
  cross3(t, tv, ttv);
  for (int i = 0; i < 3; ++i) out[i] = v[i] + p * tv[i] + q * ttv[i];
}

void csub_so3_tangent_apply(const csub_real theta[3], const csub_real v[3], csub_real out[3])
{
  so3_coef k = so3_coefficients(norm3(theta));
  so3_poly_apply(theta, v, -k.a, k.b, out);
}

int csub_so3_tangent_inv_apply(const csub_real theta[3], const csub_real v[3], csub_real out[3])
{
  double phi = norm3(theta);
  if (phi >= SO3_TWO_PI - 1e-6) return CSUB_ERANGE;
  so3_poly_apply(theta, v, 0.5, so3_coef_c(phi), out);
  return CSUB_OK;
}

/* ∂/∂θ [v + p(φ) θ×v + q(φ) θ×(θ×v)] with dp = p'/φ, dq = q'/φ:
 *   p (−ṽ) + dp (θ×v) θᵀ + q (θ vᵀ + (θ·v) I − 2 v θᵀ) + dq (θ×(θ×v)) θᵀ,
 * using θ×v = −ṽθ and θ×(θ×v) = θ(θ·v) − v(θ·θ). */
static void so3_poly_deriv(const csub_real t[3], const csub_real v[3], double p, double q,
                           double dp, double dq, csub_real D[9])
{
  csub_real tv[3], ttv[3], vh[9];
  cross3(t, v, tv);
  cross3(t, tv, ttv);
  csub_so3_hat(v, vh);
  double tdotv = t[0] * v[0] + t[1] * v[1] + t[2] * v[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      D[3 * i + j] = -p * vh[3 * i + j] + dp * tv[i] * t[j] +
                     q * (t[i] * v[j] + (i == j ? tdotv : 0.0) - 2.0 * v[i] * t[j]) +
                     dq * ttv[i] * t[j];
}

void csub_so3_tangent_apply_deriv(const csub_real theta[3], const csub_real v[3], csub_real D[9])
{
  double phi = norm3(theta), da, db;
  so3_coef k = so3_coefficients(phi);
  so3_coef_deriv(phi, &da, &db, NULL);
  so3_poly_deriv(theta, v, -k.a, k.b, -da, db, D);
}

int csub_so3_tangent_inv_apply_deriv(const csub_real theta[3], const csub_real v[3], csub_real D[9])
{
  double phi = norm3(theta), dc;
  if (phi >= SO3_TWO_PI - 1e-6) return CSUB_ERANGE;
  so3_coef_deriv(phi, NULL, NULL, &dc);
  so3_poly_deriv(theta, v, 0.5, so3_coef_c(phi), 0.0, dc, D);
  return CSUB_OK;
}

/* C = op(A) op(B), ta/tb select transposes; via a temporary so out may alias. */
static void mat3_mul(const csub_real A[9], int ta, const csub_real B[9], int tb, csub_real out[9])
{
  csub_real C[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) {
        double a = ta ? A[3 * k + i] : A[3 * i + k];
        double b = tb ? B[3 * j + k] : B[3 * k + j];
        s += a * b;
      }
      C[3 * i + j] = s;
    }
  memcpy(out, C, sizeof C);
}

void csub_so3_compose(const csub_real A[9], const csub_real B[9], csub_real out[9])
{
  mat3_mul(A, 0, B, 0, out);
}

void csub_so3_compose_tn(const csub_real A[9], const csub_real B[9], csub_real out[9])
{
  mat3_mul(A, 1, B, 0, out);
}

void csub_so3_compose_nt(const csub_real A[9], const csub_real B[9], csub_real out[9])
{
  mat3_mul(A, 0, B, 1, out);
}

void csub_so3_compose_exp(const csub_real R[9], const csub_real theta[3], csub_real out[9])
{
  csub_real E[9];
  csub_so3_exp(theta, E);
  mat3_mul(R, 0, E, 0, out);
}

void csub_so3_rotate(const csub_real R[9], const csub_real v[3], csub_real out[3])
{
  csub_real t[3];
  for (int i = 0; i < 3; ++i) t[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
  memcpy(out, t, sizeof t);
}

void csub_so3_rotate_t(const csub_real R[9], const csub_real v[3], csub_real out[3])
{
  csub_real t[3];
  for (int i = 0; i < 3; ++i) t[i] = R[i] * v[0] + R[3 + i] * v[1] + R[6 + i] * v[2];
  memcpy(out, t, sizeof t);
}
