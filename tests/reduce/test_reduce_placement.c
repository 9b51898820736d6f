/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Invariance of the reduced model under a rigid placement of the mesh (x -> o + R x):
 * a beam (iy = iz, so repeated bending frequencies) and a full tube (the cos/sin pairs of
 * its shell modes) are reduced as built and as a translated + rotated copy, in every
 * stress formulation, with modal derivatives. Physics says the same state has the same
 * strain energy; the frame and constraint coordinates are vectors in the global axes, so
 * the same state of the copy has q' = P q with P = R on each of their triplets and the
 * identity on the internal coordinates. Checked at random q: W'(Pq) = W(q),
 * f'(Pq) = P f(q), K'(Pq) = P K(q) Pᵀ, the internal columns ψ'_k = 𝓡ψ_k (𝓡: the
 * placement acting on the nodal vectors, stresses unchanged), and for the tied model the
 * fe energy of the expanded state (W(q) = W_fe(Ψq), seed Eq. 21, exact for a cubic). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/reduce.h"
#include "reduce/placed.h"
#include "testlib.h"

static csub_context *ctx;

/* R = exp(angle * axis~) (Rodrigues), row-major */
static void rotation(const double a_in[3], double ang, double R[9])
{
  double n = sqrt(a_in[0] * a_in[0] + a_in[1] * a_in[1] + a_in[2] * a_in[2]);
  double a[3] = {a_in[0] / n, a_in[1] / n, a_in[2] / n}, c = cos(ang), s = sin(ang), k = 1 - c;
  const double S[9] = {0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[3 * i + j] = (i == j) * c + k * a[i] * a[j] + s * S[3 * i + j];
}

static void place(const double o[3], const double R[9], const double x[3], double y[3])
{
  for (int i = 0; i < 3; i++)
    y[i] = o[i] + R[3 * i] * x[0] + R[3 * i + 1] * x[1] + R[3 * i + 2] * x[2];
}

/* Beam of NB mixed elements along +x (length 1 m), products of the flexible pendulum,
 * iy = iz, tip mass 0.3 kg; placed by (o, R) if R != NULL. Interfaces: nodes 0 and NB. */
enum { NB = 6 };
static csub_fe_model *beam(const double o[3], const double R[9], csub_index pts[2])
{
  double X[3 * (NB + 1)];
  csub_index conn[2 * NB];
  for (int i = 0; i <= NB; i++) {
    const double x[3] = {(double)i / NB, 0, 0};
    if (R)
      place(o, R, x, X + 3 * i);
    else
      memcpy(X + 3 * i, x, sizeof x);
  }
  for (int e = 0; e < NB; e++) conn[2 * e] = e, conn[2 * e + 1] = e + 1;
  const double E = 70e9, nu = 0.3, G = E / (2 * (1 + nu)), EA = 2.8e5, GA = 1e5, EI = 20;
  csub_fe_section s = {.young = E,
                       .poisson = nu,
                       .area = EA / E,
                       .iy = EI / E,
                       .iz = EI / E,
                       .torsion_j = 2 * EI / E,
                       .shear_area_y = GA / G,
                       .shear_area_z = GA / G};
  s.density = 1.2 / s.area;
  s.orientation[1] = 1;
  if (R) /* the section's y axis turns with the mesh */
    for (int i = 0; i < 3; i++) s.orientation[i] = R[3 * i + 1];
  csub_fe_model *m = NULL;
  if (csub_fe_model_create_arrays(ctx, NB + 1, X, NB, 2, conn, "beam_mixed", &s, &m)) return NULL;
  pts[0] = 0, pts[1] = NB;
  if (csub_fe_add_point_mass(m, NB, 0.3, NULL) || csub_fe_model_finalize(m)) csub_fe_model_free(&m);
  return m;
}

/* Full tube (shell_mixed, 6 x 3, R 0.05 m, L 0.3 m) with rigid end sections whose
 * reference points are on the axis; placed through the mesh spec if R != NULL. */
static csub_fe_model *tube(const double o[3], const double R[9], csub_index pts[2])
{
  const double L = 0.3;
  csub_mesh_spec spec = {
      .kind = CSUB_MESH_TUBE, .radius = 0.05, .length = L, .n_circ = 6, .n_axial = 3, .grading = 1};
  if (R) {
    spec.placed = 1;
    memcpy(spec.place_origin, o, sizeof spec.place_origin);
    memcpy(spec.place_rotation, R, sizeof spec.place_rotation);
  }
  csub_mesh *mesh = NULL;
  csub_fe_model *m = NULL;
  if (csub_mesh_generate(ctx, &spec, &mesh)) return NULL;
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 0.5e-3};
  int rc = csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m);
  const char *names[2] = {"root", "tip"};
  for (int k = 0; k < 2 && rc == 0; k++) {
    csub_index n;
    const csub_index *idx;
    double x[3] = {k ? L : 0, 0, 0}, X[3];
    if (R)
      place(o, R, x, X);
    else
      memcpy(X, x, sizeof X);
    rc = csub_mesh_node_set(mesh, names[k], &n, &idx);
    if (rc == 0) rc = csub_fe_add_rigid_section(m, idx, n, X, &pts[k]);
  }
  if (rc == 0) rc = csub_fe_model_finalize(m);
  csub_mesh_free(&mesh);
  if (rc) csub_fe_model_free(&m);
  return m;
}

