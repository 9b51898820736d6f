/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The tube's ±P paths on a small mesh: limit points, mirror symmetry, bounds, states C and
 * D (equilibrium, files), checkpoint and resume. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

static const char *const sets_small[] = {"n_circ=8", "n_axial=10"};
static const double E = 70e9, NU = 0.3, R = 0.05, T = 0.5e-3, LEN = 2.0;

static csub_model *load(csub_context *ctx, int sign, const char *extra)
{
  const char *sets[4] = {sets_small[0], sets_small[1], sign > 0 ? "load_sign=1" : "load_sign=-1",
                         extra};
  csub_model *m = NULL;
  if (csub_model_load(ctx, "models/tube.yaml", extra ? 4 : 3, sets, &m)) return NULL;
  return m;
}

/* The points of a run, by step: λ and tip deflection. */
enum { MAX_REC = 400 };
typedef struct rec {
  double lambda[MAX_REC], defl[MAX_REC];
  long first, last; /* steps recorded */
} rec;

static int record(void *user, const csub_study_path_sample *s)
{
  rec *r = user;
  if (s->step < 0 || s->step >= MAX_REC) return 0;
  if (r->last < 0) r->first = s->step;
  r->lambda[s->step] = s->lambda;
  r->defl[s->step] = s->deflection;
  r->last = s->step;
  return 0;
}

