/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Catalogue of bad model files: each refused with the exact file:line:col and message words. */
#include <stdio.h>
#include <string.h>

#include "corosub/model.h"
#include "testlib.h"

typedef struct bad_case {
  const char *file;  /* under tests/io/bad/ */
  const char *where; /* expected "file:line:col" prefix (file relative to tests/io/bad/) */
  const char *field; /* expected field path ("" if none) */
  const char *words; /* expected substring of the message */
} bad_case;

/* Lines and columns were checked by hand against the files (1-based). */
static const bad_case cases[] = {
    /* YAML syntax, reformatted from libfyaml's diagnostics */
    {"syntax_flow.yaml", "syntax_flow.yaml:4:1", "parameters.a[1]",
     "YAML syntax error: flow sequence without a closing bracket"},
    {"syntax_indent.yaml", "syntax_indent.yaml:4:4", "materials.alu",
     "YAML syntax error: invalid indentation"},
    {"syntax_tab.yaml", "syntax_tab.yaml:2:1", "materials", "tab character"},
    {"top_not_map.yaml", "top_not_map.yaml:1:1", "",
     "expected a mapping of key: value at the top level"},
    /* unknown keys with suggestions */
    {"unknown_key.yaml", "unknown_key.yaml:10:5", "substructures.tube.thicknes",
     "unknown key 'thicknes' (did you mean 'thickness'?)"},
    {"unknown_top.yaml", "unknown_top.yaml:1:1", "materails", "did you mean 'materials'?"},
    {"enum_value.yaml", "enum_value.yaml:8:23", "substructures.tube.mesh.generator",
     "'tubee' (did you mean 'tube'?)"},
    {"mass_kind.yaml", "mass_kind.yaml:11:11", "substructures.tube.mass",
     "'lumpd' (did you mean 'lumped'?)"},
    /* wrong types */
    {"string_for_number.yaml", "string_for_number.yaml:2:16", "materials.alu.young",
     "expected a number, got the string 'seventy'"},
    {"quoted_number.yaml", "quoted_number.yaml:3:14", "materials.alu.young",
     "expected a number, got the string '70e9'"},
    {"list_of_3.yaml", "list_of_3.yaml:2:19", "nodes.hub.position",
     "expected a list of 3 numbers [x, y, z], got a list of 2"},
    {"integer_expected.yaml", "integer_expected.yaml:8:62", "substructures.tube.mesh.n_circ",
     "expected an integer, got 8.5"},
    /* missing fields */
    {"missing_field.yaml", "missing_field.yaml:2:3", "materials.alu",
     "missing required field 'density'"},
    /* non-physical values */
    {"thickness_zero.yaml", "thickness_zero.yaml:10:16", "substructures.tube.thickness",
     "must be > 0, got 0"},
    {"young_negative.yaml", "young_negative.yaml:2:16", "materials.alu.young",
     "must be > 0, got -1"},
    {"poisson_range.yaml", "poisson_range.yaml:2:31", "materials.alu.poisson",
     "must lie in (-1, 0.5), got 0.5"},
    {"density_negative.yaml", "density_negative.yaml:2:45", "materials.alu.density",
     "must be >= 0, got -2700"},
    {"count_zero.yaml", "count_zero.yaml:8:74", "substructures.tube.mesh.n_axial",
     "must be >= 1, got 0"},
    {"radius_negative.yaml", "radius_negative.yaml:8:37", "substructures.tube.mesh.radius",
     "must be > 0, got -0.05"},
    {"mass_negative.yaml", "mass_negative.yaml:7:24", "point_masses.m.mass",
     "must be >= 0, got -55"},
    {"rtol_range.yaml", "rtol_range.yaml:3:9", "solver.rtol", "must lie in (0, 1), got 1.5"},
    {"threads_range.yaml", "threads_range.yaml:3:12", "solver.threads",
     "must be an int in [1, 64], got 0"},
    {"factorization_name.yaml", "factorization_name.yaml:3:18", "solver.factorization",
     "'mumsp' (did you mean 'mumps'?)"},
    {"ovalization_word.yaml", "ovalization_word.yaml:2:16", "outputs.ovalization",
     "'of' (did you mean 'off'?)"},
    {"atol_velocity_negative.yaml", "atol_velocity_negative.yaml:2:18", "solver.atol_velocity",
     "must be >= 0 (0 = atol), got -1"},
    /* files */
    {"missing_mesh_file.yaml", "missing_mesh_file.yaml:10:13", "substructures.part.mesh.file",
     "cannot read the mesh file"},
    {"include_missing.yaml", "include_missing.yaml:2:5", "include[0]",
     "cannot read 'tests/io/bad/base/does-not-exist.yaml'"},
    {"include_cycle.yaml", "include_cycle_b.yaml:2:10", "include",
     "include cycle: tests/io/bad/include_cycle.yaml -> tests/io/bad/include_cycle_b.yaml -> "
     "tests/io/bad/include_cycle.yaml"},
    {"error_in_included.yaml", "parts/bad_material.yaml:4:14", "materials.alu.poisson",
     "must lie in (-1, 0.5), got 0.7"},
    {"table_csv_bad.yaml", "parts/bad_table.csv:4:4", "motions.m.file",
     "expected two numbers 'time, value'"},
    /* references to undefined names, duplicates */
    {"undefined_material.yaml", "undefined_material.yaml:9:15", "substructures.tube.material",
     "undefined material 'alu2' (did you mean 'alu'?)"},
    {"undefined_node.yaml", "undefined_node.yaml:12:31", "substructures.tube.interfaces.root.node",
     "undefined node 'hubb' (did you mean 'hub'?)"},
    {"undefined_motion.yaml", "undefined_motion.yaml:9:57", "joints.drive.motion",
     "undefined motion 'spn' (did you mean 'spin'?)"},
    {"unknown_set.yaml", "unknown_set.yaml:12:15", "substructures.tube.boundary[0].set",
     "unknown node set 'tips' of the tube mesh (did you mean 'tip'?)"},
    {"duplicate_name.yaml", "duplicate_name.yaml:4:3", "materials.alu",
     "duplicate key 'alu' (first defined at line 2"},
    /* parameters and expressions (columns inside the expression) */
    {"undefined_param.yaml", "undefined_param.yaml:4:20", "nodes.hub.position[0]",
     "undefined parameter 'radiu' (did you mean 'radius'?)"},
    {"undefined_param_expr.yaml", "undefined_param_expr.yaml:4:41", "nodes.hub.position[1]",
     "undefined parameter 'offset'"},
    {"malformed_expr.yaml", "malformed_expr.yaml:3:32", "parameters.area", "expected ')'"},
    {"expr_bad_char.yaml", "expr_bad_char.yaml:3:18", "parameters.circ", "unexpected ';'"},
    {"expr_unterminated.yaml", "expr_unterminated.yaml:3:9", "parameters.circ",
     "unterminated '${'"},
    {"param_later.yaml", "param_later.yaml:2:16", "parameters.area",
     "parameter 'radius' is defined later"},
    {"string_param_in_expr.yaml", "string_param_in_expr.yaml:3:12", "parameters.n",
     "parameter 'symmetry' is a string"},
    {"dollar_in_text.yaml", "dollar_in_text.yaml:2:22", "outputs.directory", "'$' inside a text"},
    {"division_by_zero.yaml", "division_by_zero.yaml:3:10", "parameters.b", "division by zero"},
    /* reduction keys (docs/model-format.md, `reduction`) */
    {"reduction_stress.yaml", "reduction_stress.yaml:14:43", "substructures.tube.reduction.stress",
     "'tide' (did you mean 'tied'?)"},
    {"reduction_critical_range.yaml", "reduction_critical_range.yaml:14:51",
     "substructures.tube.reduction.critical_modes", "must lie in 0..8, got 9"},
    {"reduction_critical_no_static.yaml", "reduction_critical_no_static.yaml:14:70",
     "substructures.tube.reduction.critical_modes", "critical modes are taken at the states C"},
    {"reduction_static_count.yaml", "reduction_static_count.yaml:14:68",
     "substructures.tube.reduction.static_modes",
     "expected 0, 2 (+C, -C) or 4 (+C, -C, +D, -D), got 3"},
    {"reduction_critical_full.yaml", "reduction_critical_full.yaml:14:27",
     "substructures.tube.reduction.strategy", "mode counts given with strategy 'full'"},
    /* placement of a substructure's mesh (docs/model-format.md, `placement`) */
    {"placement_zero_axis.yaml", "placement_zero_axis.yaml:8:53",
     "substructures.arm.placement.rotation.axis", "zero vector (expected a non-zero direction)"},
    {"placement_not_number.yaml", "placement_not_number.yaml:9:19",
     "substructures.arm.placement.origin[1]", "expected a number, got the string 'zero'"},
    {"placement_unknown_key.yaml", "placement_unknown_key.yaml:10:35",
     "substructures.arm.placement.rotation.angel", "unknown key 'angel' (did you mean 'angle'?)"},
    {"placement_symmetry.yaml", "placement_symmetry.yaml:8:16", "substructures.tube.placement",
     "moves the symmetry plane of set 'symmetry' (normal z)"},
};

