/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact rigid motions stay strain-free (corotated velocity, seed Eq. 17, docs/theory.md §2a) and the full model's β energy balance. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lapacke.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "dyn/substructure.h"
#include "dyn_fixtures.h"
#include "test_flex_fixtures.h"
#include "testlib.h"

static csub_context *ctx;

/* A substructure kind on a prescribed frame, integrated by backward Euler with Newton on
 * the kind's exact Jacobian (dense LU): the frame may translate, which csub_dyn cannot. */
typedef struct stepper {
  const csub_dyn_sub_kind *kind;
  void *self;
  csub_index n, nnz;
  const csub_index *cp, *ri;
  double *q, *v, *q1, *v1, *a1, *f, *Kq, *Dv, *J, *dq;
  lapack_int *piv;
} stepper;

static int stepper_init(stepper *s, const csub_dyn_sub_kind *kind, void *self)
{
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->self = self;
  s->n = kind->n_coords(self);
  kind->pattern(self, &s->nnz, &s->cp, &s->ri);
  size_t n = (size_t)s->n;
  s->q = calloc(n, sizeof(double)), s->v = calloc(n, sizeof(double));
  s->q1 = calloc(n, sizeof(double)), s->v1 = calloc(n, sizeof(double));
  s->a1 = calloc(n, sizeof(double)), s->f = calloc(n, sizeof(double));
  s->dq = calloc(n, sizeof(double));
  s->Kq = calloc((size_t)s->nnz, sizeof(double)), s->Dv = calloc((size_t)s->nnz, sizeof(double));
  s->J = calloc(n * n, sizeof(double));
  s->piv = calloc(n, sizeof *s->piv);
  return s->q && s->v && s->q1 && s->v1 && s->a1 && s->f && s->dq && s->Kq && s->Dv && s->J &&
                 s->piv
             ? 0
             : 1;
}

static void stepper_free(stepper *s)
{
  free(s->q), free(s->v), free(s->q1), free(s->v1), free(s->a1), free(s->f), free(s->dq);
  free(s->Kq), free(s->Dv), free(s->J), free(s->piv);
  if (s->kind && s->self) s->kind->destroy(s->self);
}

/* One backward-Euler step to the frame state fr: q1 with v1 = (q1 − q)/h, a1 = (v1 − v)/h,
 * f(q1, v1, a1) = 0. Returns the Newton iterations (< 0 on failure). */
static int stepper_step(stepper *s, const csub_dyn_frame_state *fr, double h)
{
  const csub_index n = s->n;
  memcpy(s->q1, s->q, (size_t)n * sizeof *s->q);
  for (int it = 1; it <= 12; it++) {
    for (csub_index i = 0; i < n; i++) {
      s->v1[i] = (s->q1[i] - s->q[i]) / h;
      s->a1[i] = (s->v1[i] - s->v[i]) / h;
    }
    int rc = s->kind->forces(s->self, fr, s->q1, s->v1, s->a1, s->f, NULL);
    if (rc == CSUB_OK) rc = s->kind->jacobian(s->self, fr, s->q1, s->v1, 1 / h, s->Kq, s->Dv);
    if (rc) {
      printf("test_rigid_motion_exact: %s kind: forces/jacobian status %d\n", s->kind->name, rc);
      return -1;
    }
    memset(s->J, 0, (size_t)n * n * sizeof *s->J);
    for (csub_index c = 0; c < n; c++)
      for (csub_index k = s->cp[c]; k < s->cp[c + 1]; k++)
        s->J[s->ri[k] + n * c] = s->Kq[k] + s->Dv[k] / h;
    for (csub_index i = 0; i < n; i++) s->dq[i] = -s->f[i];
    if (LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, s->J, (lapack_int)n, s->piv, s->dq,
                      (lapack_int)n)) {
      printf("test_rigid_motion_exact: %s kind: singular iteration matrix\n", s->kind->name);
      return -1;
    }
    double dmax = 0, qmax = 0;
    for (csub_index i = 0; i < n; i++) {
      s->q1[i] += s->dq[i];
      dmax = fmax(dmax, fabs(s->dq[i]));
      qmax = fmax(qmax, fabs(s->q1[i]));
    }
    if (dmax <= 1e-10 * qmax || dmax <= 1e-18) { /* round-off of f / K near q = 0 */
      for (csub_index i = 0; i < n; i++) {
        s->v[i] = (s->q1[i] - s->q[i]) / h;
        s->q[i] = s->q1[i];
      }
      return it;
    }
  }
  printf("test_rigid_motion_exact: %s kind: Newton did not converge\n", s->kind->name);
  return -1;
}

