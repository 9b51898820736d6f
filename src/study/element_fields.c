/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stress resultants and surface stresses of a state as VTU cell and point fields. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/study_impl.h"

/* Shells (the element's centroid output, csub_fe_element_output, in its axes e1, e2):
 * N11 N22 N12 [N/m], M11 M22 M12 [N m/m]; the stresses at the top (+t/2 along e3),
 * middle and bottom surfaces of the plane-stress Kirchhoff section,
 * sigma(z) = N/t + 12 M z / t^3, and their von Mises values; the axes themselves.
 * Point fields: the five tensors turned to the mesh's x, y, z axes,
 * T = T11 e1 e1 + T22 e2 e2 + T12 (e1 e2 + e2 e1), and averaged over the elements at
 * each node (averaging the element-axis components would mix different axes), as
 * VTK's symmetric tensors (XX YY ZZ XY YZ XZ); von Mises at the top and bottom averaged
 * the same way (invariants).
 * Beams: the element's own outputs (N, torque, bending moments at both ends, shear
 * forces). */
enum { SH_OUT = 6 };
static const char *const shell_cells[] = {"N_N_per_m",        "M_N",
                                          "sigma_top_Pa",     "sigma_mid_Pa",
                                          "sigma_bottom_Pa",  "von_mises_top_Pa",
                                          "von_mises_mid_Pa", "von_mises_bottom_Pa",
                                          "axis_e1",          "axis_e2",
                                          "axis_e3"};
static const int shell_ncomp[] = {3, 3, 3, 3, 3, 1, 1, 1, 3, 3, 3};
enum { SH_FIELDS = 11, SH_VALUES = 30 };
/* point fields: the five tensors of 6 components, then von Mises top and bottom */
static const char *const shell_points[] = {"N_xyz_N_per_m", "M_xyz_N", "sigma_top_xyz_Pa",
                                           "sigma_mid_xyz_Pa", "sigma_bottom_xyz_Pa"};
enum { PT_TENSORS = 5, PT_VALUES = 6 * PT_TENSORS + 2 };

/* T11 T22 T12 in axes e1, e2 (rows of ax) -> XX YY ZZ XY YZ XZ, added into out */
static void add_global(const csub_real T[3], const csub_real ax[9], csub_real *out)
{
  static const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
  const csub_real *a = ax, *b = ax + 3;
  for (int k = 0; k < 6; k++) {
    int i = ij[k][0], j = ij[k][1];
    out[k] += T[0] * a[i] * a[j] + T[1] * b[i] * b[j] + T[2] * (a[i] * b[j] + b[i] * a[j]);
  }
}

static csub_real von_mises(const csub_real s[3])
{
  return sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * s[2] * s[2]);
}

void csub_study_cells_free(csub_study_cells *c)
{
  if (c == NULL) return;
  free(c->data);
  memset(c, 0, sizeof *c);
}

