/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The path on the MUMPS LDLᵀ of K (bordering) against KLU on the bordered matrix, and the
 * exact count of unstable directions: an axially loaded cantilever strut (beam_mixed) with
 * I_y = I_z buckles in two planes at the same load, so two eigenvalues of K cross zero
 * together and det K keeps its sign. Reference: Euler's P_cr = π²EI/(4L²) (double) and
 * csub_fe_buckle's lowest load factor of the strut bending in one plane. The parity (det sign) misses that bifurcation;
 * the count (MUMPS inertia, or the dense LAPACK count) locates it. With I_y ≠ I_z (simple
 * roots) both backends give the same path point by point. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/path.h"
#include "fe/straight_beam.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { NEL = 20, MAXPT = 400 };
static const double L = 1.0, E = 2.1e11, NU = 0.3, RHO = 7850, A = 1e-3, J = 2e-9;

typedef struct fe_user {
  csub_fe_model *m;
} fe_user;

static int fe_force(void *u, const double *z, double *f)
{
  return csub_fe_internal_force(((fe_user *)u)->m, z, f);
}

static int fe_tangent(void *u, const double *z, csub_sparse *K)
{
  return csub_fe_tangent_values(((fe_user *)u)->m, z, K->values);
}

typedef struct track {
  int n;
  double lambda[MAXPT];
  int det[MAXPT];
  long unstable[MAXPT];
  int type[MAXPT];
  double pcr;
  int bad_count; /* regular points whose count contradicts the analytic one */
} track;

static int on_point(void *user, const csub_path_point *pt)
{
  track *tr = user;
  if (tr->n < MAXPT) {
    tr->lambda[tr->n] = pt->lambda;
    tr->det[tr->n] = pt->det_sign;
    tr->unstable[tr->n] = (long)pt->n_unstable;
    tr->type[tr->n] = (int)pt->type;
    tr->n++;
  }
  if (pt->type == CSUB_PATH_REGULAR && pt->n_unstable >= 0) {
    if (pt->lambda < 0.999 * tr->pcr && pt->n_unstable != 0) tr->bad_count++;
    if (pt->lambda > 1.001 * tr->pcr && pt->n_unstable != 2 && tr->pcr > 0) tr->bad_count++;
  }
  return 0;
}

typedef struct strut {
  csub_fe_model *m;
  csub_sparse *pat;
  double *p, *z0;
  unsigned char *mask;
  csub_fe_counts cnt;
  fe_user fu;
} strut;

static void strut_create(csub_context *ctx, double iy, double iz, strut *s)
{
  csub_fe_section sec = {.young = E,
                         .poisson = NU,
                         .density = RHO,
                         .area = A,
                         .iy = iy,
                         .iz = iz,
                         .torsion_j = J,
                         .orientation = {0, 1, 0}};
  CHECK_OK(fixture_straight_beam(ctx, NEL, L, &sec, &s->m));
  const csub_index root = 0;
  CHECK_OK(csub_fe_clamp(s->m, &root, 1, CSUB_FE_ALL));
  const csub_real P1[6] = {-1.0, 0, 0, 0, 0, 0};
  CHECK_OK(csub_fe_add_nodal_load(s->m, NEL, P1));
  CHECK_OK(csub_fe_model_finalize(s->m));
  const csub_index n = csub_fe_n_unknowns(s->m);
  CHECK_OK(csub_fe_counts_get(s->m, &s->cnt));
  csub_index nnz;
  const csub_index *cp, *ri;
  CHECK_OK(csub_fe_pattern(s->m, &nnz, &cp, &ri));
  CHECK_OK(csub_sparse_create_csc(ctx, n, n, cp, ri, NULL, &s->pat));
  s->p = calloc((size_t)n, sizeof *s->p);
  s->z0 = calloc((size_t)n, sizeof *s->z0);
  s->mask = calloc((size_t)n, 1);
  CHECK_OK(csub_fe_load_vector(s->m, s->p));
  for (csub_index e = 0; e < NEL; e++)
    for (int k = 0; k < 64 && csub_fe_stress_index(s->m, e, k) >= 0; k++)
      s->mask[csub_fe_stress_index(s->m, e, k)] = 1;
  s->fu.m = s->m;
}

static void strut_free(strut *s)
{
  csub_sparse_free(&s->pat);
  free(s->p);
  free(s->z0);
  free(s->mask);
  csub_fe_model_free(&s->m);
}

/* The trivial path to 1.6 P_cr on `backend` with `corrector`, dense counts up to
 * inertia_max_n. */
static void trace_with(csub_context *ctx, strut *s, csub_factor_backend backend,
                       csub_path_corrector corrector, csub_index dense_n, double pcr, track *tr,
                       csub_path_result *r)
{
  csub_path_problem pb = {.n = csub_fe_n_unknowns(s->m),
                          .force = fe_force,
                          .tangent = fe_tangent,
                          .pattern = s->pat,
                          .load = s->p,
                          .n_stress = s->cnt.stress,
                          .stress_mask = s->mask,
                          .user = &s->fu,
                          .symmetric = 1};
  tr->n = 0;
  tr->bad_count = 0;
  csub_path_options o = {.step0 = 40.0,
                         .dlambda_max = 60.0,
                         .ds_max = 0.05,
                         .max_points = 400,
                         .lambda_max = 1.6 * pcr,
                         .inertia_max_n = dense_n,
                         .factorization = backend,
                         .corrector = corrector,
                         .point_cb = on_point,
                         .point_user = tr};
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  CHECK_OK(csub_path_start(P, s->z0, 0.0));
  CHECK_OK(csub_path_run(P, r));
  CHECK(r->stop == CSUB_PATH_LAMBDA_BOUND);
  CHECK(r->backend == backend);
  CHECK(r->inertia == (backend == CSUB_FACTOR_MUMPS));
  CHECK(r->n_analyze == 1);
  csub_path_free(&P);
}

