/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verbs that load a model and run a study: check, modes, buckle. */
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "corosub/mesh.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"

static int load_model(csub_context *ctx, const cli_args *args, csub_model **model)
{
  return csub_model_load(ctx, args->model_path, args->n_sets, args->sets, model);
}

/* The table a study wrote (DIR/<file>, CSV without quoted commas), on stdout as CalculiX
 * prints its .dat: a title, a header line, one row per mode. */
static void print_table(const char *dir, const char *file, const char *title)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  csub_csv *t = NULL;
  if (csub_csv_read(NULL, path, &t) != CSUB_OK) return;
  printf("\n     %s\n\n", title);
  for (int c = 0; c < csub_csv_n_cols(t); c++)
    printf(c == 0 ? "  %-14s" : " %16s", csub_csv_name(t, c));
  printf("\n\n");
  for (long r = 0; r < csub_csv_n_rows(t); r++) {
    for (int c = 0; c < csub_csv_row_cells(t, r); c++)
      printf(c == 0 ? "  %-14s" : " %16s", csub_csv_text(t, r, c));
    printf("\n");
  }
  printf("\n");
  csub_csv_free(&t);
}

/* check -v: the node sets of every substructure's mesh (Gmsh physical groups), with their
 * sizes, so a load or an interface can be pointed at the right one. */
static int list_node_sets(csub_context *ctx, const csub_model *model)
{
  for (int i = 0; i < model->n_substructures; i++) {
    csub_study_fe *s = NULL;
    int rc = csub_study_fe_build(ctx, model, i, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
    if (rc) return rc;
    const char *name = model->substructures[i].name;
    int ns = csub_mesh_n_node_sets(s->mesh);
    printf("check: %s.node_sets = %d\n", name, ns);
    if (ns == 0)
      printf("check: %s.note = the mesh has no node sets (a Gmsh file without physical "
             "groups): loads, interfaces and boundary conditions cannot name any\n",
             name);
    for (int k = 0; k < ns; k++) {
      csub_index n = 0;
      const csub_index *idx = NULL;
      const char *set = csub_mesh_node_set_name(s->mesh, k);
      csub_mesh_node_set(s->mesh, set, &n, &idx);
      printf("check: %s.node_set = '%s', nodes = %lld\n", name, set, (long long)n);
    }
    csub_study_fe_free(&s);
  }
  return CSUB_OK;
}

int cli_verb_check(csub_context *ctx, const cli_args *args)
{
  csub_model *model = NULL;
  int rc = load_model(ctx, args, &model);
  if (rc == CSUB_OK) rc = csub_study_check(ctx, model, stdout);
  if (rc == CSUB_OK && args->verbosity >= 2) rc = list_node_sets(ctx, model);
  if (rc == CSUB_OK) printf("check: valid = true\n");
  csub_model_free(&model);
  return cli_exit_code(rc);
}

static int run_study(csub_context *ctx, const cli_args *args,
                     int (*study)(csub_context *, const csub_model *, const char *))
{
  csub_model *model = NULL;
  char dir[4096];
  int rc = load_model(ctx, args, &model);
  if (rc == CSUB_OK) rc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_JOINTS_FIXED);
  if (rc == CSUB_OK) {
    cli_result_dir_name(args, model, dir, sizeof dir);
    rc = cli_result_dir_open(ctx, args, dir);
    if (rc == CSUB_OK) {
      rc = study(ctx, model, dir);
      cli_result_dir_close(ctx, dir);
      if (rc == CSUB_OK && study == csub_study_modes)
        print_table(dir, "modes.csv", "E I G E N V A L U E   O U T P U T   (natural frequencies)");
      if (rc == CSUB_OK && study == csub_study_buckle)
        print_table(dir, "buckling.csv",
                    "B U C K L I N G   F A C T O R   O U T P U T   (load "
                    "factors of the load case)");
      if (rc == CSUB_OK)
        fprintf(stderr, "%s: results = %s/\n", args->verb, dir);
      else
        fprintf(stderr, "%s: failed (%s); results written so far are in %s/\n", args->verb,
                csub_strerror(rc), dir);
    }
  }
  csub_model_free(&model);
  return cli_exit_code(rc);
}

int cli_verb_modes(csub_context *ctx, const cli_args *args)
{
  return run_study(ctx, args, csub_study_modes);
}
int cli_verb_buckle(csub_context *ctx, const cli_args *args)
{
  return run_study(ctx, args, csub_study_buckle);
}