/* y = 𝓡 x on a state vector of fe: every point's translation and rotation triplet turned
 * by R (the dof indices of the copy are those of the original), stresses unchanged. */
static void place_state(const csub_fe_model *fe, const double R[9], const double *x, double *y)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  memcpy(y, x, (size_t)N * sizeof *y);
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++)
    for (int t = 0; t < 6; t += 3) {
      csub_index id[3];
      double g[3];
      for (int c = 0; c < 3; c++) {
        id[c] = csub_fe_dof_index(fe, p, t + c);
        g[c] = id[c] >= 0 ? x[id[c]] : 0;
      }
      for (int c = 0; c < 3; c++)
        if (id[c] >= 0) y[id[c]] = R[3 * c] * g[0] + R[3 * c + 1] * g[1] + R[3 * c + 2] * g[2];
    }
}

/* P (n × n, column-major): R on each frame / constraint triplet (dofs 0-2 or 3-5 of one
 * interface point, in order), the identity elsewhere; 0 if the columns do not come in
 * such triplets. */
static int coordinate_map(const csub_reduced *red, const double R[9], double *P)
{
  const int n = csub_reduced_size(red);
  memset(P, 0, (size_t)n * n * sizeof *P);
  for (int i = 0; i < n;) {
    const csub_mode_info *m = csub_reduced_mode(red, i);
    if (m->kind != CSUB_MODE_FRAME && m->kind != CSUB_MODE_CONSTRAINT) {
      P[i + (size_t)n * i] = 1;
      i++;
      continue;
    }
    if (i + 3 > n || m->dof % 3 != 0) return 0;
    for (int c = 1; c < 3; c++)
      if (csub_reduced_mode(red, i + c)->dof != m->dof + c ||
          csub_reduced_mode(red, i + c)->point != m->point)
        return 0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) P[(i + a) + (size_t)n * (i + b)] = R[3 * a + b];
    i += 3;
  }
  return 1;
}

