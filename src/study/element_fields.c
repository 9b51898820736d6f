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
 * Point fields: von Mises at the top and bottom averaged over the elements at each node
 * (invariants, so averaging over elements with different axes means something).
 * Beams: the element's own outputs (N, torque, bending moments at both ends). */
enum { SH_OUT = 6 };
static const char *const shell_cells[] = {"N_N_per_m",        "M_N",
                                          "sigma_top_Pa",     "sigma_mid_Pa",
                                          "sigma_bottom_Pa",  "von_mises_top_Pa",
                                          "von_mises_mid_Pa", "von_mises_bottom_Pa",
                                          "axis_e1",          "axis_e2",
                                          "axis_e3"};
static const int shell_ncomp[] = {3, 3, 3, 3, 3, 1, 1, 1, 3, 3, 3};
enum { SH_FIELDS = 11, SH_VALUES = 30 };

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
  c->data = calloc((size_t)ne * (per + (size_t)nout) + (size_t)nn * 3, sizeof *c->data);
  if (c->data == NULL) return CSUB_ENOMEM;
  csub_real *raw = c->data + (size_t)ne * per, *pt = raw + (size_t)ne * nout, *cnt = pt + 2 * nn;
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
    /* nodal averages of the top and bottom von Mises values */
    const csub_index *en = conn + 4 * e;
    for (int a = 0; a < 4; a++) {
      pt[en[a]] += c->data[off[5] + e];
      pt[nn + en[a]] += c->data[off[7] + e];
      cnt[en[a]] += 1;
    }
  }
  if (rc) {
    csub_study_cells_free(c);
    return CSUB_ERROR(ctx, rc, "element axes failed");
  }
  for (csub_index i = 0; i < nn; i++)
    if (cnt[i] > 0) {
      pt[i] /= cnt[i];
      pt[nn + i] /= cnt[i];
    }
  for (int k = 0; k < SH_FIELDS; k++)
    c->cell[c->n_cell++] = (csub_vtu_field){shell_cells[k], shell_ncomp[k], c->data + off[k]};
  c->point[c->n_point++] = (csub_vtu_field){"von_mises_top_Pa", 1, pt};
  c->point[c->n_point++] = (csub_vtu_field){"von_mises_bottom_Pa", 1, pt + nn};
  return CSUB_OK;
}
