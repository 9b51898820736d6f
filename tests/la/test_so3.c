/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SO(3) tests: exp/log round trip, orthogonality, T(θ) against finite
 * differences of exp and against its power series, T⁻¹T = I, derivatives by FD. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"
#include "testlib.h"

#define PI 3.14159265358979323846

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0;
}

/* A random unit direction scaled to length phi. */
static void rand_vec(unsigned *s, double phi, double v[3])
{
  double n;
  do {
    for (int i = 0; i < 3; ++i) v[i] = 2.0 * urand(s) - 1.0;
    n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  } while (n < 0.1 || n > 1.0);
  for (int i = 0; i < 3; ++i) v[i] *= phi / n;
}

static void matmul(const double *A, const double *B, double *C)
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += A[3 * i + k] * B[3 * k + j];
      C[3 * i + j] = s;
    }
}

/* Reference: Σ_k c_k X^k with X = sign·θ̃, c_k = 1/(k + shift)! (independent of Rodrigues). */
static void series_ref(const double th[3], double sign, int shift, double *out)
{
  double X[9], P[9], Q[9];
  csub_so3_hat(th, X);
  for (int i = 0; i < 9; ++i) X[i] *= sign;
  memset(out, 0, 9 * sizeof(double));
  memset(P, 0, sizeof P);
  P[0] = P[4] = P[8] = 1.0;
  double fact = 1.0;
  for (int k = 1; k <= shift; ++k) fact *= k;
  for (int k = 0; k < 60; ++k) {
    for (int i = 0; i < 9; ++i) out[i] += P[i] / fact;
    matmul(P, X, Q);
    memcpy(P, Q, sizeof P);
    fact *= (double)(k + 1 + shift);
  }
}

