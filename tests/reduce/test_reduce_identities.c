/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Identities of the reduced operators: a full-space basis reproduces the fe model's
 * force, tangent and energy to round-off; tensor symmetry; reduced force and
 * tangent against finite differences of the reduced energy; rigid frame fields;
 * M-orthonormal internal modes that vanish on the interfaces. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

static csub_context *ctx;

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

/* A random full-rank basis of the whole z space: Ψ = I + 0.3 R. Compare with the fe model. */
static void full_space(void)
{
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, 3, 3, 1, 0.3, 0, 50.0, 0, &fe, pts));
  const csub_index N = csub_fe_n_unknowns(fe);
  printf("test_reduce_identities: full space N = %lld\n", (long long)N);
  const int n = (int)N;
  unsigned seed = 7;
  csub_real *psi = malloc((size_t)N * N * sizeof *psi);
  for (csub_index k = 0; k < N * N; k++) psi[k] = 0.3 * urand(&seed);
  for (csub_index k = 0; k < N; k++) psi[k + N * k] += 1;
  csub_reduced *red = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, CSUB_STRESS_TIED, &red));
  csub_real *q = malloc((size_t)n * sizeof *q), *z = malloc((size_t)N * sizeof *z);
  csub_real *f = malloc((size_t)N * sizeof *f), *fr = malloc((size_t)n * sizeof *fr);
  csub_real *Kr = malloc((size_t)n * n * sizeof *Kr), *work = malloc((size_t)n * n * sizeof *work);
  csub_real *KD = malloc((size_t)N * N * sizeof *KD), *Y = malloc((size_t)N * N * sizeof *Y);
  /* a state with realistic sizes: displacements ~1e-3 m, stresses from A_lin */
  for (int i = 0; i < n; i++) q[i] = 1e-3 * urand(&seed);
  CHECK_OK(csub_reduced_expand(red, q, z));
  CHECK_OK(csub_fe_internal_force(fe, z, f));
  CHECK_OK(csub_reduced_force_tangent(red, q, fr, Kr, work));
  /* reference: Ψᵀ f(Ψq), Ψᵀ K(Ψq) Ψ, W(Ψq) */
  double emax = 0, fmax_ = 0;
  for (int i = 0; i < n; i++) {
    double s = 0;
    for (csub_index k = 0; k < N; k++) s += psi[k + N * i] * f[k];
    emax = fmax(emax, fabs(s - fr[i]));
    fmax_ = fmax(fmax_, fabs(s));
  }
  printf("test_reduce_identities: full-space force error %.3g of %.3g\n", emax, fmax_);
  CHECK(emax <= 1e-10 * fmax_);
  csub_sparse *K = NULL;
  CHECK_OK(csub_fe_matrix_create(fe, &K));
  CHECK_OK(csub_fe_tangent(fe, z, K));
  csub_sparse_to_dense(K, KD, N);
  /* Y = K Ψ, then Ψᵀ Y */
  emax = 0, fmax_ = 0;
  for (int j = 0; j < n; j++)
    for (csub_index r = 0; r < N; r++) {
      double s = 0;
      for (csub_index k = 0; k < N; k++) s += KD[r + N * k] * psi[k + N * j];
      Y[r + N * j] = s;
    }
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double s = 0;
      for (csub_index k = 0; k < N; k++) s += psi[k + N * i] * Y[k + N * j];
      emax = fmax(emax, fabs(s - Kr[i + n * j]));
      fmax_ = fmax(fmax_, fabs(s));
    }
  printf("test_reduce_identities: full-space tangent error %.3g of %.3g\n", emax, fmax_);
  CHECK(emax <= 1e-10 * fmax_);
  double W = 0, Wr = 0;
  CHECK_OK(csub_fe_energy(fe, z, &W));
  CHECK_OK(csub_reduced_energy(red, q, &Wr, work));
  printf("test_reduce_identities: full-space energy %.12g vs fe %.12g\n", Wr, W);
  CHECK_CLOSE(Wr, W, 1e-10, 0);
  /* reduced load = Ψᵀp */
  csub_real *p = malloc((size_t)N * sizeof *p);
  csub_fe_load_vector(fe, p);
  const csub_real *pr = csub_reduced_load_vector(red);
  emax = 0;
  for (int i = 0; i < n; i++) {
    double s = 0;
    for (csub_index k = 0; k < N; k++) s += psi[k + N * i] * p[k];
    emax = fmax(emax, fabs(s - pr[i]));
  }
  CHECK(emax <= 1e-12 * 50);
  free(p);
  csub_sparse_free(&K);
  free(q), free(z), free(f), free(fr), free(Kr), free(work), free(KD), free(Y), free(psi);
  csub_reduced_free(&red);
  CHECK(red == NULL);
  csub_reduced_free(NULL);
  csub_fe_model_free(&fe);
}

