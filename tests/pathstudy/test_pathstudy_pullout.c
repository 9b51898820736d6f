/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pull-out of an open-ended cylinder (Sze, Liu & Lo 2004, problem 3.5) up to the snap. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Sze, Liu & Lo (2004), FEAD 40:1551-1569, table of problem 3.5 (sze35_ref.dat, copies in
 * MBDyn's tests/plates/sze2004/sze35): P/Pmax, w_A, -u_B, -u_C, Pmax = 40000, Sze's 24x36
 * mesh on 1/8 of the shell. The jump between 0.50 and 0.525 is the snap-through. */
static const double ref[][4] = {{0.025, 0.819, 0.864, 0.872}, {0.05, 1.260, 1.471, 1.493},
                                {0.10, 1.707, 2.217, 2.293},  {0.15, 1.936, 2.641, 2.792},
                                {0.20, 2.079, 2.904, 3.106},  {0.30, 2.257, 3.227, 3.452}};
enum { NREF = sizeof ref / sizeof ref[0], MAXP = 400 };
static const double PMAX = 40000, R = 4.953, L = 10.35;
/* The mesh study of this model (docs/path-study.md, "Pull-out"): 8x12, 12x18 and 16x24
 * elements per eighth (PULLOUT_MESH=16x24, 24x36, 32x48). DEV is the finest mesh's
 * deviation from Sze's value, what the element itself gives (the finer meshes are softer,
 * by 0.2-0.4 % from 8x12 to 12x18 and 0.03-0.1 % more to 16x24: converging); DIST is this
 * mesh's (8x12) distance from the finest, its discretization error. A value must lie
 * within 2 DIST of Sze's value times (1 + DEV): the factor 2 covers what the finest mesh
 * still misses (a third of DIST by the series) and the sampling (< 5e-4). Not asserted
 * at 0.30 Pmax: the finer meshes fold before it (0.2991 and 0.2969 Pmax), so there the
 * default mesh's value sits just below a fold that moves with the mesh (printed only). */
static const double DEV[NREF][3] = {{0.0202, 0.0255, 0.0249}, {0.0422, 0.0610, 0.0607},
                                    {0.0605, 0.1030, 0.1056}, {0.0619, 0.1143, 0.1242},
                                    {0.0589, 0.1119, 0.1207}, {0, 0, 0}};
static const double DIST[NREF][3] = {{0.0021, 0.0031, 0.0038}, {0.0022, 0.0027, 0.0035},
                                     {0.0025, 0.0020, 0.0029}, {0.0032, 0.0018, 0.0024},
                                     {0.0040, 0.0022, 0.0024}, {0, 0, 0}};
/* The snap by the same study: P/Pmax 0.3264, 0.3156, 0.3105 (not converged: 3 % per
 * refinement, and a third of Sze's 0.50-0.525), w_A 2.4510, 2.4567, 2.4560 (Sze 2.473) */
static const double SNAP_P_FINE = 0.3105, SNAP_P_DIST = 0.0159;
static const double SNAP_W_FINE = 2.4560, SNAP_W_DIST = 0.0050;

typedef struct samples {
  csub_index dA, dB, dC; /* z indices of w_A (uz at A), u_B and u_C (uy at B, C) */
  int n;
  double P[MAXP], v[MAXP][3];
  /* the snap: the first limit maximum after which the load falls by SNAP_DROP before it
   * rises above that maximum again */
  double cand_P, cand_w; /* the latest limit maximum not yet overtaken (cand_P < 0: none) */
  double snap_P, snap_w; /* the snap once its drop is seen (snap_P < 0: not yet) */
  int after_snap;
} samples;

/* A fold is a snap when the load falls below its maximum by more than one load increment
 * of Sze's table, 0.025 Pmax: a shallower fold is invisible at the table's resolution
 * (its jump lands on the same table entry). Measured on this mesh: the first fold, at
 * 0.3052 Pmax, drops by 1e-4 Pmax (4 N, a real fold that full Newton's longer steps passed
 * over); the next, at 0.3264 Pmax, by 0.048 Pmax. */
static const double SNAP_DROP = 0.025;

static int on_point(void *user, const csub_study_path_sample *s)
{
  samples *sm = user;
  const double wA = s->z[sm->dA];
  if (sm->snap_P < 0 && sm->n < MAXP) { /* the rising part and the snap's fold */
    sm->P[sm->n] = s->load;
    sm->v[sm->n][0] = wA;
    sm->v[sm->n][1] = -s->z[sm->dB];
    sm->v[sm->n][2] = -s->z[sm->dC];
    sm->n++;
  }
  if (getenv("CSUB_TEST_VERBOSE"))
    printf("test_pathstudy_pullout: point %ld %s P/Pmax = %.6f w_A = %.5f\n", s->step, s->type,
           s->load / PMAX, wA);
  if (sm->snap_P < 0) {
    if (sm->cand_P >= 0 && s->load > sm->cand_P) sm->cand_P = -1; /* overtaken: no snap */
    if (strcmp(s->type, "limit_max") == 0 && sm->cand_P < 0) sm->cand_P = s->load, sm->cand_w = wA;
    if (sm->cand_P >= 0 && s->load < sm->cand_P - SNAP_DROP * PMAX)
      sm->snap_P = sm->cand_P, sm->snap_w = sm->cand_w;
  }
  if (sm->snap_P >= 0) sm->after_snap++;
  return sm->after_snap > 0;
}

/* the fe point at X (within 1e-6 R), or -1 */
static csub_index point_at(const csub_fe_model *fe, double x, double y, double z)
{
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++) {
    double X[3];
    if (csub_fe_point_coords(fe, p, X) == CSUB_OK && fabs(X[0] - x) < 1e-6 * R &&
        fabs(X[1] - y) < 1e-6 * R && fabs(X[2] - z) < 1e-6 * R)
      return p;
  }
  return -1;
}