static double maxdiff(const double *a, const double *b, int n)
{
  double m = 0;
  for (int i = 0; i < n; ++i) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

static double det3(const double *R)
{
  return R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
         R[2] * (R[3] * R[7] - R[4] * R[6]);
}

static void test_exp_log(void)
{
  unsigned s = 12345u;
  const double mags[] = {0.0, 1e-12, 1e-9, 1e-4,      0.05,      0.1,      0.3,
                         1.0, 2.0,   3.0,  PI - 1e-3, PI - 1e-6, PI - 1e-9};
  for (size_t m = 0; m < sizeof mags / sizeof mags[0]; ++m)
    for (int r = 0; r < 20; ++r) {
      double th[3], R[9], back[3], RtR[9], Rt[9];
      rand_vec(&s, mags[m], th);
      csub_so3_exp(th, R);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Rt[3 * i + j] = R[3 * j + i];
      matmul(Rt, R, RtR);
      double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      CHECK(maxdiff(RtR, I, 9) < 1e-15 * 4);
      CHECK_CLOSE(det3(R), 1.0, 0, 1e-15 * 4);
      /* exp against its power series Σ θ̃^k/k! */
      double Rs[9];
      series_ref(th, 1.0, 0, Rs);
      CHECK(maxdiff(R, Rs, 9) < 1e-14);
      csub_so3_log(R, back);
      /* exp is exact to ~1e-16 in R; near π the axis is recovered from the
       * symmetric part, so θ comes back to ~1e-15·π. */
      CHECK(maxdiff(back, th, 3) < 2e-15 * fmax(1.0, mags[m]) + 1e-15);
      if (maxdiff(back, th, 3) >= 2e-15 * fmax(1.0, mags[m]) + 1e-15)
        printf("  mag %g diff %g\n", mags[m], maxdiff(back, th, 3));
    }
  /* φ = π exactly: ±θ are both logarithms; check exp(log R) = R and |log| = π. */
  for (int r = 0; r < 50; ++r) {
    double th[3], R[9], back[3], R2[9];
    rand_vec(&s, PI, th);
    csub_so3_exp(th, R);
    csub_so3_log(R, back);
    csub_so3_exp(back, R2);
    CHECK(maxdiff(R, R2, 9) < 1e-14);
    CHECK_CLOSE(sqrt(back[0] * back[0] + back[1] * back[1] + back[2] * back[2]), PI, 1e-14, 0);
  }
  /* Special rotation: 180° about x. */
  double Rx[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1}, t[3];
  csub_so3_log(Rx, t);
  CHECK_CLOSE(fabs(t[0]), PI, 1e-15, 0);
  CHECK(fabs(t[1]) < 1e-15 && fabs(t[2]) < 1e-15);
  /* Angle > π wraps: log(exp(θ)) = θ − 2π n. */
  double big[3] = {0, 0, 4.0}, Rb[9], lb[3];
  csub_so3_exp(big, Rb);
  csub_so3_log(Rb, lb);
  CHECK_CLOSE(lb[2], 4.0 - 2 * PI, 1e-14, 1e-14);
}

static void test_tangent(void)
{
  unsigned s = 777u;
  const double mags[] = {0.0,    1e-9, 1e-4, 0.05, 0.0999999, 0.1000001, 0.3, 0.4999,
                         0.5001, 1.0,  2.0,  3.0,  PI,        4.0,       6.0};
  for (size_t m = 0; m < sizeof mags / sizeof mags[0]; ++m)
    for (int r = 0; r < 10; ++r) {
      double th[3], T[9], Ti[9], P[9];
      rand_vec(&s, mags[m], th);
      csub_so3_tangent(th, T);
      /* T against the power series Σ (−θ̃)^k/(k+1)! (right Jacobian). */
      double Ts[9];
      series_ref(th, -1.0, 1, Ts);
      CHECK(maxdiff(T, Ts, 9) < 1e-14);
      /* Columns of T from R⁻¹ ∂R/∂θ_j by central differences: R⁻¹dR = hat(T dθ). */
      const double h = 1e-6;
      for (int j = 0; j < 3; ++j) {
        double tp[3], tm[3], Rp[9], Rm[9], R[9], dR[9], Rt[9], W[9], w[3];
        memcpy(tp, th, sizeof tp);
        memcpy(tm, th, sizeof tm);
        tp[j] += h;
        tm[j] -= h;
        csub_so3_exp(tp, Rp);
        csub_so3_exp(tm, Rm);
        csub_so3_exp(th, R);
        for (int i = 0; i < 9; ++i) dR[i] = (Rp[i] - Rm[i]) / (2 * h);
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) Rt[3 * i + k] = R[3 * k + i];
        matmul(Rt, dR, W);
        /* W must be skew */
        CHECK(fabs(W[1] + W[3]) < 1e-8 && fabs(W[2] + W[6]) < 1e-8 && fabs(W[0]) < 1e-8);
        csub_so3_vee(W, w);
        for (int i = 0; i < 3; ++i) CHECK_CLOSE(w[i], T[3 * i + j], 0, 2e-9);
      }
      /* T⁻¹ T = I below 2π */
      CHECK_OK(csub_so3_tangent_inv(th, Ti));
      matmul(Ti, T, P);
      double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      CHECK(maxdiff(P, I, 9) < 1e-12 * (1.0 + 1.0 / (2 * PI - mags[m])));
      /* apply variants against the matrices */
      double v[3], a1[3], a2[3];
      rand_vec(&s, 1.3, v);
      csub_so3_tangent_apply(th, v, a1);
      csub_so3_rotate(T, v, a2);
      CHECK(maxdiff(a1, a2, 3) < 1e-15 * 8);
      CHECK_OK(csub_so3_tangent_inv_apply(th, v, a1));
      csub_so3_rotate(Ti, v, a2);
      CHECK(maxdiff(a1, a2, 3) < 1e-14);
      /* derivatives of T v and T⁻¹ v w.r.t. θ by central differences */
      double D[9], Di[9];
      csub_so3_tangent_apply_deriv(th, v, D);
      CHECK_OK(csub_so3_tangent_inv_apply_deriv(th, v, Di));
      const double hd = 1e-5;
      for (int j = 0; j < 3; ++j) {
        double tp[3], tm[3], fp[3], fm[3], gp[3], gm[3];
        memcpy(tp, th, sizeof tp);
        memcpy(tm, th, sizeof tm);
        tp[j] += hd;
        tm[j] -= hd;
        csub_so3_tangent_apply(tp, v, fp);
        csub_so3_tangent_apply(tm, v, fm);
        csub_so3_tangent_inv_apply(tp, v, gp);
        csub_so3_tangent_inv_apply(tm, v, gm);
        for (int i = 0; i < 3; ++i) {
          CHECK_CLOSE(D[3 * i + j], (fp[i] - fm[i]) / (2 * hd), 0, 1e-8);
          CHECK_CLOSE(Di[3 * i + j], (gp[i] - gm[i]) / (2 * hd), 1e-7, 1e-8);
        }
      }
    }
  /* Singularity of T⁻¹ at 2π is reported. */
  double th[3] = {0, 2 * PI, 0}, Ti[9], v[3] = {1, 2, 3}, o[3];
  CHECK(csub_so3_tangent_inv(th, Ti) == CSUB_ERANGE);
  CHECK(csub_so3_tangent_inv_apply(th, v, o) == CSUB_ERANGE);
  CHECK(csub_so3_tangent_inv_apply_deriv(th, v, Ti) == CSUB_ERANGE);
}