/* CONDENSED formulation against the fe model: for any basis, the reduced energy and force
 * at q equal the fe model's W and Ψᵀf at z* = (Φq, σ*(Φq)), the state whose stress
 * resultants solve the full model's stress equations (checked: f_σ(z*) = 0). */
static void condensed_vs_fe(void)
{
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, 4, 4, 1, 0.3, 0, 50.0, 0, &fe, pts));
  const csub_index N = csub_fe_n_unknowns(fe);
  const int n = 24;
  unsigned seed = 11;
  csub_real *psi = malloc((size_t)N * n * sizeof *psi);
  for (csub_index k = 0; k < N * n; k++) psi[k] = urand(&seed);
  csub_reduced *red = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, CSUB_STRESS_CONDENSED, &red));
  csub_reduced *bad = NULL;
  CHECK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, (csub_reduce_stress)7, &bad) == CSUB_EINPUT);
  CHECK(bad == NULL);
  if (!red) {
    free(psi);
    csub_fe_model_free(&fe);
    return;
  }
  csub_real *q = malloc((size_t)n * sizeof *q), *z = malloc((size_t)N * sizeof *z);
  csub_real *f = malloc((size_t)N * sizeof *f), *fr = malloc((size_t)n * sizeof *fr);
  csub_real *work = malloc((size_t)csub_reduced_work_size(red) * sizeof *work);
  csub_index *smask = calloc((size_t)N, sizeof *smask);
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64 && csub_fe_stress_index(fe, e, k) >= 0; k++)
      smask[csub_fe_stress_index(fe, e, k)] = 1;
  /* amplitudes large enough for the quartic term to matter (slopes ~ 0.1) */
  for (int i = 0; i < n; i++) q[i] = 0.01 * urand(&seed);
  CHECK_OK(csub_reduced_expand_condensed(ctx, red, fe, q, z));
  CHECK_OK(csub_fe_internal_force(fe, z, f));
  double fs = 0, fu = 0;
  for (csub_index k = 0; k < N; k++)
    (smask[k] ? (fs = fmax(fs, fabs(f[k]))) : (fu = fmax(fu, fabs(f[k]))));
  double W = 0, Wr = 0, W2 = 0;
  CHECK_OK(csub_fe_energy(fe, z, &W));
  CHECK_OK(csub_reduced_energy(red, q, &Wr, work));
  CHECK_OK(csub_reduced_force(red, q, fr, work));
  double emax = 0, fmax_ = 0;
  for (int i = 0; i < n; i++) {
    double s = 0;
    for (csub_index k = 0; k < N; k++) s += psi[k + N * i] * (smask[k] ? 0 : f[k]);
    emax = fmax(emax, fabs(s - fr[i]));
    fmax_ = fmax(fmax_, fabs(s));
  }
  /* the tied model with the same (linear-stress) columns lacks the quartic term */
  csub_reduced *tied = NULL;
  CHECK_OK(
      csub_reduced_create(ctx, fe, n, csub_reduced_basis(red), NULL, 0, CSUB_STRESS_TIED, &tied));
  if (tied) CHECK_OK(csub_reduced_energy(tied, q, &W2, work));
  printf("test_reduce_identities: condensed vs fe: energy %.12g (fe %.12g, tied %.6g), force "
         "error %.3g of %.3g, stress residual %.3g (force scale %.3g)\n",
         Wr, W, W2, emax, fmax_, fs, fu);
  CHECK(fs <= 1e-9 * fu);
  CHECK_CLOSE(Wr, W, 1e-9, 0);
  CHECK(emax <= 1e-9 * fmax_);
  CHECK(W2 < W * (1 - 1e-3)); /* tied energy lower: the softening of the tied model */
  csub_reduced_free(&tied);
  free(psi), free(q), free(z), free(f), free(fr), free(work), free(smask);
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
}