static void trace(csub_context *ctx, strut *s, csub_factor_backend backend, csub_index dense_n,
                  double pcr, track *tr, csub_path_result *r)
{
  trace_with(ctx, s, backend, CSUB_PATH_CORRECTOR_AUTO, dense_n, pcr, tr, r);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  static track t1, t2, t3;
  csub_path_result r1, r2, r3;

  /* 1. double root, I_y = I_z */
  const double I = 1e-9, pcr = M_PI * M_PI * E * I / (4 * L * L);
  strut s;
  strut_create(ctx, I, I, &s);
  /* the discrete reference: the buckling load of the strut with I_y = 4 I_z, whose lowest
   * mode bends in the I_z plane, as both of this strut's (ARPACK's nonsymmetric driver
   * returns the double root of this pencil as complex pairs) */
  double buck[1];
  {
    strut s4;
    strut_create(ctx, 4 * I, I, &s4);
    CHECK_OK(csub_fe_buckle(s4.m, 1, buck, NULL));
    strut_free(&s4);
  }
  t1.pcr = t2.pcr = pcr;
  t3.pcr = 0;
  trace(ctx, &s, CSUB_FACTOR_MUMPS, -1, pcr, &t1, &r1); /* counted by the LDLᵀ */
  trace(ctx, &s, CSUB_FACTOR_KLU, 400, pcr, &t2, &r2);  /* counted densely (dsytrf) */
  trace(ctx, &s, CSUB_FACTOR_KLU, -1, pcr, &t3, &r3);   /* parity only */
  CHECK(r1.n_bifurcation == 1 && r2.n_bifurcation == 1);
  CHECK(r3.n_bifurcation == 0); /* det K keeps its sign through the double crossing */
  CHECK(t1.bad_count == 0 && t2.bad_count == 0);
  for (int i = 0; i < t3.n; i++) CHECK(t3.unstable[i] == -1 && t3.det[i] == t3.det[0]);
  if (r1.n_bifurcation == 1 && r2.n_bifurcation == 1) {
    const double l1 = r1.bifurcation_points[0].lambda, l2 = r2.bifurcation_points[0].lambda;
    printf("test_path_factor: double root: mumps %.12g, klu+dense %.12g, fe_buckle %.12g, "
           "pi^2EI/4L^2 %.12g\n",
           l1, l2, buck[0], pcr);
    CHECK_CLOSE(l1, buck[0], 1e-7, 0);
    CHECK_CLOSE(l2, buck[0], 1e-7, 0);
    CHECK_CLOSE(l1, pcr, 5e-3, 0); /* 20 elements against Euler */
  }
  strut_free(&s);

  /* 2. simple roots (I_y = 4 I_z): the same path point by point on both backends, with
   * the same (full Newton) corrector */
  strut_create(ctx, 4 * I, I, &s);
  t1.pcr = t2.pcr = 0;
  trace_with(ctx, &s, CSUB_FACTOR_MUMPS, CSUB_PATH_CORRECTOR_FULL, -1, pcr, &t1, &r1);
  trace_with(ctx, &s, CSUB_FACTOR_KLU, CSUB_PATH_CORRECTOR_FULL, 400, pcr, &t2, &r2);
  CHECK(t1.n == t2.n && r1.n_bifurcation == 1 && r2.n_bifurcation == 1);
  double dl = 0;
  int same = 1;
  for (int i = 0; i < t1.n && i < t2.n; i++) {
    dl = fmax(dl, fabs(t1.lambda[i] - t2.lambda[i]) / pcr);
    /* the located point lies within 1e-16 of the root: either side */
    if (t1.type[i] == CSUB_PATH_BIFURCATION) continue;
    if (t1.det[i] != t2.det[i] || t1.unstable[i] != t2.unstable[i]) {
      same = 0;
      printf("test_path_factor: point %d: lambda %.12g det %d / %d, unstable %ld / %ld\n", i,
             t1.lambda[i], t1.det[i], t2.det[i], t1.unstable[i], t2.unstable[i]);
    }
  }
  printf("test_path_factor: simple root: %d points, max |dlambda|/P_cr = %.2e, bifurcation "
         "mumps %.12g klu %.12g\n",
         t1.n, dl, r1.bifurcation_points[0].lambda, r2.bifurcation_points[0].lambda);
  CHECK(same);
  CHECK(dl < 1e-9);
  CHECK_CLOSE(r1.bifurcation_points[0].lambda, r2.bifurcation_points[0].lambda, 1e-9, 0);

  strut_free(&s);
  csub_context_free(&ctx);
  return csub_test_summary("test_path_factor");
}