static int n_handler_calls = 0;
static void handler(int status, const char *file, int line, const char *func, const char *message,
                    void *user)
{
  (void)status, (void)file, (void)line, (void)func, (void)message, (void)user;
  n_handler_calls++;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_error_handler(ctx, handler, NULL);
  int n = (int)(sizeof cases / sizeof cases[0]);
  CHECK(n >= 25);
  for (int i = 0; i < n; i++) {
    char path[256], want[512];
    snprintf(path, sizeof path, "tests/io/bad/%s", cases[i].file);
    if (cases[i].field[0])
      snprintf(want, sizeof want, "tests/io/bad/%s: %s: ", cases[i].where, cases[i].field);
    else
      snprintf(want, sizeof want, "tests/io/bad/%s: ", cases[i].where);
    csub_model *m = (csub_model *)&n; /* must be cleared on failure */
    csub_context_clear_error(ctx);
    int calls = n_handler_calls;
    int st = csub_model_load(ctx, path, 0, NULL, &m);
    const char *msg = csub_context_last_error(ctx);
    int ok = st == CSUB_EINPUT && m == NULL && csub_context_last_status(ctx) == CSUB_EINPUT &&
             strncmp(msg, want, strlen(want)) == 0 && strstr(msg, cases[i].words) != NULL &&
             n_handler_calls == calls + 1;
    if (!ok)
      fprintf(stderr, "%s: status %d\n  got:      %s\n  expected: %s... %s\n", cases[i].file, st,
              msg, want, cases[i].words);
    CHECK(ok);
    if (m != NULL && m != (csub_model *)&n) csub_model_free(&m);
  }
  /* bad overrides on a good file */
  struct {
    const char *set;
    const char *want;
  } over[] = {
      {"n_circx=48",
       "--set:1:1: parameters: unknown parameter 'n_circx' in --set (did you mean 'n_circ'?)"},
      {"n_circ", "--set:1:1: parameters: malformed override 'n_circ' (expected name=value)"},
      {"n_circ=${2*q}", "--set:1:12: parameters.n_circ: undefined parameter 'q'"},
      {"n_circ=0", "substructures.tube.mesh.n_circ: must be >= 1, got 0"},
      {"symmetry=quarter",
       "substructures.tube.mesh.symmetry: unknown value, got the string 'quarter'"},
  };
  for (size_t i = 0; i < sizeof over / sizeof over[0]; i++) {
    csub_model *m = NULL;
    const char *sets[1] = {over[i].set};
    int st = csub_model_load(ctx, "models/tube.yaml", 1, sets, &m);
    const char *msg = csub_context_last_error(ctx);
    int ok = st == CSUB_EINPUT && m == NULL && strstr(msg, over[i].want) != NULL;
    if (!ok) fprintf(stderr, "--set %s: got '%s', expected '%s'\n", over[i].set, msg, over[i].want);
    CHECK(ok);
  }
  /* the value of a refused --set is located on the command line, the error in the file */
  {
    csub_model *m = NULL;
    const char *sets[] = {"tip_mass=1", "thickness=-1e-3"};
    CHECK(csub_model_load(ctx, "models/tube.yaml", 2, sets, &m) == CSUB_EINPUT);
    const char *msg = csub_context_last_error(ctx);
    CHECK(strncmp(msg, "models/tube.yaml:", 17) == 0);
    CHECK(strstr(msg, ": substructures.tube.thickness: must be > 0, got -0.001") != NULL);
    CHECK(strstr(msg, "(value of parameter 'thickness' set at --set:2:11)") != NULL);
  }
  /* unreadable top-level file */
  {
    csub_model *m = NULL;
    CHECK(csub_model_load(ctx, "tests/io/bad/no-such-model.yaml", 0, NULL, &m) == CSUB_EINPUT);
    CHECK(m == NULL);
    CHECK(strstr(csub_context_last_error(ctx), "no-such-model.yaml: cannot read the model file") !=
          NULL);
    CHECK(csub_model_load(ctx, NULL, 0, NULL, &m) == CSUB_EINVAL);
    CHECK(csub_model_load(ctx, "models/tube.yaml", 0, NULL, NULL) == CSUB_EINVAL);
  }
  csub_context_free(&ctx);
  return csub_test_summary("test_io_bad");
}