/* SPLIT (mixed) formulation: the stress space Σ holds H⁻¹Bφ_i of every column and the
 * columns' own stress parts. Checks: (2) Ā equals the CONDENSED Ā = ΦᵀKΦ (the linear
 * stresses are in Σ); (4) at the same displacement field W_tied ≤ W_split ≤ W_condensed
 * (max over σ ∈ Σ ⊇ the tied stresses, ≤ max over all σ); force and tangent vs central
 * differences of the energy; and when Σ is the whole stress space (2 × 24 candidates on
 * a 2 × 2 tube with fewer stress unknowns) the split model IS the condensed one. */
static void split_identities(int nc, int na, int expect_full)
{
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, nc, na, 1, 0.3, 0, 50.0, 0, &fe, pts));
  if (!fe) return;
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_fe_counts cnt;
  csub_fe_counts_get(fe, &cnt);
  const int n = 24;
  unsigned seed = 5;
  csub_real *psi = malloc((size_t)N * n * sizeof *psi);
  for (csub_index k = 0; k < N * n; k++) psi[k] = urand(&seed);
  csub_reduced *sp = NULL, *co = NULL, *ti = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, CSUB_STRESS_SPLIT, &sp));
  CHECK_OK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, CSUB_STRESS_CONDENSED, &co));
  CHECK_OK(csub_reduced_create(ctx, fe, n, psi, NULL, 0, CSUB_STRESS_TIED, &ti));
  if (!sp || !co || !ti) goto out;
  CHECK(csub_reduced_stress_kind(sp) == CSUB_STRESS_SPLIT && !csub_reduced_quartic(sp));
  const size_t nn = (size_t)n * n;
  double da = 0, asc = 0;
  for (size_t k = 0; k < nn; k++) {
    da = fmax(da, fabs(csub_reduced_linear(sp)[k] - csub_reduced_linear(co)[k]));
    asc = fmax(asc, fabs(csub_reduced_linear(co)[k]));
  }
  CHECK(da <= 1e-12 * asc);
  csub_index wsz = csub_reduced_work_size(co);
  if (csub_reduced_work_size(sp) > wsz) wsz = csub_reduced_work_size(sp);
  csub_real *work = malloc((size_t)wsz * sizeof *work), *q = malloc((size_t)n * sizeof *q);
  csub_real *f = malloc((size_t)n * sizeof *f), *K = malloc(nn * sizeof *K);
  csub_real *fp = malloc((size_t)n * sizeof *fp), *fm = malloc((size_t)n * sizeof *fm);
  for (int i = 0; i < n; i++) q[i] = 0.01 * urand(&seed);
  double Ws = 0, Wc = 0, Wt = 0;
  CHECK_OK(csub_reduced_energy(sp, q, &Ws, work));
  CHECK_OK(csub_reduced_energy(co, q, &Wc, work));
  CHECK_OK(csub_reduced_energy(ti, q, &Wt, work));
  printf("test_reduce_identities: split (%d x %d tube, %lld stress unknowns): energy tied %.10g "
         "<= split %.10g <= condensed %.10g; |A_split - A_condensed| %.3g of %.3g\n",
         nc, na, (long long)cnt.stress, Wt, Ws, Wc, da, asc);
  CHECK(Wt <= Ws * (1 + 1e-12) && Ws <= Wc * (1 + 1e-12));
  if (expect_full)
    CHECK_CLOSE(Ws, Wc, 1e-9, 0);
  else
    CHECK(Ws < Wc * (1 - 1e-6) && Ws > Wt * (1 + 1e-6));
  CHECK_OK(csub_reduced_force_tangent(sp, q, f, K, work));
  double ferr = 0, fsc = 0, kerr = 0, ksc = 0;
  for (int j = 0; j < n; j++) {
    double h = 1e-6, qj = q[j], Wp, Wm;
    q[j] = qj + h;
    csub_reduced_energy(sp, q, &Wp, work);
    csub_reduced_force(sp, q, fp, work);
    q[j] = qj - h;
    csub_reduced_energy(sp, q, &Wm, work);
    csub_reduced_force(sp, q, fm, work);
    q[j] = qj;
    ferr = fmax(ferr, fabs((Wp - Wm) / (2 * h) - f[j]));
    fsc = fmax(fsc, fabs(f[j]));
    for (int i = 0; i < n; i++) {
      kerr = fmax(kerr, fabs((fp[i] - fm[i]) / (2 * h) - K[i + n * j]));
      ksc = fmax(ksc, fabs(K[i + n * j]));
    }
  }
  printf("test_reduce_identities: split FD force %.3g of %.3g, tangent %.3g of %.3g\n", ferr, fsc,
         kerr, ksc);
  CHECK(ferr <= 1e-6 * fsc);
  CHECK(kerr <= 1e-6 * ksc);
  if (expect_full) { /* the whole stress space: force and tangent equal the condensed ones */
    csub_real *f2 = malloc((size_t)n * sizeof *f2), *K2 = malloc(nn * sizeof *K2);
    CHECK_OK(csub_reduced_force_tangent(co, q, f2, K2, work));
    double e1 = 0, e2 = 0;
    for (int i = 0; i < n; i++) e1 = fmax(e1, fabs(f2[i] - f[i]));
    for (size_t k = 0; k < nn; k++) e2 = fmax(e2, fabs(K2[k] - K[k]));
    CHECK(e1 <= 1e-9 * fsc && e2 <= 1e-9 * ksc);
    free(f2), free(K2);
  }
  /* file round trip of a split object (stress space and R) */
  const char *file = "results/test-reduce-identities-split.csubred";
  csub_mkdir_p(ctx, "results");
  csub_reduced *back = NULL;
  CHECK_OK(csub_reduced_write(ctx, sp, file, "split", "tube"));
  CHECK_OK(csub_reduced_load(ctx, file, &back, NULL));
  if (back) {
    double W2 = 0;
    CHECK(csub_reduced_stress_kind(back) == CSUB_STRESS_SPLIT);
    CHECK_OK(csub_reduced_energy(back, q, &W2, work));
    CHECK(W2 == Ws);
  }
  remove(file);
  csub_reduced_free(&back);
  free(work), free(q), free(f), free(K), free(fp), free(fm);
