/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A resumed multibody run costs what the rest of the uninterrupted run costs: a rod on a
 * revolute joint (gravity, released at 0.5 rad) run to 2 s, and run again to 1 s,
 * checkpointed, rebuilt and resumed from the checkpoint to 2 s. With IDA's step history
 * in the checkpoint the resumed run's steps after 1 s must be those of the uninterrupted
 * run (within 5 %) and its final state the same to the tolerance; the total energy (an
 * invariant: no friction, no drive) is checked in both. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/rigid.h"
#include "testlib.h"

static const double A = 0.6, M = 1.5, G = 9.81;
static const char *const DIR = "results/test-rigid-resume";

/* NB rods, rod b hanging from the end of rod b − 1 (or the ground), released at PHI from
 * the vertical: the swing stays below the chart re-basing angle (1 rad), so IDA is never
 * restarted by a re-basing and the order-1 restart of a resume would show. (Two rods: a
 * double pendulum, whose step counts wander by ±10 % with any perturbation.) */
static const double PHI = 0.5;
static const int NB = 1;
static csub_rigid *build(csub_context *ctx)
{
  csub_rigid_options o = {.rtol = 1e-8, .atol = 1e-10, .gravity = {0, 0, -G}};
  csub_rigid *s = NULL;
  if (csub_rigid_create(ctx, &o, &s)) return NULL;
  const double Jc = M * A * A / 12, d[3] = {sin(PHI), 0, -cos(PHI)};
  const double c = sin(PHI), sn = cos(PHI); /* body x (the rod) along d: about y by π/2 − φ */
  for (int b = 0; b < NB; b++) {
    csub_rigid_body_desc bd = {.mass = M,
                               .inertia = {Jc / 50, 0, 0, 0, Jc, 0, 0, 0, Jc},
                               .rotation = {c, 0, sn, 0, 1, 0, -sn, 0, c}};
    csub_rigid_joint_desc j = {
        CSUB_RIGID_REVOLUTE, b, b == 0 ? CSUB_RIGID_GROUND : b - 1, {0, 0, 0}, {0, 1, 0}};
    for (int k = 0; k < 3; k++) {
      bd.position[k] = A * (b + 0.5) * d[k];
      j.point[k] = A * b * d[k];
    }
    if (csub_rigid_add_body(s, &bd, NULL) || csub_rigid_add_joint(s, &j, NULL)) {
      csub_rigid_free(&s);
      return NULL;
    }
  }
  if (csub_rigid_init(s, 0)) csub_rigid_free(&s);
  return s;
}

static void state(csub_rigid *s, double x[6], double *E)
{
  double R[9], T, V;
  csub_rigid_body_state(s, 0, x, R, NULL, NULL);
  if (NB > 1)
    csub_rigid_body_state(s, 1, x + 3, R, NULL, NULL);
  else
    memset(x + 3, 0, 3 * sizeof *x);
  csub_rigid_energy(s, &T, &V);
  *E = T + V;
}

/* Advance from 1 s to 2 s in outputs of 0.1 s; *end ← the counters at 2 s; returns the
 * steps of the first output interval (after `steps0`). */
static long second_half(csub_rigid *s, long steps0, csub_rigid_stats *end)
{
  long first = 0;
  for (int k = 11; k <= 20; k++) {
    CHECK_OK(csub_rigid_advance(s, 0.1 * k));
    if (k == 11) {
      CHECK_OK(csub_rigid_get_stats(s, end));
      first = end->steps - steps0;
    }
  }
  CHECK_OK(csub_rigid_get_stats(s, end));
  return first;
}

int main(void)
{
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  CHECK_OK(csub_mkdir_p(ctx, DIR));
  char path[256];
  snprintf(path, sizeof path, "%s/checkpoint.bin", DIR);
  const double t_mid = 1.0, t_end = 2.0;

  /* uninterrupted; and the first half of the interrupted run, checkpointed at t_mid */
  csub_rigid *s = build(ctx), *h = build(ctx);
  CHECK(s != NULL && h != NULL);
  if (s == NULL || h == NULL) return csub_test_summary("test_rigid_resume");
  double x0[6], E0, x1[6], E1, x2[6], E2;
  state(s, x0, &E0);
  csub_rigid_stats st_mid, st_end, st_res, st_done;
  for (int k = 1; k <= 10; k++) {
    CHECK_OK(csub_rigid_advance(s, 0.1 * k));
    CHECK_OK(csub_rigid_advance(h, 0.1 * k));
  }
  CHECK_OK(csub_rigid_get_stats(s, &st_mid));
  const double extra[1] = {42};
  CHECK_OK(csub_rigid_checkpoint_write(h, path, extra, 1));
  csub_rigid_free(&h);
  long first_u = second_half(s, st_mid.steps, &st_end);
  state(s, x1, &E1);

  /* a new process: the same system built again, resumed from the file */
  csub_rigid *r = build(ctx);
  CHECK(r != NULL);
  double ex[2] = {0, 0};
  int n_ex = 0;
  CHECK_OK(csub_rigid_checkpoint_read(r, path, ex, 2, &n_ex));
  CHECK(n_ex == 1 && ex[0] == 42);
  CHECK_OK(csub_rigid_get_stats(r, &st_res));
  long first_r = second_half(r, st_mid.steps, &st_done);
  state(r, x2, &E2);

  long rest_u = st_end.steps - st_mid.steps, rest_r = st_done.steps - st_res.steps;
  double dx = 0;
  for (int i = 0; i < 6; i++) dx = fmax(dx, fabs(x2[i] - x1[i]));
  printf("test_rigid_resume: steps to %.1f s = %ld; after it: uninterrupted %ld, resumed %ld "
         "(first 0.1 s: %ld / %ld; counters at the resume %ld); rebases %ld / %ld\n",
         t_mid, st_mid.steps, rest_u, rest_r, first_u, first_r, st_res.steps, st_end.rebases,
         st_done.rebases);
  printf("test_rigid_resume: max |x_resumed - x_uninterrupted| at %.1f s = %.3e m; energy "
         "drift %.2e / %.2e of m g a\n",
         t_end, dx, fabs(E1 - E0) / (M * G * A), fabs(E2 - E0) / (M * G * A));
  CHECK(st_res.steps == st_mid.steps); /* the totals continue */
  /* the history continues the step sequence (the first interval step for step); later
   * the fresh Jacobian of the new process changes Newton's path and the sequences part:
   * within 5 %, as the single-substructure resume (tests/reliability/test_kill_run.sh).
   * A restart at order 1 took 462 steps here against the uninterrupted 348 (+33 %). */
  CHECK(labs(first_r - first_u) <= 1);
  CHECK(labs(rest_r - rest_u) <= 0.05 * rest_u);
  CHECK(dx < 1e-5 * A);
  CHECK(fabs(E1 - E0) < 1e-5 * M * G * A);
  CHECK(fabs(E2 - E0) < 1e-5 * M * G * A);
  csub_rigid_free(&s);
  csub_rigid_free(&r);
  csub_context_free(&ctx);
  return csub_test_summary("test_rigid_resume");
}
