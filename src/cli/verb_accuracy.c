/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub accuracy MODEL`: IDA over tolerances vs fixed-step generalized-α, work-precision table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

enum { MAX_LIST = 16 };

/* The study's options from --set accuracy.NAME=VALUE (docs/accuracy.md), kept apart from
 * the model's parameters as run.* is for `run`; the lists' storage lives in the caller. */
typedef struct accuracy_cli {
  csub_accuracy_options o;
  csub_real rtol[MAX_LIST];
  long ga_steps[MAX_LIST];
} accuracy_cli;

/* A comma-separated list of numbers > 0 ("none" = empty) into out[]; the count, −1 if bad. */
static int number_list(const char *v, double *out, int whole)
{
  if (strcmp(v, "none") == 0) return 0;
  int n = 0;
  for (const char *p = v; *p;) {
    char *end = NULL;
    double x = strtod(p, &end);
    if (end == p || !(x > 0) || n == MAX_LIST || (whole && x != (double)(long)x)) return -1;
    out[n++] = x;
    if (*end == ',' && end[1])
      end++;
    else if (*end)
      return -1;
    p = end;
  }
  return n;
}

static int accuracy_option(accuracy_cli *a, const char *kv)
{
  const char *eq = strchr(kv, '=');
  if (eq == NULL) {
    fprintf(stderr, "corosub: --set accuracy.%s: expected accuracy.NAME=VALUE\n", kv);
    return CSUB_EINPUT;
  }
  const char *v = eq + 1;
  size_t k = (size_t)(eq - kv);
  double list[MAX_LIST], x = 0;
  char *end = NULL;
  if (k == 10 && strncmp(kv, "controller", k) == 0) {
    if (strcmp(v, "run") == 0 || strcmp(v, "undamped") == 0) {
      a->o.controller = v[0] == 'r' ? CSUB_ACCURACY_RUN : CSUB_ACCURACY_UNDAMPED;
      return CSUB_OK;
    }
  } else if (k == 16 && strncmp(kv, "start_checkpoint", k) == 0) {
    a->o.start_checkpoint = *v ? v : NULL;
    return CSUB_OK;
  } else if ((k == 4 && strncmp(kv, "rtol", k) == 0) ||
             (k == 8 && strncmp(kv, "ga_steps", k) == 0)) {
    int whole = kv[0] == 'g', n = number_list(v, list, whole);
    if (n >= 0) {
      /* the arrays, also for an empty list: the study reads NULL as "the default list",
       * n = 0 with an array as "no rows of this kind" */
      for (int i = 0; i < n; i++) {
        if (whole)
          a->ga_steps[i] = (long)list[i];
        else
          a->rtol[i] = list[i];
      }
      if (whole) {
        a->o.n_ga = n;
        a->o.ga_steps = a->ga_steps;
      } else {
        a->o.n_rtol = n;
        a->o.rtol = a->rtol;
      }
      return CSUB_OK;
    }
  } else {
    /* the numeric options: > 0; samples whole, rho_inf ≤ 1 */
    const struct {
      const char *name;
      csub_real *real;
      int *whole;
      csub_real max;
    } num[] = {{"t_end", &a->o.t_end, NULL, HUGE_VAL},
               {"ref_rtol", &a->o.ref_rtol, NULL, HUGE_VAL},
               {"samples", NULL, &a->o.n_samples, 1e9},
               {"rho_inf", &a->o.rho_inf, NULL, 1},
               {"ga_newton_rtol", &a->o.ga_newton_rtol, NULL, HUGE_VAL}};
    size_t m = 0, nn = sizeof num / sizeof num[0];
    while (m < nn && !(strlen(num[m].name) == k && strncmp(kv, num[m].name, k) == 0)) m++;
    if (m == nn) {
      fprintf(stderr,
              "corosub: unknown accuracy option 'accuracy.%.*s' (controller, start_checkpoint, "
              "t_end, rtol, ref_rtol, ga_steps, rho_inf, samples, ga_newton_rtol)\n",
              (int)k, kv);
      return CSUB_EINPUT;
    }
    x = strtod(v, &end);
    if (end != v && *end == '\0' && x > 0 && x <= num[m].max &&
        (!num[m].whole || x == (double)(long)x)) {
      if (num[m].whole)
        *num[m].whole = (int)x;
      else
        *num[m].real = x;
      return CSUB_OK;
    }
  }
  fprintf(stderr,
          "corosub: accuracy.%.*s: bad value '%s' (controller: run or undamped; rtol: numbers "
          "> 0 separated by commas, or none; ga_steps: whole numbers > 0, or none; t_end, "
          "ref_rtol, ga_newton_rtol: > 0; rho_inf: in (0, 1]; samples: a whole number > 0)\n",
          (int)k, kv, v);
  return CSUB_EINPUT;
}

int cli_verb_accuracy(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  /* every default (study.h); the controller and start checkpoint, unless given here, from
   * the model parameters accuracy_controller / accuracy_start_checkpoint if declared */
  accuracy_cli a;
  memset(&a, 0, sizeof a);
  const char *sets[CLI_MAX_SET];
  int n_sets = 0;
  for (int i = 0; i < args->n_sets; i++) {
    if (strncmp(args->sets[i], "accuracy.", 9) != 0)
      sets[n_sets++] = args->sets[i];
    else if (accuracy_option(&a, args->sets[i] + 9))
      return CSUB_EXIT_INPUT;
  }
  int rc = csub_model_load(ctx, args->model_path, n_sets, sets, &model);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
  }
  if (rc == CSUB_OK) {
    rc = csub_study_accuracy(ctx, model, &a.o, dir, NULL);
    cli_result_dir_close(ctx, dir);
    if (rc == CSUB_OK) {
      /* csub_study_accuracy prints the work-precision rows on stderr as it goes */
      fprintf(stderr, "accuracy: results = %s/\n", dir);
    } else {
      fprintf(stderr, "accuracy: failed (%s); results written so far are in %s/\n",
              csub_strerror(rc), dir);
    }
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