out:
  free(psi);
  csub_reduced_free(&sp), csub_reduced_free(&co), csub_reduced_free(&ti);
  csub_fe_model_free(&fe);
}

/* A built basis on a free half tube: frame, constraint, natural, derivative modes. */
static void built_basis(void)
{
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, 6, 8, 1, 0.5, 0, 100.0, 2.0, &fe, pts));
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_reduce_options o = {.natural_modes = 6, .modal_derivatives = 3};
  csub_reduce_stats st;
  csub_reduced *red = NULL;
  /* critical modes need the states C (static modes) and a sane count: refused, no object */
  csub_reduce_options obad = {.natural_modes = 6, .critical_modes = 1};
  CHECK(csub_reduce_build(ctx, fe, 2, pts, &obad, &red, NULL) == CSUB_EINPUT && red == NULL);
  obad = (csub_reduce_options){.natural_modes = 6, .static_modes = 2, .critical_modes = 9};
  CHECK(csub_reduce_build(ctx, fe, 2, pts, &obad, &red, NULL) == CSUB_EINPUT && red == NULL);
  csub_context_clear_error(ctx);
  CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o, &red, &st));
  if (red == NULL) {
    csub_fe_model_free(&fe);
    return;
  }
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  printf("test_reduce_identities: built n = %d (frame %d, constraint %d, natural %d, "
         "derivative %d), asymmetry %.3g, frame residual %.3g\n",
         n, st.n_frame, st.n_constraint, st.n_natural, st.n_derivative, st.tensor_asymmetry,
         st.frame_residual);
  CHECK(nf == 3 && st.n_constraint == 3 && st.n_natural == 6 && st.n_derivative == 3);
  CHECK(n == 15);
  /* kinds in the documented order */
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    csub_mode_kind want = i < 3    ? CSUB_MODE_FRAME
                          : i < 6  ? CSUB_MODE_CONSTRAINT
                          : i < 12 ? CSUB_MODE_NATURAL
                                   : CSUB_MODE_DERIVATIVE;
    CHECK(mi->kind == want);
  }
  CHECK(csub_reduced_mode(red, n) == NULL);
  /* tensor symmetric in all index pairs (a property of the cubic potential, not enforced) */
  const csub_real *T = csub_reduced_tensor(red);
  double tmax = 0, d1 = 0, d2 = 0;
  size_t nn = (size_t)n * n;
  for (size_t k = 0; k < nn * n; k++) tmax = fmax(tmax, fabs(T[k]));
  for (int j = 0; j < n; j++)
    for (int k = 0; k < n; k++)
      for (int i = 0; i < n; i++) {
        double t = T[i + n * k + nn * j];
        d1 = fmax(d1, fabs(t - T[k + n * i + nn * j]));
        d2 = fmax(d2, fabs(t - T[j + n * k + nn * i]));
      }
  printf("test_reduce_identities: tensor asymmetry (i,k) %.3g (i,j) %.3g of %.3g\n", d1, d2, tmax);
  CHECK(d1 <= 1e-9 * tmax && d2 <= 1e-9 * tmax);
  /* frame fields are strain-free: Ā_lin vanishes on the frame rows and columns */
  const csub_real *Al = csub_reduced_linear(red);
  double amax = 0, afr = 0;
  for (size_t k = 0; k < nn; k++) amax = fmax(amax, fabs(Al[k]));
  for (int i = 0; i < n; i++)
    for (int f = 0; f < nf; f++) afr = fmax(afr, fabs(Al[i + n * f]));
  printf("test_reduce_identities: frame block of A_lin %.3g of %.3g\n", afr, amax);
  CHECK(afr <= 1e-9 * amax);
  /* internal modes: M-orthonormal, zero on the interface dofs */
  const csub_real *Mb = csub_reduced_mass(red), *psi = csub_reduced_basis(red);
  double oerr = 0, ierr = 0;
  for (int i = 6; i < n; i++)
    for (int j = 6; j < n; j++) oerr = fmax(oerr, fabs(Mb[i + n * j] - (i == j)));
  for (int i = 6; i < n; i++)
    for (int k = 0; k < 2; k++)
      for (int d = 0; d < 6; d++) {
        csub_index idx = csub_fe_dof_index(fe, pts[k], d);
        if (idx >= 0) ierr = fmax(ierr, fabs(psi[idx + N * i]));
      }
  CHECK(oerr < 1e-9);
  CHECK(ierr == 0);
  /* constraint modes are unit on their own dof, zero on the others */
  for (int c = 3; c < 6; c++) {
    const csub_mode_info *mi = csub_reduced_mode(red, c);
    for (int d = 0; d < 6; d++) {
      csub_index idx = csub_fe_dof_index(fe, pts[1], d);
      if (idx >= 0) CHECK(psi[idx + N * c] == (d == mi->dof ? 1.0 : 0.0));
    }
  }
  /* rigid-body mass about the root: total mass and first moment (shell + tip mass) */
  const csub_real *C, *RM;
  const int *mask;
  csub_reduced_rigid_coupling(red, &C, &RM, &mask);
  CHECK(mask[0] && mask[1] && !mask[2] && !mask[3] && !mask[4] && mask[5]);
  double mshell = 3.14159265358979 * TUBE_R * TUBE_T * 0.5 * TUBE_RHO; /* half tube */
  CHECK_CLOSE(RM[0], mshell + 2.0, 1e-3, 0);
  CHECK_CLOSE(RM[1 + 6 * 1], mshell + 2.0, 1e-3, 0);
  /* ∫ρ x dm for rotation about z: M_{uy,rz} = Σ m x = mshell L/2 + 2 L */
  CHECK_CLOSE(RM[1 + 6 * 5], mshell * 0.25 + 2.0 * 0.5, 1e-3, 0);
  /* frame columns of M̄ equal the couplings ΨᵀMΓ */
  for (int i = 0; i < n; i++) {
    CHECK_CLOSE(Mb[i + n * 0], C[i + n * 0], 1e-12, 1e-14);
    CHECK_CLOSE(Mb[i + n * 2], C[i + n * 5], 1e-12, 1e-14);
  }

  /* force and tangent against central differences of the reduced energy / force */
  csub_real *q = calloc((size_t)n, sizeof *q), *f = malloc((size_t)n * sizeof *f);
  csub_real *K = malloc(nn * sizeof *K);
  csub_real *work = malloc((size_t)csub_reduced_work_size(red) * sizeof *work);
  CHECK(csub_reduced_stress_kind(red) == CSUB_STRESS_CONDENSED && csub_reduced_quartic(red));
  csub_real *fp = malloc((size_t)n * sizeof *fp), *fm = malloc((size_t)n * sizeof *fm);
  unsigned seed = 3;
  for (int i = 3; i < n; i++) q[i] = (i < 6 ? 2e-3 : 0.02) * urand(&seed);
  CHECK_OK(csub_reduced_force_tangent(red, q, f, K, work));
  double ferr = 0, fsc = 0, kerr = 0, ksc = 0;
  for (int j = 0; j < n; j++) {
    double h = 1e-6 * (j < 6 ? 1e-1 : 1), qj = q[j], Wp, Wm;
    q[j] = qj + h;
    csub_reduced_energy(red, q, &Wp, work);
    csub_reduced_force(red, q, fp, work);
    q[j] = qj - h;
    csub_reduced_energy(red, q, &Wm, work);
    csub_reduced_force(red, q, fm, work);
    q[j] = qj;
    ferr = fmax(ferr, fabs((Wp - Wm) / (2 * h) - f[j]));
    fsc = fmax(fsc, fabs(f[j]));
    for (int i = 0; i < n; i++) {
      kerr = fmax(kerr, fabs((fp[i] - fm[i]) / (2 * h) - K[i + n * j]));
      ksc = fmax(ksc, fabs(K[i + n * j]));
    }
  }
  printf("test_reduce_identities: FD force %.3g of %.3g, tangent %.3g of %.3g\n", ferr, fsc, kerr,
         ksc);
  CHECK(ferr <= 1e-6 * fsc);
  CHECK(kerr <= 1e-6 * ksc);
  /* tangent differs from Ā_lin (the cubic part matters) and the failure contract */
  double kd = 0;
  for (size_t k = 0; k < nn; k++) kd = fmax(kd, fabs(K[k] - Al[k]));
  CHECK(kd > 1e-6 * ksc);
  q[0] = NAN;
  CHECK(csub_reduced_force(red, q, f, work) == CSUB_ERECOVERABLE);
  CHECK(csub_reduced_tangent(NULL, q, K, work) == CSUB_EINVAL);
  CHECK(csub_reduced_tangent(red, q, K, NULL) == CSUB_EINVAL); /* condensed needs work */

  /* projection error: a state in the span is represented exactly, a random one is not */
  csub_real *z = malloc((size_t)N * sizeof *z), *qp = malloc((size_t)n * sizeof *qp), rel = 1;
  for (int i = 0; i < n; i++) q[i] = urand(&seed);
  csub_reduced_expand(red, q, z);
  for (int nm = 0; nm < 2; nm++) {
    CHECK_OK(csub_reduced_projection_error(ctx, red, fe, z, (csub_reduce_norm)nm, qp, &rel));
    printf("test_reduce_identities: projection error of a state in the span (%s norm) %.3g\n",
           nm ? "energy" : "mass", rel);
    CHECK(rel < 1e-6);
  }
  for (csub_index i = 0; i < N; i++) z[i] = urand(&seed);
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, z, CSUB_NORM_MASS, qp, &rel));
  printf("test_reduce_identities: projection error of a random state %.3g\n", rel);
  CHECK(rel > 0.1 && rel <= 1.0); /* the 2 kg tip mass (in the span) dominates the mass norm */
  memset(z, 0, (size_t)N * sizeof *z);
  CHECK(csub_reduced_projection_error(ctx, red, fe, z, CSUB_NORM_MASS, qp, &rel) == CSUB_EINPUT);

  /* file round trip: same arrays bit for bit, same evaluation; damaged files refused */
  const char *file = "build-reduce-test.csubred";
  const char *h64 = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
  CHECK_OK(csub_reduced_write(ctx, red, file, h64, "tube"));
  csub_reduced *back = NULL;
  char hash[65];
  CHECK_OK(csub_reduced_load(ctx, file, &back, hash));
  if (back) {
    CHECK(strcmp(hash, h64) == 0);
    CHECK(csub_reduced_size(back) == n && csub_reduced_n_frame(back) == nf);
    CHECK(memcmp(csub_reduced_tensor(back), T, nn * n * sizeof *T) == 0);
    CHECK(memcmp(csub_reduced_basis(back), psi, (size_t)N * n * sizeof *psi) == 0);
    CHECK(memcmp(csub_reduced_mass(back), Mb, nn * sizeof *Mb) == 0);
    CHECK(strcmp(csub_reduced_mode(back, 7)->label, csub_reduced_mode(red, 7)->label) == 0);
    CHECK(csub_reduced_mode(back, 7)->kind == CSUB_MODE_NATURAL);
  }
  csub_reduced_free(&back);
  FILE *fp_ = fopen(file, "rb");
  fseek(fp_, 0, SEEK_END);
  long size = ftell(fp_);
  fseek(fp_, 0, SEEK_SET);
  char *buf = malloc((size_t)size);
  CHECK(fread(buf, 1, (size_t)size, fp_) == (size_t)size);
  fclose(fp_);
  fp_ = fopen(file, "wb");
  fwrite(buf, 1, (size_t)size / 2, fp_);
  fclose(fp_);
  CHECK(csub_reduced_load(ctx, file, &back, NULL) == CSUB_EINPUT && back == NULL);
  buf[0] = 'X';
  fp_ = fopen(file, "wb");
  fwrite(buf, 1, (size_t)size, fp_);
  fclose(fp_);
  CHECK(csub_reduced_load(ctx, file, &back, NULL) == CSUB_EINPUT && back == NULL);
  remove(file);
  CHECK(csub_reduced_load(ctx, file, &back, NULL) == CSUB_EIO);
  free(buf), free(z), free(qp);
  free(q), free(f), free(K), free(work), free(fp), free(fm);
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
}

int main(void)
{
  csub_context_create(&ctx);
  full_space();
  condensed_vs_fe();
  split_identities(4, 4, 0);
  split_identities(2, 1, 1);
  built_basis();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_identities");
}
