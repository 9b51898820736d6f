/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A resumed run on the two-substructure KLU (csub_klu_dd, threads = 2, n ≥ 2000) costs what
 * the rest of the uninterrupted run costs: a full mixed-shell tube spun up on a skew axis,
 * checkpointed halfway (csub_dyn_checkpoint_write) and resumed in a new system
 * (csub_dyn_checkpoint_read), against the same run uninterrupted. The resumed process must
 * keep the split (before this test, its first factorization chose pivots at the resume's
 * own c_j, they crossed the substructures' border, and it went on with one KLU at about
 * 5x the cost of a refactorization on the 12 x 24 tube of models/tube.yaml,
 * docs/dynamics.md §4b), go on with the iteration matrix the run had (format 4: the same
 * steps and Jacobians, the same tip history to rounding), and count the KLU factorizations
 * on from the checkpoint. The same checkpoint rewritten in format 3 (no factorization
 * block) is still read and keeps the split. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/output.h"
#include "dyn_fixtures.h"
#include "testlib.h"

enum { NOUT = 20, KC = 10 };
static const double TEND = 0.03;
static const char *DIR = "results/test-dyn-resume-split";

typedef struct run {
  double tip[NOUT + 1][3];
  double peak;
  csub_dyn_stats at_c, end; /* at the checkpoint row and at TEND */
} run;

/* Rows k0+1..NOUT (k0 = 0: from the initial state; else from the checkpoint `resume`);
 * with `write`, a checkpoint at row KC. */
