/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ovalization of a tube's cross-sections (Brazier flattening) for the path study. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/core.h"
#include "study/ovalization.h"

void csub_ovalization_free(csub_ovalization *ov)
{
  free(ov->a);
  free(ov->b);
  free(ov->x);
  memset(ov, 0, sizeof *ov);
}

int csub_ovalization_setup(const csub_model *model, const csub_model_substructure *sub,
                           const csub_mesh *mesh, int comp, csub_ovalization *ov)
{
  csub_ovalization_free(ov);
  if (model->outputs.ovalization == CSUB_OVALIZATION_OFF || sub->mesh.kind != CSUB_MESH_TUBE ||
      comp < 1 || comp > 2)
    return CSUB_OK;
  const csub_index nn = csub_mesh_n_nodes(mesh);
  const csub_real *X = csub_mesh_coordinates(mesh), R = sub->mesh.radius;
  const int other = 3 - comp;
  ov->a = malloc((size_t)nn * sizeof *ov->a);
  ov->b = malloc((size_t)nn * sizeof *ov->b);
  ov->x = malloc((size_t)nn * sizeof *ov->x);
  if (!ov->a || !ov->b || !ov->x) {
    csub_ovalization_free(ov);
    return CSUB_ENOMEM;
  }
  csub_index na = 0, nb = 0;
  for (csub_index i = 0; i < nn; i++) {
    if (fabs(X[3 * i + other]) > 1e-9 * R) continue;
    if (X[3 * i + comp] > 0)
      ov->a[na++] = i;
    else
      ov->b[nb++] = i;
  }
  int paired = na == nb;
  for (csub_index j = 0; paired && j < na; j++) {
    paired = fabs(X[3 * ov->a[j]] - X[3 * ov->b[j]]) <= 1e-9 * (1 + fabs(X[3 * ov->a[j]]));
    ov->x[j] = X[3 * ov->a[j]];
  }
  if (!paired) {
    csub_ovalization_free(ov);
    return CSUB_OK;
  }
  ov->n_rings = na;
  ov->radius = R;
  ov->comp = comp;
  return CSUB_OK;
}

void csub_ovalization_measure(const csub_ovalization *ov, const csub_real *X, const csub_real *u6,
                              csub_real *value, csub_real *x)
{
  *value = *x = NAN;
  const int c = ov->comp;
  csub_real best = 0;
  csub_index jbest = -1;
  for (csub_index j = 0; j < ov->n_rings; j++) {
    csub_index a = ov->a[j], b = ov->b[j];
    csub_real d = (X[3 * a + c] + u6[6 * a + c]) - (X[3 * b + c] + u6[6 * b + c]);
    csub_real o = (fabs(d) - 2 * ov->radius) / (2 * ov->radius);
    if (jbest < 0 || fabs(o) > fabs(best)) {
      best = o;
      jbest = j;
    }
  }
  if (jbest >= 0) {
    *value = best;
    *x = ov->x[jbest];
  }
}