/* Kinematics: R(t) = R_ref exp(θ̃(t)) with θ(t) a curve; Ω from Rᵀ Ṙ (FD) equals T θ̇. */
static void test_kinematics_and_compose(void)
{
  double Rref[9], a[3] = {0.3, -1.1, 0.7};
  csub_so3_exp(a, Rref);
  double t0 = 0.4, h = 1e-6;
  double th0[3], thp[3], thm[3], thd[3];
  for (int i = 0; i < 3; ++i) {
    double w = 1.0 + i;
    th0[i] = sin(w * t0) + 0.5 * i;
    thp[i] = sin(w * (t0 + h)) + 0.5 * i;
    thm[i] = sin(w * (t0 - h)) + 0.5 * i;
    thd[i] = w * cos(w * t0);
  }
  double R0[9], Rp[9], Rm[9], dR[9], W[9], Om[3], OmT[3], T[9];
  csub_so3_compose_exp(Rref, th0, R0);
  csub_so3_compose_exp(Rref, thp, Rp);
  csub_so3_compose_exp(Rref, thm, Rm);
  for (int i = 0; i < 9; ++i) dR[i] = (Rp[i] - Rm[i]) / (2 * h);
  csub_so3_compose_tn(R0, dR, W);
  csub_so3_vee(W, Om);
  csub_so3_tangent(th0, T);
  csub_so3_rotate(T, thd, OmT);
  for (int i = 0; i < 3; ++i) CHECK_CLOSE(Om[i], OmT[i], 0, 1e-8);
  /* compose helpers: A Bᵀ B = A, Rᵀ(R v) = v */
  double B[9], C[9], D[9], v[3] = {1, -2, 0.5}, Rv[3], back[3];
  csub_so3_exp(thd, B);
  csub_so3_compose_nt(Rref, B, C);
  csub_so3_compose(C, B, D);
  CHECK(maxdiff(D, Rref, 9) < 1e-15 * 8);
  csub_so3_rotate(Rref, v, Rv);
  csub_so3_rotate_t(Rref, Rv, back);
  CHECK(maxdiff(back, v, 3) < 1e-15 * 8);
  /* aliasing: out == input */
  csub_so3_compose(C, B, C);
  CHECK(maxdiff(C, Rref, 9) < 1e-15 * 8);
}

int main(void)
{
  test_exp_log();
  test_tangent();
  test_kinematics_and_compose();
  return csub_test_summary("test_so3");
}
