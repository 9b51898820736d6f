/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Dispatch of csub_mesh_generate over the generator table; spec validation helpers. */
#include <ctype.h>
#include <math.h>
#include <string.h>

#include "mesh/generator.h"
#include "mesh/placement.h"

/* A mesh file, read by the reader its extension names (case-insensitive). */
static int generate_file(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  if (spec->path[0] == '\0')
    return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh file: empty path (expected a .msh or .inp file)");
  const char *dot = strrchr(spec->path, '.');
  char ext[8] = "";
  if (dot && strlen(dot) < sizeof ext)
    for (size_t i = 0; i <= strlen(dot); i++) ext[i] = (char)tolower((unsigned char)dot[i]);
  if (strcmp(ext, ".inp") == 0) return csub_mesh_read_inp(ctx, spec->path, out);
  if (strcmp(ext, ".msh") == 0) return csub_mesh_read_gmsh(ctx, spec->path, out);
  return CSUB_ERROR(ctx, CSUB_EINPUT,
                    "%s: unknown mesh file extension (expected .msh for Gmsh 4.1 or .inp for an "
                    "Abaqus/CalculiX deck)",
                    spec->path);
}

static const csub_mesh_generator generators[] = {
    {CSUB_MESH_TUBE, "tube", csub_mesh_generate_tube},
    {CSUB_MESH_PLATE, "plate", csub_mesh_generate_rectangle},
    {CSUB_MESH_STRIP, "strip", csub_mesh_generate_rectangle},
    {CSUB_MESH_PANEL, "panel", csub_mesh_generate_panel},
    {CSUB_MESH_HEMISPHERE, "hemisphere", csub_mesh_generate_hemisphere},
    {CSUB_MESH_LINE, "line", csub_mesh_generate_line},
    {CSUB_MESH_GMSH, "gmsh", generate_file},
};
enum { N_GENERATORS = sizeof generators / sizeof generators[0] };

static const csub_mesh_generator *find(csub_mesh_kind kind)
{
  for (int i = 0; i < N_GENERATORS; i++)
    if (generators[i].kind == kind) return &generators[i];
  return NULL;
}

const char *csub_mesh_kind_name(csub_mesh_kind kind)
{
  const csub_mesh_generator *g = find(kind);
  return g ? g->name : "unknown";
}

int csub_mesh_generate(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  if (out == NULL || spec == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: NULL spec or output pointer");
  *out = NULL;
  const csub_mesh_generator *g = find(spec->kind);
  if (g == NULL)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh: unknown kind %d (expected tube, plate, strip, "
                      "panel, hemisphere, line or gmsh)",
                      (int)spec->kind);
  int rc = g->generate(ctx, spec, out);
  if (rc == CSUB_OK && spec->placed) { /* before any caller sees the coordinates */
    rc = csub_mesh_place(ctx, *out, spec->place_origin, spec->place_rotation);
    if (rc) csub_mesh_free(out);
  }
  return rc;
}

int csub_mesh_spec_positive(csub_context *ctx, const char *kind, const char *field, csub_real value)
{
  if (isfinite(value) && value > 0) return CSUB_OK;
  return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh %s: %s = %g (expected a finite value > 0)", kind, field,
                    value);
}

int csub_mesh_spec_count(csub_context *ctx, const char *kind, const char *field, int value,
                         int minimum)
{
  if (value >= minimum) return CSUB_OK;
  return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh %s: %s = %d (expected an integer >= %d)", kind, field,
                    value, minimum);
}

int csub_mesh_spec_grading(csub_context *ctx, const char *kind, csub_real value, csub_real *grading)
{
  if (value == 0) value = 1;
  if (!(isfinite(value) && value > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh %s: grading = %g (expected tip/root element "
                      "length ratio > 0, 1 for uniform)",
                      kind, value);
  *grading = value;
  return CSUB_OK;
}

/* Geometric series h_k = h_0 q^k with h_{n-1}/h_0 = grading, summing to length. */
void csub_mesh_graded_positions(csub_real length, int n, csub_real grading, csub_real *x)
{
  csub_real q = n > 1 ? pow(grading, 1.0 / (n - 1)) : 1.0;
  x[0] = 0;
  if (fabs(q - 1) < 1e-12) {
    for (int k = 1; k < n; k++) x[k] = length * k / n;
  } else {
    csub_real qn = pow(q, n);
    for (int k = 1; k < n; k++) x[k] = length * (pow(q, k) - 1) / (qn - 1);
  }
  x[n] = length;
}
