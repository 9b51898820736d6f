/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rayleigh damping: free-vibration decay of single modes vs the damping ratio (α/ω + βω)/2,
 * reduced and full kinds, and the energy balance T + W − W_drive + D = 0 of a damped spin-up. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "dyn/dyn_impl.h"
#include "dyn/modal.h"
#include "dyn_fixtures.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int spinup(void *user, double t, double out[3])
{
  (void)user; /* Simo & Vu-Quoc law, T_s = 1 s, ω_s = 2 rad/s, then constant rate */
  const double ws = 2, Ts = 1, c = Ts / (2 * M_PI);
  if (t <= Ts) {
    out[0] = ws / Ts * (t * t / 2 + c * c * (cos(2 * M_PI * t / Ts) - 1));
    out[1] = ws / Ts * (t - c * sin(2 * M_PI * t / Ts));
    out[2] = ws / Ts * (1 - cos(2 * M_PI * t / Ts));
  } else {
    out[0] = ws * (t - Ts / 2);
    out[1] = ws;
    out[2] = 0;
  }
  return 0;
}

/* Ψ = identity on the displacement unknowns of fe (CONDENSED: the full model's energy). */
static csub_reduced *identity_basis(csub_context *ctx, csub_fe_model *fe, csub_index **idx)
{
  csub_index N = csub_fe_n_unknowns(fe), nu = 0;
  double *U = calloc((size_t)N * N, sizeof *U);
  *idx = malloc((size_t)N * sizeof **idx);
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int dd = 0; dd < 6; dd++) {
      csub_index i = csub_fe_dof_index(fe, p, dd);
      if (i >= 0) {
        (*idx)[nu] = i;
        U[i + N * nu++] = 1;
      }
    }
  csub_reduced *r = NULL;
  if (csub_reduced_create(ctx, fe, (int)nu, U, NULL, 0, CSUB_STRESS_CONDENSED, &r)) r = NULL;
  free(U);
  return r;
}

/* T + W of the current state of d. */
static double energy(csub_dyn *d)
{
  csub_dyn_quantities q;
  if (csub_dyn_get_quantities(d, &q)) return NAN;
  return q.kinetic + q.strain;
}

/* Free vibration of mode i (modal coordinate i of the reduced pencil) over k damped periods;
 * measured damping ratio from E(k T_d) / E(0) = exp(−2 ζ ω k T_d). With full != NULL the same
 * initial displacement field is given to the full kind (stresses from IDACalcIC). */
static void decay(csub_context *ctx, csub_fe_model *fe, const csub_reduced *red,
                  const csub_index *idx, int mode, double alpha, double beta, int use_full)
{
  csub_dyn_frame_motion rest = {{0, 0, 1}, {0, 0, 0}, NULL, NULL};
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = 1e-6;
  o.atol = 1e-12; /* the amplitude is 1e-5 */
  o.max_steps = 1000000;
  o.damping_alpha = alpha;
  o.damping_beta = beta;
  csub_dyn *r = NULL, *f = NULL;
  CHECK_OK(csub_dyn_create_reduced(ctx, red, fe, &rest, &o, &r));
  if (r == NULL) return;
  /* modal coordinates; the unexcited ones above 100 Hz (axial, shear, higher bending) out of the error test */
  CHECK_OK(csub_dyn_modal_filter(r, 100, NULL, NULL));
  csub_index n = csub_dyn_n_coords(r);
  double *lam = malloc((size_t)n * sizeof *lam), *eta = calloc((size_t)n, sizeof *eta);
  double *q = calloc((size_t)n, sizeof *q);
  csub_dyn_frame_state fr;
  memset(&fr, 0, sizeof fr);
  CHECK_OK(csub_dyn_sub_reduced_tangent_setup(ctx, r->sub));
  CHECK_OK(csub_dyn_sub_reduced_tangent_eig(r->sub, &fr, eta, lam));
  double w = sqrt(lam[mode]), zeta = 0.5 * (alpha / w + beta * w);
  double Td = 2 * M_PI / (w * sqrt(1 - zeta * zeta)), k = 2;
  eta[mode] = 1e-5; /* √kg m: linear regime (tip displacement ~1e-5 m) */
  csub_dyn *d = r;
  if (use_full) {
    CHECK_OK(csub_dyn_create(ctx, fe, &rest, &o, &f));
    if (f == NULL) goto done;
    csub_dyn_basis_coords(r, eta, q); /* Ψ coordinates = the displacement unknowns */
    double *z = calloc((size_t)csub_fe_n_unknowns(fe), sizeof *z);
    for (csub_index c = 0; c < n; c++) z[idx[c]] = q[c];
    CHECK_OK(csub_dyn_init(f, 0, z, NULL));
    free(z);
    d = f;
  } else {
    CHECK_OK(csub_dyn_init(r, 0, eta, NULL));
  }
  double E0 = energy(d), tr = 0;
  CHECK_OK(csub_dyn_advance(d, k * Td, &tr, NULL));
  double E1 = energy(d);
  csub_dyn_quantities qq;
  csub_dyn_get_quantities(d, &qq);
  double zm = -log(E1 / E0) / (2 * w * k * Td);
  printf("test_dyn_damping: %s, mode %d (%.4g Hz), alpha = %g, beta = %g: zeta measured %.6g, "
         "(alpha/w + beta w)/2 = %.6g (%+.3f %%); E0 = %.4e, E + D - E0 = %.2e\n",
         use_full ? "full" : "reduced", mode, w / (2 * M_PI), alpha, beta, zm, zeta,
         100 * (zm - zeta) / zeta, E0, E1 + qq.dissipated - E0);
  CHECK_CLOSE(zm, zeta, 1e-2, 0);
  if (!use_full || beta == 0) /* full kind: the β dissipation is not evaluated (dyn.h) */
    CHECK(fabs(E1 + qq.dissipated - E0) <= 1e-3 * E0);
done:
  free(lam);
  free(eta);
  free(q);
  csub_dyn_free(&r);
  csub_dyn_free(&f);
}