/* The quadratic through points j, j+1, j+2 at P. */
static double quad(const samples *sm, int j, int k, double P)
{
  const double *x = sm->P + j, y0 = sm->v[j][k], y1 = sm->v[j + 1][k], y2 = sm->v[j + 2][k];
  const double d1 = (y1 - y0) / (x[1] - x[0]),
               d2 = ((y2 - y1) / (x[2] - x[1]) - d1) / (x[2] - x[0]);
  return y0 + (P - x[0]) * d1 + (P - x[0]) * (P - x[1]) * d2;
}

/* Values at load P on the rising part (before the first fold): the mean of the two
 * quadratics through the bracket [i-1, i] and either neighbour, and in err[] half their
 * difference, an estimate of the sampling error (third order in the step). 0 if P is
 * not on the rising part or has no neighbours on both sides. */
static int values_at(const samples *sm, double P, double out[3], double err[3])
{
  for (int i = 1; i < sm->n; i++) {
    if (sm->P[i] < sm->P[i - 1]) return 0; /* past the rising part */
    if (!(sm->P[i - 1] <= P && sm->P[i] >= P)) continue;
    if (i < 2 || i + 1 >= sm->n || sm->P[i + 1] < sm->P[i]) return 0;
    for (int k = 0; k < 3; k++) {
      const double qa = quad(sm, i - 2, k, P), qb = quad(sm, i - 1, k, P);
      out[k] = 0.5 * (qa + qb);
      err[k] = 0.5 * fabs(qa - qb);
    }
    return 1;
  }
  return 0;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  /* PULLOUT_MESH=NAXIALxNCIRC (the model's n_axial x n_circ): the mesh study of
   * docs/path-study.md, which prints the values and checks only the sampling */
  const char *mesh = getenv("PULLOUT_MESH");
  int na = 16, nc = 24;
  if (mesh && sscanf(mesh, "%dx%d", &na, &nc) != 2) {
    fprintf(stderr, "test_pathstudy_pullout: PULLOUT_MESH '%s' is not NAXIALxNCIRC\n", mesh);
    return 2;
  }
  const int study = mesh != NULL;
  char s1[32], s2[32];
  snprintf(s1, sizeof s1, "n_axial=%d", na);
  snprintf(s2, sizeof s2, "n_circ=%d", nc);
  const char *sets[] = {s1, s2};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/benchmarks/sze-pullout.yaml", 2, sets, &model));
  /* Bounded steps: |ΔP| ≤ arc_max · p_stop = 0.0138 Pmax, so that the values at Sze's loads
   * do not rest on how long a step the corrector happened to allow (the quadratic
   * through three points then differs from the linear interpolation by < 0.1 %) */
  model->solver.path.arc_max = 0.025;
  static samples sm = {.cand_P = -1, .snap_P = -1};
  /* the study builds the same substructure: its unknowns are numbered alike */
  csub_study_fe *s = NULL;
  CHECK_OK(csub_study_fe_build(ctx, model, 0, "path", CSUB_SUPPORT_JOINTS_FIXED, &s));
  csub_index pA = point_at(s->fe, L / 2, 0, R), pB = point_at(s->fe, L / 2, R, 0),
             pC = point_at(s->fe, 0, R, 0);
  CHECK(pA >= 0 && pB >= 0 && pC >= 0);
  sm.dA = csub_fe_dof_index(s->fe, pA, 2);
  sm.dB = csub_fe_dof_index(s->fe, pB, 1);
  sm.dC = csub_fe_dof_index(s->fe, pC, 1);
  const long long n_unknowns = (long long)csub_fe_n_unknowns(s->fe);
  csub_study_fe_free(&s);
  CHECK(sm.dA >= 0 && sm.dB >= 0 && sm.dC >= 0);

  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = &sm};
  csub_study_path_result r;
  const double c0 = csub_cpu_seconds();
  int rc = csub_study_path(ctx, model, NULL, &o, &r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  printf("test_pathstudy_pullout: mesh %dx%d (%dx%d per eighth), %lld unknowns, %ld points, "
         "%.1f s CPU\n",
         na, nc, na / 2, nc / 2, n_unknowns, r.n_points, csub_cpu_seconds() - c0);
  static const char *const name[3] = {"w_A", "-u_B", "-u_C"};
  for (int k = 0; k < NREF; k++) {
    double v[3] = {0, 0, 0}, err[3] = {1, 1, 1};
    const int asserted = DEV[k][0] != 0;
    const int on = values_at(&sm, ref[k][0] * PMAX, v, err);
    if (!on) printf("test_pathstudy_pullout: P/Pmax = %.3f is past the first fold\n", ref[k][0]);
    CHECK(on || (study && !asserted));
    for (int c = 0; on && c < 3; c++) {
      printf("test_pathstudy_pullout: P/Pmax = %.3f, %s = %.4f (Sze %.3f, %+.2f%%; sampling "
             "%.1e)\n",
             ref[k][0], name[c], v[c], ref[k][c + 1], 100 * (v[c] / ref[k][c + 1] - 1),
             err[c] / v[c]);
      CHECK(err[c] < 5e-4 * v[c]); /* the value is the path's, not the sampling's */
      if (study || !asserted) continue;
      /* softer than Sze from the first step (the moderate-rotation element), by the
       * element's deviation within this mesh's discretization error */
      CHECK(v[c] > ref[k][c + 1]);
      CHECK_CLOSE(v[c] / ref[k][c + 1] - 1, DEV[k][c], 0, 2 * DIST[k][c]);
    }
  }
  if (sm.snap_P >= 0)
    printf("test_pathstudy_pullout: snap (the first limit maximum followed by a load drop of "
           "%.3f Pmax) P/Pmax = %.4f, w_A = %.4f (Sze: jump between 0.50 and 0.525, w_A "
           "2.473 before it); first limit of all P/Pmax = %.4f, w_A = %.4f\n",
           SNAP_DROP, sm.snap_P / PMAX, sm.snap_w, r.n_limit ? r.limit_load[0] / PMAX : 0.0,
           r.n_limit ? r.limit_deflection[0] : 0.0);
  CHECK(sm.snap_P >= 0);
  if (sm.snap_P >= 0 && !study) {
    /* early (a third below Sze's 0.50-0.525, docs/path-study.md), at nearly Sze's w_A
     * (-0.7 % on the finest mesh), each within twice this mesh's distance from the
     * finest; the first fold (0.3052 Pmax, drop 4 N) is not the snap */
    CHECK(sm.snap_P / PMAX < 0.50);
    CHECK_CLOSE(sm.snap_P / PMAX, SNAP_P_FINE, 0, 2 * SNAP_P_DIST);
    CHECK_CLOSE(sm.snap_w, SNAP_W_FINE, 0, 2 * SNAP_W_DIST);
    CHECK(fabs(sm.snap_w / 2.473 - 1) < 0.02);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_pullout");
}
