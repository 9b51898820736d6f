/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Resume after the dynamic switch: a reduced run checkpointed after its tangent crossing
 * (where `run` turns the quasi-static coordinates dynamic) resumes dynamic, as uninterrupted. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * tests/dyn/shaft-reduced.yaml: the asymmetric shaft (EI_1 = 1.4e4 N m², EI_2 = 2 EI_1,
 * ρA = 1.2 kg/m, L = 10 m) spun up about its own axis by the spin-up law to ω_s = 6 rad/s
 * in T_s = 3 s, reduced (model 1) with every internal mode quasi-static. In the rotating
 * frame the first bending mode of the soft direction diverges once the rate exceeds
 * ω_1 = 1.8751² √(EI_1/(ρA L⁴)) = 3.7977 rad/s (Euler–Bernoulli; centrifugal softening
 * K − Ω² M): the tangent's λ_1 crosses zero there and `run` switches to all-dynamic
 * coordinates. Checks:
 *  - the rate of the spin-up law at the located crossing is ω_1 (1 %: discretization and
 *    reduction), so the switch happens where the physics says;
 *  - a run stopped at 2.2 s (after the switch; checkpoint) and resumed gives the
 *    uninterrupted history to 1e-6 of the peak, reports 0 quasi-static coordinates and the
 *    same switch time and crossings (the bug: it resumed quasi-static, whose history
 *    differs from the all-dynamic one by far more);
 *  - a checkpoint in the old format (no layout field) is refused with a message naming
 *    the file and the field.
 */
enum { MAXROWS = 400 };

static const double OMEGA_S = 6.0, T_S = 3.0;

static double law_rate(double t)
{
  return OMEGA_S / T_S * (t - T_S / (2 * M_PI) * sin(2 * M_PI * t / T_S));
}

/* time, tip_uy, tip_uz columns; returns the number of rows */
static int read_history(const char *path, double *t, double *uy, double *uz)
{
  FILE *f = fopen(path, "r");
  if (f == NULL) return -1;
  char line[16384];
  int n = 0;
  if (fgets(line, sizeof line, f) == NULL) n = -1;
  while (n >= 0 && n < MAXROWS && fgets(line, sizeof line, f)) {
    double a, b, c, e;
    if (sscanf(line, "%lf,%lf,%lf,%lf", &a, &b, &c, &e) != 4) break;
    t[n] = a, uy[n] = c, uz[n] = e;
    n++;
  }
  fclose(f);
  return n;
}

/* whole file into a malloc'ed NUL-terminated buffer */
static char *slurp(const char *path, long *len)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *b = malloc((size_t)n + 1);
  if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
    free(b);
    b = NULL;
  }
  fclose(f);
  if (b) b[n] = 0;
  if (len) *len = n;
  return b;
}

static double json_number(const char *text, const char *key)
{
  char pat[96];
  snprintf(pat, sizeof pat, "\"%s\": ", key);
  const char *p = text ? strstr(text, pat) : NULL;
  return p ? strtod(p + strlen(pat), NULL) : NAN;
}

/* the first value and the count of the array "key": [...] */
static int json_array(const char *text, const char *key, double *first)
{
  char pat[96];
  snprintf(pat, sizeof pat, "\"%s\": [", key);
  const char *p = text ? strstr(text, pat) : NULL;
  *first = NAN;
  if (!p) return -1;
  p += strlen(pat);
  int n = 0;
  for (;;) {
    char *e;
    double v = strtod(p, &e);
    if (e == p) break;
    if (n == 0) *first = v;
    n++;
    p = e;
    while (*p == ',' || *p == ' ' || *p == '\n') p++;
  }
  return n;
}

