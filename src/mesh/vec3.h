/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small 3-vector helpers for the mesh room (static inline, private). */
#ifndef CSUB_MESH_VEC3_H
#define CSUB_MESH_VEC3_H
#include <math.h>

#include "corosub/core.h"

static inline void csub_v3_sub(const csub_real *a, const csub_real *b, csub_real *out)
{
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
}
static inline void csub_v3_cross(const csub_real *a, const csub_real *b, csub_real *out)
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
static inline csub_real csub_v3_dot(const csub_real *a, const csub_real *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline csub_real csub_v3_norm(const csub_real *a) { return sqrt(csub_v3_dot(a, a)); }
#endif
