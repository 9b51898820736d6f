/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path MODEL`: the static equilibrium path study and its printed summary. */
#include <stdio.h>

#include "cli/cli.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

int cli_verb_path(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  char dir[4096];
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc == CSUB_OK) {
    /* -o DIR, else results/<model name>-path/ */
    if (args->output_dir) snprintf(dir, sizeof dir, "%s", args->output_dir);
    else snprintf(dir, sizeof dir, "results/%s-path", model->name);
    rc = csub_mkdir_p(ctx, dir);
  }
  if (rc == CSUB_OK) {
    csub_study_path_options o = {.resume = args->resume};
    csub_study_path_result r = {.stop = "none"};
    rc = csub_study_path(ctx, model, dir, &o, &r);
    printf("path: unknowns = %lld\npath: points = %ld\npath: stop = %s\n"
           "path: max_load_N = %.6g\n", (long long)r.n_unknowns, r.n_points, r.stop,
           r.max_load);
    for (int i = 0; i < r.n_limit; i++)
      printf("path: limit_%s_N = %.6g, tip_m = %.6g\n", r.limit_is_max[i] ? "max" : "min",
             r.limit_load[i], r.limit_deflection[i]);
    for (int i = 0; i < r.n_bifurcation; i++)
      printf("path: bifurcation_N = %.6g, tip_m = %.6g\n", r.bifurcation_load[i],
             r.bifurcation_deflection[i]);
    printf("path: max_ovalization = %.4g, x_m = %.4g\n", r.max_ovalization,
           r.max_ovalization_x);
    printf("path: newton_iters = %ld\npath: time_s = %.2f\n", r.newton_iters, r.time_s);
    if (rc == CSUB_OK) fprintf(stderr, "path: results = %s/\n", dir);
    else fprintf(stderr, "path: failed (%s); results written so far are in %s/\n",
                 csub_strerror(rc), dir);
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}