/* Damped spin-up of the reduced beam: T + W − W_drive + D stays 0 (energy balance). */
static void balance(csub_context *ctx, csub_fe_model *fe, const csub_reduced *red)
{
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0, 0, 0}, spinup, NULL};
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.damping_alpha = 0.5;
  o.damping_beta = 1e-3;
  csub_dyn *d = NULL;
  CHECK_OK(csub_dyn_create_reduced(ctx, red, fe, &mo, &o, &d));
  if (d == NULL) return;
  CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
  double worst = 0, scale = 0, dmax = 0, tr = 0;
  for (int k = 1; k <= 40; k++) {
    CHECK_OK(csub_dyn_advance(d, 0.05 * k, &tr, NULL));
    csub_dyn_quantities q;
    CHECK_OK(csub_dyn_get_quantities(d, &q));
    scale = fmax(scale, q.kinetic + q.strain);
    dmax = fmax(dmax, q.dissipated);
    worst = fmax(worst, fabs(q.kinetic + q.strain - q.work + q.dissipated));
  }
  printf("test_dyn_damping: spin-up 0-2 s, damped: max |T + W - W_drive + D| = %.3e J "
         "(%.2e of max T + W = %.4e J), D(2 s) = %.4e J\n",
         worst, worst / scale, scale, dmax);
  CHECK(dmax > 1e-6 * scale); /* the damping does dissipate */
  CHECK(worst <= 1e-6 * scale);
  csub_dyn_free(&d);
}

/* The full kind's β switched during a spin-up (csub_dyn_damping_beta_set, the post-critical
 * damping of run, docs/dynamics.md §4h): undamped until t_on (D = 0 exactly), then β K_lin;
 * the energy balance T + W − W_drive + D = 0 holds before and after the switch, D grows
 * only after it, and the restart keeps the velocities (T continuous). */
