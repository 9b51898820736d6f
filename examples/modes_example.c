/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Using libcorosub from a program: load a model file with overrides, check it, compute
 * its natural frequencies and print them. Built against the installed package by
 * examples/CMakeLists.txt (find_package) or pkg-config:
 *   cc modes_example.c $(pkg-config --cflags --libs corosub) -o modes_example
 * Usage: modes_example MODEL.yaml OUTDIR [NAME=VALUE ...] */
#include <stdio.h>
#include <stdlib.h>

#include <corosub/core.h>
#include <corosub/model.h>
#include <corosub/output.h>
#include <corosub/study.h>

/* Every library error arrives here with its status and message (file:line:col for
 * model files); the calls also return the status. */
static void on_error(int status, const char *file, int line, const char *func, const char *message,
                     void *data)
{
  (void)file;
  (void)line;
  (void)func;
  (void)data;
  fprintf(stderr, "modes_example: %s (%s)\n", message, csub_strerror(status));
}

int main(int argc, char **argv)
{
  if (argc < 3) {
    fprintf(stderr, "usage: %s MODEL.yaml OUTDIR [NAME=VALUE ...]\n", argv[0]);
    return 2;
  }
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx) != CSUB_OK) return 1;
  csub_context_set_error_handler(ctx, on_error, NULL);
  csub_context_set_verbosity(ctx, 0); /* no progress lines */

  csub_model *model = NULL;
  int rc = csub_model_load(ctx, argv[1], argc - 3, (const char *const *)argv + 3, &model);
  if (rc == CSUB_OK) rc = csub_study_check(ctx, model, stdout); /* sizes, as `corosub check` */
  if (rc == CSUB_OK) rc = csub_mkdir_p(ctx, argv[2]);
  if (rc == CSUB_OK) rc = csub_study_modes(ctx, model, argv[2]); /* modes.csv, VTU, JSON */
  if (rc == CSUB_OK) {
    /* the study's table: mode, frequency_hz, classification */
    char path[4096], line[512];
    snprintf(path, sizeof path, "%s/modes.csv", argv[2]);
    FILE *f = fopen(path, "r");
    for (int k = 0; f && fgets(line, sizeof line, f); k++)
      if (k > 0 && k <= 3) printf("mode %d: %s", k, line);
    if (f) fclose(f);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return rc == CSUB_OK ? 0 : (rc == CSUB_EINPUT ? 2 : 1);
}
