/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Point structure of the fe unknowns: cross-product and rigid fields (point_fields.h). */
#include "dyn/point_fields.h"

#include <stdlib.h>
#include <string.h>

void csub_point_fields_free(csub_point_fields *f)
{
  free(f->dkind);
  free(f->tr3);
  free(f->Xr);
  f->dkind = NULL;
  f->tr3 = NULL;
  f->Xr = NULL;
}

int csub_point_fields_init(csub_fe_model *fe, const csub_real origin[3], csub_point_fields *f)
{
  csub_index N = f->N = csub_fe_n_unknowns(fe);
  f->dkind = malloc((size_t)N);
  f->tr3 = malloc(3 * (size_t)N * sizeof *f->tr3);
  f->Xr = calloc((size_t)N, sizeof *f->Xr);
  if (!f->dkind || !f->tr3 || !f->Xr) return CSUB_ENOMEM;
  memset(f->dkind, -1, (size_t)N);
  for (csub_index i = 0; i < 3 * N; i++) f->tr3[i] = -1;
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++) {
    csub_index idx[6];
    csub_real X[3];
    csub_fe_point_coords(fe, p, X);
    for (int d = 0; d < 6; d++) {
      idx[d] = csub_fe_dof_index(fe, p, d);
      if (idx[d] >= 0) f->dkind[idx[d]] = (signed char)d;
    }
    for (int d = 0; d < 6; d++) {
      if (idx[d] < 0) continue;
      if (d < 3) f->Xr[idx[d]] = X[d] - origin[d];
      int t0 = d < 3 ? 0 : 3; /* the translation or the rotation triplet */
      for (int c = 0; c < 3; c++) f->tr3[3 * idx[d] + c] = idx[t0 + c];
    }
  }
  return CSUB_OK;
}

void csub_point_fields_cross(const csub_point_fields *f, const csub_real b[3], const csub_real *x,
                             csub_real *out)
{
  for (csub_index i = 0; i < f->N; i++) {
    int k = f->dkind[i];
    if (k < 0) {
      out[i] = 0;
      continue;
    }
    const csub_index *t = f->tr3 + 3 * i;
    csub_real xp[3];
    for (int c = 0; c < 3; c++) xp[c] = t[c] >= 0 ? x[t[c]] : 0;
    int a = (k + 1) % 3, bb = (k + 2) % 3; /* component k mod 3 of b × triplet */
    out[i] = b[a] * xp[bb] - b[bb] * xp[a];
  }
}

void csub_point_fields_rigid(const csub_point_fields *f, int k, csub_real *g)
{
  for (csub_index i = 0; i < f->N; i++) {
    int d = f->dkind[i];
    g[i] = 0;
    if (d < 0) continue;
    if (d >= 3) {
      g[i] = (k >= 3 && d == k) ? 1 : 0;
      continue;
    }
    if (k < 3) {
      g[i] = d == k ? 1 : 0;
      continue;
    }
    const csub_index *t = f->tr3 + 3 * i;
    csub_real X[3], e[3] = {0, 0, 0};
    for (int c = 0; c < 3; c++) X[c] = t[c] >= 0 ? f->Xr[t[c]] : 0;
    e[k - 3] = 1;
    int a = (d + 1) % 3, b = (d + 2) % 3;
    g[i] = e[a] * X[b] - e[b] * X[a];
  }
}