static double max_abs(int n, const double *a)
{
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

/* y = P x (n × n column-major) */
static void matvec(int n, const double *P, const double *x, double *y)
{
  for (int i = 0; i < n; i++) {
    double s = 0;
    for (int k = 0; k < n; k++) s += P[i + (size_t)n * k] * x[k];
    y[i] = s;
  }
}

static unsigned long long rng = 88172645463325252ull;
static double urand(void) /* xorshift64 in [-1, 1] */
{
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return (double)(rng >> 11) / 4503599627370496.0 - 1.0;
}

/* The original and the placed copy of one structure in one stress formulation. */
static void compare(const char *name, csub_fe_model *fe0, const csub_index p0[2],
                    csub_fe_model *fe1, const csub_index p1[2], const double R[9], int natural,
                    csub_reduce_stress stress)
{
  csub_reduce_options o = {.natural_modes = natural, .modal_derivatives = 2, .stress = stress};
  csub_reduced *a = NULL, *b = NULL;
  CHECK_OK(red_build_placed(ctx, fe0, 2, p0, &o, NULL, &a, NULL));
  CHECK_OK(red_build_placed(ctx, fe1, 2, p1, &o, R, &b, NULL));
  if (!a || !b) {
    csub_reduced_free(&a), csub_reduced_free(&b);
    return;
  }
  const int n = csub_reduced_size(a), nf = csub_reduced_n_frame(a);
  const csub_index N = csub_reduced_n_full(a);
  CHECK(csub_reduced_size(b) == n && csub_reduced_n_full(b) == N && nf == 6);
  double *P = malloc((size_t)n * n * sizeof *P), *q = malloc((size_t)n * sizeof *q);
  double *qp = malloc((size_t)n * sizeof *qp), *f = malloc((size_t)n * sizeof *f);
  double *fp = malloc((size_t)n * sizeof *fp), *Pf = malloc((size_t)n * sizeof *Pf);
  double *K = malloc((size_t)n * n * sizeof *K), *Kp = malloc((size_t)n * n * sizeof *Kp);
  double *PK = malloc((size_t)n * n * sizeof *PK), *z = malloc((size_t)N * sizeof *z);
  double *zp = malloc((size_t)N * sizeof *zp);
  csub_index ws = csub_reduced_work_size(a);
  double *work = malloc((size_t)(ws > 1 ? ws : 1) * sizeof *work);
  if (!P || !q || !qp || !f || !fp || !Pf || !K || !Kp || !PK || !z || !zp || !work) {
    CHECK(0);
    goto done;
  }
  CHECK(coordinate_map(a, R, P) && csub_reduced_size(b) == n);
  /* internal columns: ψ'_k = 𝓡ψ_k (canonical orientation in the body axes), the nodal
   * (displacement, rotation) rows relative to the column's own, the stress rows to the
   * largest stress of all (a bending mode's axial stress in a beam is round-off) */
  char *nodal = calloc((size_t)N, 1);
  if (!nodal) goto done;
  for (csub_index p = 0; p < csub_fe_n_points(fe0); p++)
    for (int d = 0; d < 6; d++)
      if (csub_fe_dof_index(fe0, p, d) >= 0) nodal[csub_fe_dof_index(fe0, p, d)] = 1;
  double dpsi[2] = {0, 0}, dsig = 0, sigmax = 0;
  for (int k = nf; k < n; k++) {
    CHECK(csub_reduced_mode(a, k)->kind == csub_reduced_mode(b, k)->kind);
    if (csub_reduced_mode(a, k)->kind == CSUB_MODE_CONSTRAINT) continue;
    place_state(fe0, R, csub_reduced_basis(a) + (size_t)N * k, z);
    const double *y = csub_reduced_basis(b) + (size_t)N * k;
    double d[2] = {0, 0}, m[2] = {0, 0};
    for (csub_index i = 0; i < N; i++) {
      int c = nodal[i] ? 0 : 1;
      d[c] = fmax(d[c], fabs(y[i] - z[i]));
      m[c] = fmax(m[c], fabs(z[i]));
    }
    if (getenv("DBG"))
      printf("  col %d %s: nodal %.3g of %.3g, stress %.3g of %.3g\n", k,
             csub_reduced_mode(a, k)->label, d[0], m[0], d[1], m[1]);
    dpsi[0] = fmax(dpsi[0], d[0] / m[0]);
    dsig = fmax(dsig, d[1]), sigmax = fmax(sigmax, m[1]);
  }
  dpsi[1] = sigmax > 0 ? dsig / sigmax : dsig;
  free(nodal);
  double dW = 0, df = 0, dK = 0, dfe = 0;
  for (int trial = 0; trial < 4; trial++) {
    for (int i = 0; i < n; i++) q[i] = 2e-2 * urand(); /* frame, constraint [m, rad], modal */
    matvec(n, P, q, qp);
    double W = 0, Wp = 0;
    CHECK_OK(csub_reduced_energy(a, q, &W, work));
    CHECK_OK(csub_reduced_energy(b, qp, &Wp, work));
    memset(K, 0, (size_t)n * n * sizeof *K), memset(Kp, 0, (size_t)n * n * sizeof *Kp);
    CHECK_OK(csub_reduced_force_tangent(a, q, f, K, work));
    CHECK_OK(csub_reduced_force_tangent(b, qp, fp, Kp, work));
    matvec(n, P, f, Pf);
    /* energy scale ½ Σ |Ā_ij q_i q_j| + |W|: the tied energy is a difference of large
     * displacement and stress terms */
    const double *Al = csub_reduced_linear(a);
    double scale = fabs(W);
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) scale += 0.5 * fabs(Al[i + (size_t)n * j] * q[i] * q[j]);
    dW = fmax(dW, fabs(Wp - W) / scale);
    for (int i = 0; i < n; i++) df = fmax(df, fabs(fp[i] - Pf[i]) / max_abs(n, f));
    /* P K Pᵀ: PK = P K, then (P K) Pᵀ column by column into K */
    for (int j = 0; j < n; j++) matvec(n, P, K + (size_t)n * j, PK + (size_t)n * j);
    const double kmax = max_abs(n * n, K);
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) {
        double s = 0;
        for (int k = 0; k < n; k++) s += PK[i + (size_t)n * k] * P[j + (size_t)n * k];
        dK = fmax(dK, fabs(Kp[i + (size_t)n * j] - s) / kmax);
      }
    if (stress == CSUB_STRESS_TIED) { /* W(q) = W_fe(Ψq), the fe energy of either copy */
      double Wa = 0, Wb = 0;
      CHECK_OK(csub_reduced_expand(a, q, z));
      CHECK_OK(csub_reduced_expand(b, qp, zp));
      CHECK_OK(csub_fe_energy(fe0, z, &Wa));
      CHECK_OK(csub_fe_energy(fe1, zp, &Wb));
      dfe = fmax(dfe, fmax(fabs(Wa - W), fabs(Wb - Wp)) / scale);
    }
  }
  static const char *const sname[3] = {"condensed", "tied", "split"};
  printf("test_reduce_placement: %s %s (n = %d): psi' - R psi %.2g (nodal), %.2g (stress); "
         "W %.2g, f %.2g, K %.2g (relative)%s",
         name, sname[stress], n, dpsi[0], dpsi[1], dW, df, dK,
         stress == CSUB_STRESS_TIED ? "; W - W_fe(Psi q) " : "\n");
  if (stress == CSUB_STRESS_TIED) printf("%.2g\n", dfe);
  CHECK(dpsi[0] < 1e-7 && dpsi[1] < 1e-7);
  CHECK(dW < 1e-10);
  CHECK(df < 1e-10);
  CHECK(dK < 1e-10);
  if (stress == CSUB_STRESS_TIED) CHECK(dfe < 1e-10);