static int file_exists(const char *dir, const char *name)
{
  char p[1024];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return access(p, R_OK) == 0;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  char dir[512];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "pathstudy") == 0);

  /* (1) −P (the model's default sign) with files */
  csub_model *mm = load(ctx, -1, NULL);
  CHECK(mm != NULL);
  if (!mm) return csub_test_summary("test_pathstudy_tube");
  csub_study_path_result rm, rp;
  double rmax = 0, pmax = 0;
  static rec rec_m = {.last = -1}, rec_r = {.last = -1};
  csub_study_path_options o1 = {.point_cb = record, .point_user = &rec_m};
  CHECK_OK(csub_study_path(ctx, mm, dir, &o1, &rm));
  CHECK(rm.n_limit >= 1 && rm.limit_is_max[0]);
  int fbif = -1, fk = -1; /* the first critical point: the limit maximum (no bifurcation) */
  CHECK(csub_study_path_first_critical(&rm, &fbif, &fk) == 1 && fbif == 0 && fk == 0);
  CHECK(csub_study_path_first_critical(NULL, &fbif, &fk) == 0);
  CHECK(file_exists(dir, "path.csv") && file_exists(dir, "summary.json"));
  CHECK(file_exists(dir, "state_C.bin") && file_exists(dir, "state_0000.vtu"));
  CHECK(!file_exists(dir, "path.csv.partial"));
  CHECK(rm.deflection_c > 0);

  csub_study_fe *s = NULL;
  CHECK_OK(csub_study_fe_build(ctx, mm, 0, "path", CSUB_SUPPORT_JOINTS_FIXED, &s));
  /* (4) states C and D in memory for +P: equilibrium f_int(z) = λ p at C, C is the limit,
   * D at d_factor times C's deflection; the state file of run (1) is in equilibrium */
  const csub_index n = csub_fe_n_unknowns(s->fe);
  double *zc = malloc((size_t)n * sizeof *zc), *zd = malloc((size_t)n * sizeof *zd);
  double *zf = malloc((size_t)n * sizeof *zf), *f = malloc((size_t)n * sizeof *f);
  double *p = malloc((size_t)n * sizeof *p);
  csub_study_path_result rs;
  CHECK_OK(csub_study_path_states(ctx, mm, 0, 1, n, zc, zd, &rs));
  CHECK(rs.have_c && rs.have_d);
  rp = rs;
  /* (2) the tube is symmetric about the plane y = 0, so the ±P paths are mirror images:
   * equal limit loads and deflections (to the location tolerance) */
  CHECK(rp.n_limit >= 1);
  if (rm.n_limit >= 1 && rp.n_limit >= 1) {
    CHECK_CLOSE(rp.limit_load[0], rm.limit_load[0], 1e-6, 0);
    CHECK_CLOSE(rp.limit_deflection[0], rm.limit_deflection[0], 1e-6, 0);
  }
  CHECK_CLOSE(rs.lambda_c * rs.load_ref, rp.limit_load[0], 1e-9, 0);
  CHECK_CLOSE(rs.deflection_d, 1.5 * rs.deflection_c, 1e-12, 0);
  CHECK_OK(csub_fe_internal_force(s->fe, zc, f));
  CHECK_OK(csub_fe_load_vector(s->fe, p));
  /* the model's p is for −P: +P is −p */
  for (csub_index i = 0; i < n; i++) {
    rmax = fmax(rmax, fabs(f[i] + rs.lambda_c * p[i]));
    pmax = fmax(pmax, fabs(rs.lambda_c * p[i]));
  }
  CHECK(rmax < 1e-6 * pmax);
  /* (3) bounds of the limit load. Lower: Brazier's limit moment of a long tube with free
   * ovalization, M_B = 0.9873 E r t²/√(1−ν²) (Brazier 1927): the rigid end sections and
   * the moment that falls linearly towards the tip only restrain ovalization, so the
   * root moment P·L at the limit exceeds M_B. Upper: the linear buckling load about the
   * linear prestress of the same mesh (csub_fe_buckle): prebuckling ovalization only
   * lowers the load the tube can carry. */
  const double MB = 0.9873 * E * R * T * T / sqrt(1 - NU * NU);
  double fac[2] = {0, 0};
  CHECK_OK(csub_fe_buckle(s->fe, 2, fac, NULL));
  const double lam_b = fabs(fac[0]);
  printf("test_pathstudy_tube: limit = %.2f N (tip %.4f m), +P limit = %.2f N, Brazier M_B/L = "
         "%.2f N, linear buckling = %.2f N, max ovalization = %.4f at x = %.3f m\n",
         rm.limit_load[0], rm.limit_deflection[0], rp.limit_load[0], MB / LEN, lam_b,
         rm.max_ovalization, rm.max_ovalization_x);
  CHECK(rm.limit_load[0] * LEN > MB);
  CHECK(rm.limit_load[0] < lam_b);
  /* ovalization: the bending-plane diameter shrinks (Brazier flattening), ring inside */
  CHECK(rm.max_ovalization < 0 && rm.max_ovalization_x > 0 && rm.max_ovalization_x < LEN);

  CHECK(csub_study_path_states(ctx, mm, 0, 1, n - 1, zc, NULL, NULL) == CSUB_EINPUT);
  CHECK(csub_study_path_states(ctx, mm, 0, 2, n, zc, NULL, NULL) == CSUB_EINVAL);
  char file[1024];
  snprintf(file, sizeof file, "%s/state_C.bin", dir);
  double lam = 0, w = 0;
  CHECK_OK(csub_study_path_state_read(ctx, file, n, zf, &lam, NULL, &w));
  /* the file's state is an equilibrium state of −P at its λ */
  CHECK_CLOSE(lam * rm.load_ref, rm.limit_load[0], 1e-9, 0);
  CHECK_OK(csub_fe_internal_force(s->fe, zf, f));
  rmax = 0;
  for (csub_index i = 0; i < n; i++) rmax = fmax(rmax, fabs(f[i] - lam * p[i]));
  CHECK(rmax < 1e-6 * pmax);
  CHECK_CLOSE(w, rm.deflection_c, 1e-12, 0);
  CHECK(csub_study_path_state_read(ctx, file, n + 1, zf, NULL, NULL, NULL) == CSUB_EINPUT);

  /* (5) interrupted after 5 points, then --resume: the same path as run (1), point by
   * point. The default corrector here is the modified one (MUMPS above 400 unknowns);
   * before KINSOL's residual-monitoring state was reset per corrector, this resume took
   * other steps from point 11 on (docs/path.md, "Modified Newton and resume"). */
  char dir2[512];
  CHECK(csub_test_tmpdir(dir2, sizeof dir2, "pathstudy") == 0);
  csub_study_path_options o = {.max_points = 5};
  csub_study_path_result r1, r2;
  CHECK_OK(csub_study_path(ctx, mm, dir2, &o, &r1));
  CHECK(r1.n_limit == 0);
  o.max_points = 0;
  o.resume = 1;
  o.point_cb = record;
  o.point_user = &rec_r;
  CHECK_OK(csub_study_path(ctx, mm, dir2, &o, &r2));
  CHECK(r2.n_limit == rm.n_limit);
  if (r2.n_limit >= 1) CHECK_CLOSE(r2.limit_load[0], rm.limit_load[0], 1e-9, 0);
  CHECK(r2.n_points == rm.n_points);
  CHECK(rec_r.first == 5 && rec_r.last == rec_m.last);
  double dev = 0;
  for (long k = rec_r.first; k <= rec_r.last && k <= rec_m.last; k++)
    dev = fmax(dev, fabs(rec_r.lambda[k] - rec_m.lambda[k]) / fabs(rec_m.lambda[k]) +
                        fabs(rec_r.defl[k] - rec_m.defl[k]) / fabs(rec_m.defl[k]));
  printf("test_pathstudy_tube: resumed after point 5: %ld points, largest relative deviation "
         "in load + tip = %.2e\n",
         rec_r.last - rec_r.first, dev);
  CHECK(dev < 1e-9);

  /* (6) full Newton (solver.path.corrector: full) gives the same critical points as the
   * default modified Newton, with other steps: a second corrector for the same equations */
  csub_model *mf = load(ctx, -1, "solver.path.corrector=full");
  CHECK(mf != NULL);
  csub_study_path_result rf;
  if (mf) {
    CHECK_OK(csub_study_path(ctx, mf, NULL, NULL, &rf));
    CHECK(rf.n_limit == rm.n_limit);
    for (int k = 0; k < rf.n_limit && k < rm.n_limit; k++) {
      printf("test_pathstudy_tube: limit %d: modified %.10f N (tip %.10f m), full Newton "
             "%.10f N (tip %.10f m)\n",
             k, rm.limit_load[k], rm.limit_deflection[k], rf.limit_load[k], rf.limit_deflection[k]);
      CHECK_CLOSE(rf.limit_load[k], rm.limit_load[k], 1e-9, 0);
      CHECK_CLOSE(rf.limit_deflection[k], rm.limit_deflection[k], 1e-7, 0);
    }
  }
  csub_model_free(&mf);
  CHECK(csub_study_path(ctx, mm, "/tmp/csub_pathstudy_no_such_dir_x", &o, NULL) != CSUB_OK);

  free(zc), free(zd), free(zf), free(f), free(p);
  csub_study_fe_free(&s);
  csub_model_free(&mm);
  csub_test_rmtree(dir);
  csub_test_rmtree(dir2);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_tube");
}