static int simulate(csub_context *ctx, csub_fe_model *fe, csub_index tip, const char *resume,
                    const char *write, run *r)
{
  csub_dyn_frame_motion mo = {{0.3, -0.4, 0.866}, {0, 0, 0}, fixture_spinup_law, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.threads = 2;
  opt.tip_point = tip;
  csub_dyn *d = NULL;
  int rc = csub_dyn_create(ctx, fe, &mo, &opt, &d);
  int k0 = resume ? KC : 0;
  if (rc == CSUB_OK)
    rc = resume ? csub_dyn_checkpoint_read(d, resume, NULL, 0, NULL)
                : csub_dyn_init(d, 0, NULL, NULL);
  if (rc == CSUB_OK && resume) csub_dyn_get_stats(d, &r->at_c);
  for (int k = k0 + 1; rc == CSUB_OK && k <= NOUT; k++) {
    csub_dyn_quantities q;
    if ((rc = fixture_row(d, TEND * k / NOUT, &q))) break;
    for (int c = 0; c < 3; c++) r->tip[k][c] = q.tip[c];
    r->peak = fmax(r->peak, sqrt(q.tip[0] * q.tip[0] + q.tip[1] * q.tip[1] + q.tip[2] * q.tip[2]));
    if (k == KC && write) {
      csub_dyn_get_stats(d, &r->at_c);
      rc = csub_dyn_checkpoint_write(d, write, NULL, 0);
    }
  }
  csub_dyn_get_stats(d, &r->end);
  csub_dyn_free(&d);
  return rc;
}

/* The format-4 file rewritten as format 3: magic CSUBDCK3, without the factorization block
 * before the end mark (int64 count, its 8 values, the two states of ny values each; ny is
 * the header's first value). */
static int write_format3(const char *in, const char *out)
{
  FILE *f = fopen(in, "rb");
  if (f == NULL) return -1;
  char *b = malloc(1 << 24);
  size_t n = b ? fread(b, 1, 1 << 24, f) : 0;
  fclose(f);
  int64_t ny = 0;
  if (n > 16) memcpy(&ny, b + 8, sizeof ny);
  const size_t block = 8 + 8 * 8 + 2 * (size_t)ny * 8, end = 8;
  int ok = ny > 0 && n > 8 + block + end && memcmp(b, "CSUBDCK4", 8) == 0;
  FILE *g = ok ? fopen(out, "wb") : NULL;
  if (g) {
    memcpy(b, "CSUBDCK3", 8);
    ok = fwrite(b, 1, n - block - end, g) == n - block - end &&
         fwrite(b + n - end, 1, end, g) == end;
    ok = fclose(g) == 0 && ok;
  }
  free(b);
  return ok && g ? 0 : -1;
}

static double rest(long end, long at_c) { return (double)(end - at_c); }

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_mesh *mesh = NULL;
  csub_index tip = -1;
  csub_fe_model *fe = fixture_tube(ctx, 12, 24, 0.5, &mesh, &tip);
  CHECK(fe != NULL);
  if (fe == NULL) return csub_test_summary("test_dyn_resume_split");
  CHECK(csub_fe_n_unknowns(fe) >= 2000); /* csub_klu_dd's threshold in the dynamics */
  CHECK_OK(csub_mkdir_p(ctx, DIR));
  char ck[256], ck3[256];
  snprintf(ck, sizeof ck, "%s/checkpoint.bin", DIR);
  snprintf(ck3, sizeof ck3, "%s/checkpoint3.bin", DIR);
  run *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b), *c = calloc(1, sizeof *c);
  CHECK_OK(simulate(ctx, fe, tip, NULL, ck, a));
  CHECK_OK(simulate(ctx, fe, tip, ck, NULL, b));
  CHECK(write_format3(ck, ck3) == 0);
  CHECK_OK(simulate(ctx, fe, tip, ck3, NULL, c));
  const csub_dyn_stats *ac = &a->at_c, *ae = &a->end, *be = &b->end;
  printf("test_dyn_resume_split: separator %ld uninterrupted, %ld resumed, %ld format 3\n",
         ae->klu_separator, be->klu_separator, c->end.klu_separator);
  printf("test_dyn_resume_split: the rest from row %d: steps %ld / %ld, Jacobians %ld / %ld, "
         "error-test failures %ld / %ld (resumed / uninterrupted); KLU factorizations %ld / "
         "%ld in all\n",
         KC, be->steps - ac->steps, ae->steps - ac->steps, be->jacobian_evals - ac->jacobian_evals,
         ae->jacobian_evals - ac->jacobian_evals, be->error_test_fails - ac->error_test_fails,
         ae->error_test_fails - ac->error_test_fails, be->klu_factor, ae->klu_factor);
  /* the split kept: the cost of every refactorization and solve of the rest */
  CHECK(ae->klu_separator > 0);
  CHECK(be->klu_separator == ae->klu_separator);
  CHECK(c->end.klu_separator == ae->klu_separator);
  /* the resumed process starts where the file says */
  CHECK(b->at_c.steps == ac->steps && b->at_c.jacobian_evals == ac->jacobian_evals);
  double ds = rest(be->steps, ac->steps), dj = rest(be->jacobian_evals, ac->jacobian_evals);
  double us = rest(ae->steps, ac->steps), uj = rest(ae->jacobian_evals, ac->jacobian_evals);
  CHECK(us > 20 && uj > 2); /* a rest worth comparing */
  /* IDA goes on with the iteration matrix the run had (format 4): the same steps and
   * set-ups (before: 268 steps both, but 11 Jacobians against 4, the resume's own set-up
   * giving the modified Newton iteration a matrix of another age) */
  CHECK(fabs(ds - us) <= 1);
  CHECK(fabs(dj - uj) <= 1);
  /* factorizations counted on (format 4): the uninterrupted run's, and the two at the
   * resume that rebuild its matrix (the pivots' fresh one, the last set-up's refactor) */
  CHECK(be->klu_factor == ae->klu_factor + 1);
  CHECK(be->klu_refactor == ae->klu_refactor + 1);
  double dev = 0, dev3 = 0;
  for (int k = KC + 1; k <= NOUT; k++)
    for (int i = 0; i < 3; i++) {
      dev = fmax(dev, fabs(b->tip[k][i] - a->tip[k][i]));
      dev3 = fmax(dev3, fabs(c->tip[k][i] - a->tip[k][i]));
    }
  printf("test_dyn_resume_split: tip history after the resume within %.2e m (format 3: %.2e "
         "m) of the uninterrupted, peak %.4e m\n",
         dev, dev3, a->peak);
  /* the same matrix and history: the same steps to rounding (measured 0; before, and
   * format 3 now: 1.4e-10 m = 2.6e-6 of the peak); format 3 to the integration tolerance */
  CHECK(a->peak > 1e-5);
  CHECK(dev <= 1e-9 * a->peak);
  CHECK(dev3 <= 1e-4 * a->peak);
  free(a);
  free(b);
  free(c);
  csub_fe_model_free(&fe);
  csub_mesh_free(&mesh);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_resume_split");
}