int csub_study_cells_fill(csub_context *ctx, const csub_study_fe *s, const csub_real *z,
                          csub_study_cells *c)
{
  memset(c, 0, sizeof *c);
  int nout = csub_fe_n_outputs(s->fe);
  if (nout <= 0) return CSUB_OK; /* a family without outputs: no fields */
  csub_index ne = csub_mesh_n_elements(s->mesh), nn = csub_mesh_n_nodes(s->mesh);
  int shell = nout == SH_OUT && csub_fe_element_axes(s->fe, 0, (csub_real[9]){0}) == CSUB_OK;
  size_t per = shell ? SH_VALUES : (size_t)nout;
  size_t npt = shell ? 2 * PT_VALUES + 1 : 0; /* per node: sums, averages, count */
  c->data = calloc((size_t)ne * (per + (size_t)nout) + (size_t)nn * npt, sizeof *c->data);
  if (c->data == NULL) return CSUB_ENOMEM;
  /* pt: the sums, node-major (PT_VALUES per node); avg: the averages, field-major as
   * the VTU fields need them; cnt: elements per node */
  csub_real *raw = c->data + (size_t)ne * per, *pt = raw + (size_t)ne * nout,
            *avg = pt + (size_t)nn * PT_VALUES, *cnt = avg + (size_t)nn * PT_VALUES;
  int rc = csub_fe_element_output(s->fe, z, raw);
  if (rc) {
    csub_study_cells_free(c);
    return rc;
  }
  if (!shell) { /* one scalar field per output, in the family's own naming */
    for (int k = 0; k < nout && k < CSUB_STUDY_CELLS_MAX; k++) {
      for (csub_index e = 0; e < ne; e++) c->data[(size_t)k * ne + e] = raw[(size_t)e * nout + k];
      c->cell[c->n_cell++] =
          (csub_vtu_field){csub_fe_output_name(s->fe, k), 1, c->data + (size_t)k * ne};
    }
    return CSUB_OK;
  }
  const csub_real t = s->model->substructures[s->substructure].thickness;
  const csub_index *conn = csub_mesh_connectivity(s->mesh); /* 4 nodes per shell */
  /* field k occupies ne * ncomp[k] values from its offset */
  size_t off[SH_FIELDS];
  for (int k = 0, o = 0; k < SH_FIELDS; o += (int)ne * shell_ncomp[k], k++) off[k] = (size_t)o;
  for (csub_index e = 0; e < ne && rc == CSUB_OK; e++) {
    const csub_real *N = raw + (size_t)e * nout, *M = N + 3;
    csub_real sig[3][3], ax[9];
    for (int j = 0; j < 3; j++) {
      sig[0][j] = N[j] / t + 6 * M[j] / (t * t); /* top, z = +t/2 */
      sig[1][j] = N[j] / t;
      sig[2][j] = N[j] / t - 6 * M[j] / (t * t);
    }
    rc = csub_fe_element_axes(s->fe, e, ax);
    for (int j = 0; j < 3; j++) {
      c->data[off[0] + 3 * e + j] = N[j];
      c->data[off[1] + 3 * e + j] = M[j];
      for (int q = 0; q < 3; q++) c->data[off[2 + q] + 3 * e + j] = sig[q][j];
      for (int q = 0; q < 3; q++) c->data[off[8 + q] + 3 * e + j] = ax[3 * q + j];
    }
    for (int q = 0; q < 3; q++) c->data[off[5 + q] + e] = von_mises(sig[q]);
    /* nodal sums of the global tensors and of the top and bottom von Mises values */
    csub_real g[6 * PT_TENSORS] = {0};
    add_global(N, ax, g);
    add_global(M, ax, g + 6);
    for (int q = 0; q < 3; q++) add_global(sig[q], ax, g + 12 + 6 * q);
    const csub_index *en = conn + 4 * e;
    for (int a = 0; a < 4; a++) {
      csub_real *p = pt + (size_t)en[a] * PT_VALUES;
      for (int k = 0; k < 6 * PT_TENSORS; k++) p[k] += g[k];
      p[6 * PT_TENSORS] += c->data[off[5] + e];
      p[6 * PT_TENSORS + 1] += c->data[off[7] + e];
      cnt[en[a]] += 1;
    }
  }
  if (rc) {
    csub_study_cells_free(c);
    return CSUB_ERROR(ctx, rc, "element axes failed");
  }
  /* field f (6 components, or 1 for the two von Mises values) at avg + nn * 6 f */
  for (csub_index i = 0; i < nn; i++) {
    const csub_real *p = pt + (size_t)i * PT_VALUES, w = cnt[i] > 0 ? 1 / cnt[i] : 0;
    for (int f = 0; f < PT_TENSORS; f++)
      for (int k = 0; k < 6; k++) avg[(size_t)nn * 6 * f + 6 * (size_t)i + k] = p[6 * f + k] * w;
    for (int f = 0; f < 2; f++)
      avg[(size_t)nn * (6 * PT_TENSORS + f) + i] = p[6 * PT_TENSORS + f] * w;
  }
  for (int k = 0; k < SH_FIELDS; k++)
    c->cell[c->n_cell++] = (csub_vtu_field){shell_cells[k], shell_ncomp[k], c->data + off[k]};
  for (int f = 0; f < PT_TENSORS; f++)
    c->point[c->n_point++] = (csub_vtu_field){shell_points[f], 6, avg + (size_t)nn * 6 * f};
  c->point[c->n_point++] =
      (csub_vtu_field){"von_mises_top_Pa", 1, avg + (size_t)nn * 6 * PT_TENSORS};
  c->point[c->n_point++] =
      (csub_vtu_field){"von_mises_bottom_Pa", 1, avg + (size_t)nn * (6 * PT_TENSORS + 1)};
  return CSUB_OK;
}
