/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the structured generators: a table indexed by kind. */
#ifndef CSUB_MESH_GENERATOR_H
#define CSUB_MESH_GENERATOR_H
#include "mesh/mesh_impl.h"

/** One generator: validates its fields of the spec and builds the mesh. */
typedef struct csub_mesh_generator {
  csub_mesh_kind kind;
  const char *name;
  int (*generate)(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);
} csub_mesh_generator;

int csub_mesh_generate_tube(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);
int csub_mesh_generate_rectangle(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);
int csub_mesh_generate_panel(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);
int csub_mesh_generate_hemisphere(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);
int csub_mesh_generate_line(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);

/* Spec validation with messages "mesh <kind>: <field> = <value> (expected ...)". */
int csub_mesh_spec_positive(csub_context *ctx, const char *kind, const char *field,
                            csub_real value);
int csub_mesh_spec_count(csub_context *ctx, const char *kind, const char *field, int value,
                         int minimum);
/** Grading: 0 means 1; otherwise finite and > 0. Writes the value to use. */
int csub_mesh_spec_grading(csub_context *ctx, const char *kind, csub_real value,
                           csub_real *grading);
#endif
