/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Classification of tube mode shapes by the circumferential Fourier content of the axial,
 * radial and tangential displacements, station by station along the x axis. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fe/model.h"

enum { NMAX = 8 };

typedef struct node_x {
  csub_real x;
  csub_index i;
} node_x;

static int cmp_x(const void *a, const void *b)
{
  csub_real p = ((const node_x *)a)->x, q = ((const node_x *)b)->x;
  return (p > q) - (p < q);
}

int csub_fe_mode_classify(const csub_fe_model *m, const csub_real *shape, csub_fe_mode_class *out)
{
  if (!m || !shape || !out || !m->finalized) return CSUB_EINVAL;
  const csub_index nn = m->n_nodes;
  node_x *ord = malloc((size_t)nn * sizeof *ord);
  if (!ord) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: classify");
  csub_real xmin = INFINITY, xmax = -INFINITY, rmax = 0;
  for (csub_index i = 0; i < nn; i++) {
    ord[i].x = m->X[3 * i];
    ord[i].i = i;
    xmin = fmin(xmin, ord[i].x);
    xmax = fmax(xmax, ord[i].x);
    rmax = fmax(rmax, hypot(m->X[3 * i + 1], m->X[3 * i + 2]));
  }
  /* a node on the x axis (also every node, as on a beam along x: rmax = 0) */
  for (csub_index i = 0; i < nn; i++)
    if (hypot(m->X[3 * i + 1], m->X[3 * i + 2]) <= 1e-6 * rmax) {
      free(ord); /* not a tube: the classes do not apply; nothing to report (fe.h) */
      return CSUB_EUNAVAIL;
    }
  qsort(ord, (size_t)nn, sizeof *ord, cmp_x);
  const csub_real tol = 1e-9 * (xmax - xmin + rmax);
  /* E[component][n][cos/sin]: squared amplitude summed over stations */
  csub_real E[3][NMAX + 1][2], total = 0;
  memset(E, 0, sizeof E);
  for (csub_index i = 0; i < nn; i++)
    for (int k = 0; k < 3; k++) {
      csub_real u = csub_fe_point_value(m, shape, i, k);
      total += u * u; /* = Σ ux² + w² + v²: the reference for the shares */
    }
  for (csub_index s0 = 0; s0 < nn;) {
    csub_index s1 = s0;
    while (s1 < nn && ord[s1].x - ord[s0].x <= tol) s1++;
    int nmax = (int)((s1 - s0) / 2);
    if (nmax > NMAX) nmax = NMAX;
    for (int n = 0; n <= nmax; n++)
      for (int cs = 0; cs < 2; cs++) {
        if (n == 0 && cs == 1) continue;
        csub_real proj[3] = {0, 0, 0}, norm = 0;
        for (csub_index q = s0; q < s1; q++) {
          csub_index i = ord[q].i;
          csub_real a = atan2(m->X[3 * i + 2], m->X[3 * i + 1]);
          csub_real phi = cs ? sin(n * a) : cos(n * a);
          csub_real ux = csub_fe_point_value(m, shape, i, 0);
          csub_real uy = csub_fe_point_value(m, shape, i, 1);
          csub_real uz = csub_fe_point_value(m, shape, i, 2);
          csub_real w = uy * cos(a) + uz * sin(a), v = -uy * sin(a) + uz * cos(a);
          proj[0] += ux * phi;
          proj[1] += w * phi;
          proj[2] += v * phi;
          norm += phi * phi;
        }
        if (norm > 1e-12)
          for (int c = 0; c < 3; c++) E[c][n][cs] += proj[c] * proj[c] / norm;
      }
    s0 = s1;
  }
  free(ord);
  if (!(total > 0)) total = 1;
  /* candidate classes */
  csub_real best = -1;
  csub_fe_mode_kind kind = CSUB_FE_MODE_SECTION;
  int wave = 0;
  const csub_real cls[4] = {E[0][1][0] + E[1][1][0] +
                                E[2][1][1], /* bending x–y: ux ∝ y, w ∝ cos a, v ∝ sin a */
                            E[0][1][1] + E[1][1][1] + E[2][1][0], /* bending x–z */
                            E[2][0][0],                           /* torsion: uniform tangential */
                            E[0][0][0]};                          /* axial: uniform axial */
  for (int k = 0; k < 4; k++)
    if (cls[k] > best) {
      best = cls[k];
      kind = (csub_fe_mode_kind)k;
      wave = k < 2 ? 1 : 0;
    }
  for (int n = 0; n <= NMAX; n++) {
    csub_real en = n == 0 ? E[1][0][0] : 0; /* n = 0 breathing is radial only */
    if (n >= 2)
      for (int c = 0; c < 3; c++) en += E[c][n][0] + E[c][n][1];
    if (en > best) {
      best = en;
      kind = CSUB_FE_MODE_SECTION;
      wave = n;
    }
  }
  out->kind = kind;
  out->wave_number = wave;
  out->share = best / total;
  static const char *const names[4] = {"bending_xy", "bending_xz", "torsion", "axial"};
  if (kind != CSUB_FE_MODE_SECTION)
    snprintf(out->label, sizeof out->label, "%s", names[kind]);
  else if (wave == 0)
    snprintf(out->label, sizeof out->label, "section_n0_breathing");
  else if (wave == 2)
    snprintf(out->label, sizeof out->label, "section_n2_ovalization");
  else
    snprintf(out->label, sizeof out->label, "section_n%d", wave);
  return CSUB_OK;
}