/* OpenBLAS (csub_deps) threads make the 20 × 20 dsygv of every step 10× slower on a loaded
 * machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "tests/dyn/shaft-reduced.yaml", 0, NULL, &model));
  if (model == NULL) return csub_test_summary("test_dyn_resume_switch");
  model->outputs.vtu_interval = 0;
  /* a folder of this process: the checkout is shared, another build may run this test */
  char da[128], db[128];
  snprintf(da, sizeof da, "results/test-dyn-resume-switch/%ld/a", (long)getpid());
  snprintf(db, sizeof db, "results/test-dyn-resume-switch/%ld/b", (long)getpid());
  CHECK_OK(csub_mkdir_p(ctx, da));
  CHECK_OK(csub_mkdir_p(ctx, db));
  char pa[256], pb[256], pp[256], pc[256], sa[256], sb[256];
  snprintf(pa, sizeof pa, "%s/history.csv", da);
  snprintf(sa, sizeof sa, "%s/summary.json", da);
  snprintf(pb, sizeof pb, "%s/history.csv", db);
  snprintf(sb, sizeof sb, "%s/summary.json", db);
  snprintf(pp, sizeof pp, "%s/history.csv.partial", db);
  snprintf(pc, sizeof pc, "%s/checkpoint.bin", db);
  remove(pb), remove(pp), remove(pc);
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.checkpoint_wall = -1;
  CHECK_OK(csub_study_run_ex(ctx, model, da, &ro)); /* uninterrupted */
  char *ja = slurp(sa, NULL);
  double tc = NAN;
  int nca = json_array(ja, "tangent_crossings", &tc);
  double t_sw_a = json_number(ja, "dynamic_switch_s");
  double qs_a = json_number(ja, "quasi_static_coordinates");
  const double w1 = 1.8751 * 1.8751 * sqrt(1.4e4 / (1.2 * 1e4));
  printf("test_dyn_resume_switch: uninterrupted: crossings %d, first at %.6f s (law rate "
         "%.5f rad/s, omega_1 %.5f: %+.3f %%), switch at %.6f s, quasi-static at the end %g\n",
         nca, tc, law_rate(tc), w1, 100 * (law_rate(tc) / w1 - 1), t_sw_a, qs_a);
  CHECK(nca >= 1);
  CHECK_CLOSE(law_rate(tc), w1, 0.01, 0);
  CHECK_CLOSE(t_sw_a, tc, 1e-12, 0);
  CHECK(qs_a == 0);
  const double t1 = 2.2; /* after the crossing (≈ 1.7 s) */
  CHECK(tc < t1);

  ro.stop_time = t1; /* "interrupted" after the switch */
  CHECK_OK(csub_study_run_ex(ctx, model, db, &ro));
  long clen = 0;
  char *ck = slurp(pc, &clen); /* the checkpoint at t1, for the old-format case below */
  CHECK(ck != NULL && clen > 0);
  ro.stop_time = 0;
  ro.resume = 1;
  CHECK_OK(csub_study_run_ex(ctx, model, db, &ro));
  char *jb = slurp(sb, NULL);
  double tcb = NAN;
  int ncb = json_array(jb, "tangent_crossings", &tcb);
  double t_sw_b = json_number(jb, "dynamic_switch_s");
  double qs_b = json_number(jb, "quasi_static_coordinates");
  CHECK(qs_b == 0); /* dynamic after the resume */
  CHECK_CLOSE(t_sw_b, t_sw_a, 1e-12, 0);
  CHECK(ncb == nca);
  CHECK_CLOSE(tcb, tc, 1e-12, 0);

  static double ta[MAXROWS], ya[MAXROWS], za[MAXROWS], tb[MAXROWS], yb[MAXROWS], zb[MAXROWS];
  int na = read_history(pa, ta, ya, za), nb = read_history(pb, tb, yb, zb);
  CHECK(na == 121);
  CHECK(nb == na);
  double peak = 0, diff = 0, tdiff = 0;
  for (int k = 0; k < na && k < nb; k++) {
    peak = fmax(peak, fmax(fabs(ya[k]), fabs(za[k])));
    diff = fmax(diff, fmax(fabs(ya[k] - yb[k]), fabs(za[k] - zb[k])));
    tdiff = fmax(tdiff, fabs(ta[k] - tb[k]));
  }
  printf("test_dyn_resume_switch: stopped at %.2f s and resumed: rows %d / %d, peak tip %.4e m, "
         "max |uninterrupted - resumed| = %.3e m (%.2e of the peak), quasi-static after "
         "resume %g\n",
         t1, na, nb, peak, diff, diff / peak, qs_b);
  CHECK(tdiff < 1e-12);
  CHECK(peak > 1e-5);
  CHECK(diff <= 1e-6 * peak);

  /* the same checkpoint in the old layout (format 1: no coordinate layout) is refused */
  if (ck && clen > 8 + 3 * 8) {
    long n = (long)((const int64_t *)(ck + 8))[2];
    FILE *f = fopen(pc, "wb");
    CHECK(f != NULL);
    if (f) {
      fwrite("CSUBDCK1", 1, 8, f);
      fwrite(ck + 8, 1, 16, f);          /* ny, n_extra */
      fwrite(ck + 32, 1, 8 * 8 + 16, f); /* counters, t, h */
      /* y, y', extra, then the end mark (format 3's IDA history after extra dropped) */
      long ny = (long)((const int64_t *)(ck + 8))[0], nx = (long)((const int64_t *)(ck + 8))[1];
      long body = 8 * (2 * ny + nx);
      if (32 + 80 + n + body <= clen) fwrite(ck + 32 + 80 + n, 1, (size_t)body, f);
      fwrite("CSUBEND", 1, 8, f);
      fclose(f);
    }
    CHECK(csub_study_run_ex(ctx, model, db, &ro) == CSUB_EINPUT);
    const char *msg = csub_context_last_error(ctx);
    printf("test_dyn_resume_switch: old-format checkpoint: %s\n", msg);
    CHECK(strstr(msg, "checkpoint.bin") != NULL && strstr(msg, "algebraic") != NULL);
  }
  free(ck), free(ja), free(jb);
  if (csub_test_failures == 0 &&
      !getenv("KEEP")) { /* keep the folders of a failed run for inspection */
    static const char *const files[] = {"history.csv", "history.csv.partial", "summary.json",
                                        "checkpoint.bin", "history.resumed-from.csv"};
    char path[300];
    for (int w = 0; w < 2; w++) {
      for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", w ? db : da, files[i]);
        remove(path);
      }
      remove(w ? db : da);
    }
    snprintf(path, sizeof path, "results/test-dyn-resume-switch/%ld", (long)getpid());
    remove(path);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_resume_switch");
}