done:
  free(P), free(q), free(qp), free(f), free(fp), free(Pf), free(K), free(Kp), free(PK);
  free(z), free(zp), free(work);
  csub_reduced_free(&a), csub_reduced_free(&b);
}

int main(void)
{
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("DBG") ? 2 : 0);
  const double o[3] = {0.3, -1.2, 2.5}, axis[3] = {1, 2, 3}, I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double R[9];
  rotation(axis, 0.7, R);
  const double *rots[2] = {I, R};
  const char *const what[2] = {"translated", "translated+rotated"};
  for (int r = 0; r < 2; r++) {
    csub_index p0[2], p1[2];
    char name[64];
    csub_fe_model *b0 = beam(o, NULL, p0), *b1 = beam(o, rots[r], p1);
    CHECK(b0 && b1);
    snprintf(name, sizeof name, "beam %s", what[r]);
    for (int s = 0; b0 && b1 && s < 3; s++) compare(name, b0, p0, b1, p1, rots[r], 4, s);
    csub_fe_model_free(&b0), csub_fe_model_free(&b1);
    csub_fe_model *t0 = tube(o, NULL, p0), *t1 = tube(o, rots[r], p1);
    CHECK(t0 && t1);
    snprintf(name, sizeof name, "tube %s", what[r]);
    for (int s = 0; t0 && t1 && s < 3; s++) compare(name, t0, p0, t1, p1, rots[r], 6, s);
    csub_fe_model_free(&t0), csub_fe_model_free(&t1);
  }
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_placement");
}
