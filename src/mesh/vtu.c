/* SPDX-License-Identifier: GPL-3.0-or-later */
/* VTU (ParaView XML UnstructuredGrid, ASCII) output of a mesh with point and cell fields. */
#include <math.h>
#include <stdio.h>

#include "corosub/output.h"
#include "mesh/mesh_impl.h"
#include "mesh/xml.h"

/* 9 significant digits: enough to plot, a third of the size of round-trip output. */
#define VTU_REAL_FMT "%.9g"

enum { VTK_LINE = 3, VTK_QUAD = 9 };

static int check_field(csub_context *ctx, const char *where, const csub_vtu_field *f,
                       csub_index count)
{
  if (f->name == NULL || f->data == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: %s field with NULL name or data", where);
  if (f->n_components < 1 || f->n_components > 9)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: %s field '%s' has %d components (expected 1..9)",
                      where, f->name, f->n_components);
  for (csub_index i = 0; i < count * f->n_components; i++)
    if (!isfinite(f->data[i]))
      return CSUB_ERROR(ctx, CSUB_EINPUT, "vtu: %s field '%s' is not finite at %s %lld", where,
                        f->name, where, (long long)(i / f->n_components));
  return CSUB_OK;
}

static void write_array(FILE *out, const char *name, int ncomp, const csub_real *data,
                        csub_index count)
{
  fputs("        <DataArray type=\"Float64\" Name=\"", out);
  csub_xml_escape(out, name);
  fprintf(out, "\" NumberOfComponents=\"%d\" format=\"ascii\">\n", ncomp);
  for (csub_index i = 0; i < count; i++) {
    fputs("          ", out);
    for (int k = 0; k < ncomp; k++)
      fprintf(out, k ? " " VTU_REAL_FMT : VTU_REAL_FMT, data[i * ncomp + k]);
    fputc('\n', out);
  }
  fputs("        </DataArray>\n", out);
}

int csub_vtu_write(csub_context *ctx, const char *path, const csub_mesh *mesh,
                   const csub_real *displacement, int n_point_fields,
                   const csub_vtu_field *point_fields, int n_cell_fields,
                   const csub_vtu_field *cell_fields)
{
  return csub_vtu_write_ex(ctx, path, mesh, displacement, n_point_fields, point_fields,
                           n_cell_fields, cell_fields, 0, NULL);
}

int csub_vtu_write_ex(csub_context *ctx, const char *path, const csub_mesh *mesh,
                      const csub_real *displacement, int n_point_fields,
                      const csub_vtu_field *point_fields, int n_cell_fields,
                      const csub_vtu_field *cell_fields, int n_values, const csub_vtu_value *values)
{
  if (path == NULL || mesh == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: NULL path or mesh");
  if (n_point_fields < 0 || n_cell_fields < 0 || (n_point_fields > 0 && point_fields == NULL) ||
      (n_cell_fields > 0 && cell_fields == NULL))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: bad field counts or NULL field arrays");
  int status;
  /* Validate everything before creating a file, so a refusal leaves nothing behind. */
  if (displacement) {
    csub_vtu_field u = {"displacement", 3, displacement};
    if ((status = check_field(ctx, "node", &u, mesh->n_nodes))) return status;
  }
  for (int i = 0; i < n_point_fields; i++)
    if ((status = check_field(ctx, "node", &point_fields[i], mesh->n_nodes))) return status;
  for (int i = 0; i < n_cell_fields; i++)
    if ((status = check_field(ctx, "cell", &cell_fields[i], mesh->n_elements))) return status;

  csub_atomic_file af;
  if (n_values < 0 || (n_values > 0 && values == NULL))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: bad field-data count or NULL values");
  for (int i = 0; i < n_values; i++) {
    if (values[i].name == NULL || values[i].name[0] == '\0')
      return CSUB_ERROR(ctx, CSUB_EINVAL, "vtu: field-data value %d has no name", i);
    if (!isfinite(values[i].value))
      return CSUB_ERROR(ctx, CSUB_EINPUT, "vtu: field-data value '%s' is not finite",
                        values[i].name);
  }

  if ((status = csub_atomic_file_open(ctx, path, &af))) return status;
  FILE *out = af.f;
  fputs("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n",
        out);
  if (n_values > 0) {
    fputs("    <FieldData>\n", out);
    for (int i = 0; i < n_values; i++) {
      fputs("      <DataArray type=\"Float64\" Name=\"", out);
      csub_xml_escape(out, values[i].name);
      fprintf(out,
              "\" NumberOfTuples=\"1\" format=\"ascii\">\n        " VTU_REAL_FMT
              "\n      </DataArray>\n",
              values[i].value);
    }
    fputs("    </FieldData>\n", out);
  }
  fprintf(out, "    <Piece NumberOfPoints=\"%lld\" NumberOfCells=\"%lld\">\n",
          (long long)mesh->n_nodes, (long long)mesh->n_elements);
  if (displacement || n_point_fields > 0) {
    fputs("      <PointData>\n", out);
    if (displacement) write_array(out, "displacement", 3, displacement, mesh->n_nodes);
    for (int i = 0; i < n_point_fields; i++)
      write_array(out, point_fields[i].name, point_fields[i].n_components, point_fields[i].data,
                  mesh->n_nodes);
    fputs("      </PointData>\n", out);
  }
  if (n_cell_fields > 0) {
    fputs("      <CellData>\n", out);
    for (int i = 0; i < n_cell_fields; i++)
      write_array(out, cell_fields[i].name, cell_fields[i].n_components, cell_fields[i].data,
                  mesh->n_elements);
    fputs("      </CellData>\n", out);
  }
  /* Points at the undeformed position: ParaView's Warp By Vector on "displacement" gives
   * the deformed shape (points at x + u would have it apply u twice). */
  fputs("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n",
        out);
  for (csub_index v = 0; v < mesh->n_nodes; v++) {
    const csub_real *x = mesh->xyz + 3 * v;
    fprintf(out, "          " VTU_REAL_FMT " " VTU_REAL_FMT " " VTU_REAL_FMT "\n", x[0], x[1],
            x[2]);
  }
  fputs("        </DataArray>\n      </Points>\n      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n",
        out);
  const int npe = mesh->npe;
  for (csub_index e = 0; e < mesh->n_elements; e++) {
    fputs("          ", out);
    for (int k = 0; k < npe; k++)
      fprintf(out, k ? " %lld" : "%lld", (long long)mesh->conn[e * npe + k]);
    fputc('\n', out);
  }
  fputs("        </DataArray>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n",
        out);
  for (csub_index e = 0; e < mesh->n_elements; e++)
    fprintf(out, "          %lld\n", (long long)((e + 1) * npe));
  fputs("        </DataArray>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n",
        out);
  for (csub_index e = 0; e < mesh->n_elements; e++)
    fprintf(out, "          %d\n", npe == 4 ? VTK_QUAD : VTK_LINE);
  fputs("        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
        "</VTKFile>\n",
        out);
  return csub_atomic_file_commit(ctx, &af);
}