/* The frame of an exact rigid motion: R(t) = exp(t Ω̃) (Ω constant in the frame), origin
 * x(t) = V t (V constant, global): v_0 = Rᵀ V, its rate −Ω × v_0 (frame components). */
static void rigid_frame(const double om[3], const double V[3], double t, csub_dyn_frame_state *fr)
{
  double th[3] = {om[0] * t, om[1] * t, om[2] * t}, R[9];
  csub_so3_exp(th, R);
  memset(fr, 0, sizeof *fr);
  csub_so3_rotate_t(R, V, fr->v0);
  memcpy(fr->omega, om, sizeof fr->omega);
  fr->a0[0] = -(om[1] * fr->v0[2] - om[2] * fr->v0[1]);
  fr->a0[1] = -(om[2] * fr->v0[0] - om[0] * fr->v0[2]);
  fr->a0[2] = -(om[0] * fr->v0[1] - om[1] * fr->v0[0]);
}

/* Integrate 0..T from q = 0 at rest (relative to the frame); max |u| of the tip point
 * (displacements and rotations) over the run and its final value. */
static int run_rigid(stepper *s, const double om[3], const double V[3], double T, double h,
                     csub_index tip, double *umax, double ufin[6])
{
  *umax = 0;
  int steps = (int)lround(T / h);
  for (int k = 1; k <= steps; k++) {
    csub_dyn_frame_state fr;
    rigid_frame(om, V, k * h, &fr);
    if (stepper_step(s, &fr, h) < 0) return 1;
    double u[6];
    s->kind->point_value(s->self, s->q, tip, u);
    for (int d = 0; d < 6; d++) *umax = fmax(*umax, fabs(u[d]));
    if (ufin) memcpy(ufin, u, sizeof u);
  }
  return 0;
}

/* Ψ = identity on the displacement unknowns (CONDENSED): all modes of the clamped beam. */
static csub_reduced *all_modes(csub_fe_model *fe)
{
  csub_index N = csub_fe_n_unknowns(fe), nu = 0;
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int d = 0; d < 6; d++) nu += csub_fe_dof_index(fe, p, d) >= 0;
  double *U = calloc((size_t)(N * nu), sizeof *U);
  csub_index c = 0;
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int d = 0; d < 6; d++) {
      csub_index i = csub_fe_dof_index(fe, p, d);
      if (i >= 0) U[i + N * c++] = 1;
    }
  csub_reduced *r = NULL;
  if (csub_reduced_create(ctx, fe, (int)nu, U, NULL, 0, CSUB_STRESS_CONDENSED, &r)) r = NULL;
  free(U);
  return r;
}

static const double AXES[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

/* Kind k (0 full, 1 reduced with all modes, 2 reduced with 6 natural modes) on beam fe. */
static int make_kind(int k, csub_fe_model *fe, csub_reduced *red_all, csub_reduced *red_nat,
                     stepper *s)
{
  const double o[3] = {0, 0, 0};
  void *self = NULL;
  int rc =
      k == 0 ? csub_dyn_sub_full_create(ctx, fe, o, 3, AXES, &self)
             : csub_dyn_sub_reduced_create(ctx, k == 1 ? red_all : red_nat, fe, o, 3, AXES, &self);
  if (rc) return rc;
  return stepper_init(s, k == 0 ? &csub_dyn_sub_full : &csub_dyn_sub_reduced, self);
}

static const char *KIND_NAME[3] = {"full", "reduced (all modes)", "reduced (6 natural modes)"};

/* 1. Spin about the beam axis + sideways translation of the frame: q ≡ 0 exactly (every
 *    point on the axis: no acceleration; the Hermite field Ω × u is nodal for Ω ∥ axis). */
static void spin_translation(void)
{
  beam_data b = {2, 2.8e6, 1e6, 1.4e3, 1.2, 70e9, 0.3, 1};
  csub_index tip;
  const double o[3] = {0, 0, 0};
  csub_fe_model *fe = fixture_beam(ctx, &b, 8, o, NULL, 0.0, &tip);
  CHECK(fe != NULL);
  if (!fe) return;
  csub_reduced *ra = all_modes(fe), *rn = NULL;
  csub_index root = 0;
  csub_reduce_options ro = {.natural_modes = 6};
  CHECK_OK(csub_reduce_build(ctx, fe, 1, &root, &ro, &rn, NULL));
  CHECK(ra && rn);
  const double om[3] = {6.0, 0, 0}, V[3] = {0.3, 2.0, -1.5};
  for (int k = 0; k < 3 && ra && rn; k++) {
    stepper s;
    CHECK_OK(make_kind(k, fe, ra, rn, &s));
    double umax = 0;
    CHECK_OK(run_rigid(&s, om, V, 2.0, 1e-2, tip, &umax, NULL));
    printf("test_rigid_motion_exact: %s, spin 6 rad/s about the beam axis + sideways "
           "translation |V| = %.3g m/s, 0-2 s: max |u_tip|, |theta_tip| = %.3g\n",
           KIND_NAME[k], sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]), umax);
    CHECK(umax < 1e-10);
    stepper_free(&s);
  }
  csub_reduced_free(&ra);
  csub_reduced_free(&rn);
  csub_fe_model_free(&fe);
}