static void switched(csub_context *ctx, csub_fe_model *fe)
{
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0, 0, 0}, spinup, NULL};
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.damping_beta_switch = 1; /* β = 0 until switched */
  csub_dyn *d = NULL;
  CHECK_OK(csub_dyn_create(ctx, fe, &mo, &o, &d));
  if (d == NULL) return;
  CHECK(csub_dyn_damping_beta_set(d, -1) == CSUB_EINVAL);
  CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
  const double t_on = 0.6, beta = 2e-3;
  double worst = 0, worst_on = 0, scale = 0, d_before = 0, d_after = 0, tr = 0, T_before = 0,
         T_after = 0;
  for (int k = 1; k <= 40; k++) {
    CHECK_OK(csub_dyn_advance(d, 0.05 * k, &tr, NULL));
    csub_dyn_quantities q;
    CHECK_OK(csub_dyn_get_quantities(d, &q));
    if (fabs(tr - t_on) < 1e-9) {
      T_before = q.kinetic;
      CHECK_OK(csub_dyn_damping_beta_set(d, beta));
      csub_dyn_quantities q2;
      CHECK_OK(csub_dyn_get_quantities(d, &q2));
      T_after = q2.kinetic;
      printf("test_dyn_damping: at the switch: T + W - W_drive + D = %.6e -> %.6e J\n",
             q.kinetic + q.strain - q.work + q.dissipated,
             q2.kinetic + q2.strain - q2.work + q2.dissipated);
    }
    scale = fmax(scale, q.kinetic + q.strain);
    if (tr <= t_on + 1e-9)
      d_before = fmax(d_before, fabs(q.dissipated));
    else
      d_after = q.dissipated;
    const double bal = fabs(q.kinetic + q.strain - q.work + q.dissipated);
    if (tr <= t_on + 1e-9)
      worst = fmax(worst, bal);
    else
      worst_on = fmax(worst_on, bal);
  }
  printf("test_dyn_damping: full spin-up 0-2 s, beta %g s from %g s: max |T + W - W_drive + D| "
         "= %.3e J before (%.2e of max T + W = %.4e J), %.3e J after (%.3f of D(2 s) = %.4e J), "
         "D(t_on) = %g, T at the switch %.6e -> %.6e J\n",
         beta, t_on, worst, worst / scale, scale, worst_on, worst_on / d_after, d_after, d_before,
         T_before, T_after);
  CHECK(d_before == 0);          /* off: nothing dissipated */
  CHECK(worst <= 1e-6 * scale);  /* and the balance exact */
  CHECK(d_after > 1e-4 * scale); /* on: it does dissipate */
  /* the conservation law after the switch too: D is the power of the Kelvin–Voigt forces
   * the residual applies, τᵀε̇ with ε̇ the rate of the nonlinear strain (§4e). With the
   * linear strain rate (β u̇ᵀK_σu̇) the balance missed by 9 % of D here (1.1e-5 of T + W):
   * measured 1.6e-6 J = 1.5e-7 of T + W, the integration error before the switch */
  CHECK(worst_on <= 1e-6 * scale);
  CHECK(worst_on <= 0.01 * d_after);
  CHECK_CLOSE(T_after, T_before, 1e-12, 0); /* the restart keeps the velocities */
  csub_dyn_free(&d);
}

/* OpenBLAS threads on these tiny dense operators cost ~10× on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  beam_data b = {2, 2.8e6, 1e6, 1.4e3, 1.2, 70e9, 0.3, 1};
  csub_index tip, *idx = NULL;
  const double o[3] = {0, 0, 0};
  csub_fe_model *fe = fixture_beam(ctx, &b, 6, o, NULL, 0.5, &tip);
  CHECK(fe != NULL);
  csub_reduced *red = fe ? identity_basis(ctx, fe, &idx) : NULL;
  CHECK(red != NULL);
  if (red) {
    decay(ctx, fe, red, idx, 0, 0.8, 0, 0);    /* mass-proportional */
    decay(ctx, fe, red, idx, 2, 0, 2e-4, 0);   /* stiffness-proportional */
    decay(ctx, fe, red, idx, 4, 0.5, 5e-5, 0); /* both */
    decay(ctx, fe, red, idx, 2, 5.0, 0, 1);    /* full kind: α M */
    decay(ctx, fe, red, idx, 2, 0, 2e-4, 1);   /* full kind: Kelvin–Voigt stress rows */
    balance(ctx, fe, red);
  }
  if (fe) switched(ctx, fe);
  /* contracts: negative coefficients are refused */
  csub_dyn_frame_motion rest = {{0, 0, 1}, {0, 0, 0}, NULL, NULL};
  csub_dyn_options bad;
  csub_dyn_options_default(&bad);
  bad.damping_alpha = 1;
  bad.damping_beta = -1;
  csub_dyn *d = NULL;
  if (fe) CHECK(csub_dyn_create(ctx, fe, &rest, &bad, &d) == CSUB_EINVAL && d == NULL);
  csub_reduced_free(&red);
  free(idx);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_damping");
}