/* 2. Oblique spin Ω (not along the axis) + translation on stiff beams: the exact answer is
 *    the cantilever under its centrifugal load, transverse p(s) = −ρA ω_x s Ω_⊥, tip
 *    deflection p_L L⁴/(8 EI)·(11/15) + p_L L²/(3 GA) (Euler–Bernoulli + shear, linear
 *    load): u → 0 like 1/stiffness, and u·stiffness → the closed form. */
static void oblique(void)
{
  const double om[3] = {3.0, 2.0, -1.0}, V[3] = {0.3, 2.0, -1.5}, Lb = 2, rhoA = 1.2;
  double prev = 0;
  for (int pass = 0; pass < 2; pass++) {
    const double sc = pass == 0 ? 1e2 : 1e3; /* stiffness scale */
    beam_data b = {Lb, 2.8e6 * sc, 1e6 * sc, 1.4e3 * sc, rhoA, 70e9, 0.3, 1};
    csub_index tip;
    const double o[3] = {0, 0, 0};
    csub_fe_model *fe = fixture_beam(ctx, &b, 8, o, NULL, 0.0, &tip);
    CHECK(fe != NULL);
    if (!fe) return;
    const double pL = rhoA * Lb * om[0]; /* magnitude per |Ω_⊥| component, sign below */
    double want[3] = {0, 0, 0};
    for (int c = 1; c < 3; c++)
      want[c] = -pL * om[c] * (11.0 * pow(Lb, 4) / (120.0 * b.EI) + Lb * Lb / (3.0 * b.GA));
    for (int k = 0; k < 1; k++) {
      stepper s;
      CHECK_OK(make_kind(k, fe, NULL, NULL, &s));
      double umax = 0, u[6] = {0};
      CHECK_OK(run_rigid(&s, om, V, 0.5, 2e-3, tip, &umax, u));
      double err = hypot(u[1] - want[1], u[2] - want[2]), ref = hypot(want[1], want[2]);
      printf("test_rigid_motion_exact: %s, oblique spin (3, 2, -1) rad/s + translation, "
             "stiffness x%g: tip (%.4e, %.4e) m, closed form (%.4e, %.4e) m, error %.2e of it\n",
             KIND_NAME[k], sc, u[1], u[2], want[1], want[2], err / ref);
      CHECK(err < 0.02 * ref);
      if (pass == 1) CHECK_CLOSE(prev / hypot(u[1], u[2]), 10.0, 0.02, 0);
      prev = hypot(u[1], u[2]);
      stepper_free(&s);
    }
    csub_fe_model_free(&fe);
  }
}

/* 3. A free flexible body spinning about its axis while translating sideways stays
 *    undeformed: q ≡ 0, Ω and v constant. */
static void free_body(void)
{
  enum { NEL = 6 };
  const double L = 2.0, EA = 2.8e4, GA = 1e4, EI = 14.0, RHOA = 1.2;
  csub_fe_model *fe = flex_free_beam(ctx, NEL, L, EA, GA, EI, RHOA, 0.0);
  csub_reduced *red = fe ? flex_beam_basis(ctx, fe, NEL, 4) : NULL;
  CHECK(red != NULL);
  if (red) {
    const int n = csub_reduced_size(red) - csub_reduced_n_frame(red);
    csub_rigid_options o = {.rtol = 1e-8, .atol = 1e-10, .max_order = 5};
    csub_rigid *s = NULL;
    CHECK_OK(csub_rigid_create(ctx, &o, &s));
    const double th[3] = {0.2, 0.4, -0.1}, v[3] = {0.5, -2.0, 1.0}, w[3] = {6.0, 0, 0};
    csub_rigid_flex_desc d = {.reduced = red, .fe = fe};
    double Q[9];
    csub_so3_exp(th, Q);
    memcpy(d.rotation, Q, sizeof d.rotation);
    csub_so3_rotate(Q, v, d.velocity);
    memcpy(d.omega, w, sizeof d.omega);
    csub_index id;
    CHECK_OK(csub_rigid_add_flex_body(s, &d, &id));
    CHECK_OK(csub_rigid_init(s, 0.0));
    double *q = calloc((size_t)n, sizeof *q), qmax = 0, dw = 0;
    for (int k = 1; k <= 10; k++) {
      CHECK_OK(csub_rigid_advance(s, 0.2 * k));
      double x[3], R[9], vv[3], ww[3];
      csub_rigid_flex_coords(s, 0, q, NULL);
      for (int i = 0; i < n; i++) qmax = fmax(qmax, fabs(q[i]));
      csub_rigid_body_state(s, 0, x, R, vv, ww);
      for (int i = 0; i < 3; i++) dw = fmax(dw, fabs(ww[i] - w[i]));
    }
    printf("test_rigid_motion_exact: free flexible body, spin 6 rad/s about its axis + "
           "sideways translation, 0-2 s: max |q| = %.3g, |dOmega| = %.3g rad/s\n",
           qmax, dw);
    CHECK(qmax < 1e-10);
    CHECK(dw < 1e-9);
    free(q);
    csub_rigid_free(&s);
  }
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
}

/* 4. Full mixed beam, β (Kelvin–Voigt) damping only, axial + bending free vibration: the
 *    balance T + U + D (no work: frame at rest) stays constant. The axial mode makes the
 *    stress-row part β u̇ᵀK_σu̇ the dominant dissipation. */
static void beta_balance(void)
{
  beam_data b = {2, 2.8e6, 1e6, 1.4e3, 1.2, 70e9, 0.3, 1};
  csub_index tip;
  const double o[3] = {0, 0, 0};
  csub_fe_model *fe = fixture_beam(ctx, &b, 6, o, NULL, 0.5, &tip);
  CHECK(fe != NULL);
  if (!fe) return;
  csub_dyn_frame_motion rest = {{0, 0, 1}, {0, 0, 0}, NULL, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.rtol = 1e-10;
  opt.atol = 1e-13;
  opt.max_steps = 1000000;
  opt.damping_beta = 2e-5;
  csub_dyn *d = NULL;
  CHECK_OK(csub_dyn_create(ctx, fe, &rest, &opt, &d));
  if (d) {
    csub_index N = csub_fe_n_unknowns(fe);
    double *z = calloc((size_t)N, sizeof *z);
    for (csub_index p = 1; p < csub_fe_n_points(fe); p++) { /* axial stretch + bending */
      double X[3];
      csub_fe_point_coords(fe, p, X);
      csub_index ix = csub_fe_dof_index(fe, p, 0), iy = csub_fe_dof_index(fe, p, 1);
      csub_index rz = csub_fe_dof_index(fe, p, 5);
      if (ix >= 0) z[ix] = 2e-6 * X[0];
      if (iy >= 0) z[iy] = 1e-5 * X[0] * X[0];
      if (rz >= 0) z[rz] = 2e-5 * X[0];
    }
    int rc = csub_dyn_init(d, 0, z, NULL);
    if (rc) printf("test_rigid_motion_exact: init: %s\n", csub_context_last_error(ctx));
    CHECK_OK(rc);
    free(z);
    csub_dyn_quantities q0, q;
    CHECK_OK(csub_dyn_get_quantities(d, &q0));
    double E0 = q0.kinetic + q0.strain, worst = 0, dmax = 0;
    for (int k = 1; k <= 20; k++) {
      double tr = 0;
      CHECK_OK(csub_dyn_advance(d, 0.005 * k, &tr, NULL));
      CHECK_OK(csub_dyn_get_quantities(d, &q));
      worst = fmax(worst, fabs(q.kinetic + q.strain + q.dissipated - q.work - E0));
      dmax = fmax(dmax, q.dissipated);
    }
    printf("test_rigid_motion_exact: full beam, beta = %g only, 0-0.1 s: E0 = %.4e J, "
           "D(0.1 s) = %.4e J, max |T + U + D - W - E0| = %.2e J (%.2e of E0)\n",
           opt.damping_beta, E0, q.dissipated, worst, worst / E0);
    CHECK(dmax > 0.05 * E0); /* the damping does dissipate */
    CHECK(worst < 1e-6 * E0);
  }
  csub_dyn_free(&d);
  csub_fe_model_free(&fe);
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  CHECK_OK(csub_context_create(&ctx));
  clock_t c0 = clock();
  spin_translation();
  clock_t c1 = clock();
  oblique();
  clock_t c2 = clock();
  free_body();
  clock_t c3 = clock();
  beta_balance();
  clock_t c4 = clock();
  printf("test_rigid_motion_exact: cpu s: spin %.2f, oblique %.2f, free body %.2f, beta %.2f\n",
         (double)(c1 - c0) / CLOCKS_PER_SEC, (double)(c2 - c1) / CLOCKS_PER_SEC,
         (double)(c3 - c2) / CLOCKS_PER_SEC, (double)(c4 - c3) / CLOCKS_PER_SEC);
  csub_context_free(&ctx);
  return csub_test_summary("test_rigid_motion_exact");
}
