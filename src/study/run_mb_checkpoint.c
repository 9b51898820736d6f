/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A multibody run's checkpoint: its progress beside the multibody integration state. */
#include <string.h>

#include "study/run_mb_checkpoint.h"

/* The values ride in the rigid checkpoint's caller values (csub_rigid_checkpoint_write).
 * Version 2 (written): MARK, 2, then the layout of version 1: the row index, its time, the
 * peak tip displacement, the peak energy error, the frame angle, the VTU count, the next
 * VTU time, the wall time, then one angle per body. Version 1 (read) carried no version:
 * told apart by its first value, a row index ≥ 0, where version 2 has MARK. A later layout
 * appends values and raises the version (as src/study/run_checkpoint.c). */
#define MARK (-1.0)
enum { VERSION = 2, HEAD = 2 };
enum { X_K, X_T, X_TIPMAX, X_EMAX, X_ANG0, X_NVTU, X_NEXTVTU, X_WALL, X_ANG };
enum { NX_MAX = HEAD + X_ANG + CSUB_MB_MAX_SUBS };

int csub_mb_checkpoint_write(csub_rigid *sys, const char *path, const csub_mb_progress *p)
{
  csub_real x[NX_MAX] = {MARK, VERSION}, *v = x + HEAD;
  v[X_K] = (csub_real)p->k;
  v[X_T] = p->t;
  v[X_TIPMAX] = p->tip_max;
  v[X_EMAX] = p->energy_error_max;
  v[X_ANG0] = p->frame_angle;
  v[X_NVTU] = (csub_real)p->n_vtu;
  v[X_NEXTVTU] = p->next_vtu;
  v[X_WALL] = p->wall;
  for (int i = 0; i < p->ns; i++) v[X_ANG + i] = p->angle[i];
  return csub_rigid_checkpoint_write(sys, path, x, HEAD + X_ANG + p->ns);
}

int csub_mb_checkpoint_read(csub_context *ctx, csub_rigid *sys, const char *path,
                            csub_mb_progress *p)
{
  csub_real x[NX_MAX + 64] = {0}; /* room for a later version's values: named, not refused */
  int nx = 0, ns = p->ns;
  int rc = csub_rigid_checkpoint_read(sys, path, x, NX_MAX + 64, &nx);
  if (rc) return rc;
  int version = nx >= HEAD && x[0] == MARK ? (int)x[1] : 1;
  if (version < 1 || version > VERSION)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: multibody run checkpoint version %d: this corosub reads versions 1 "
                      "to %d",
                      path, version, VERSION);
  const csub_real *v = version >= 2 ? x + HEAD : x;
  if (nx != (version >= 2 ? HEAD : 0) + X_ANG + ns)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: checkpoint %s is not a multibody run checkpoint of this model", path);
  memset(p, 0, sizeof *p);
  p->ns = ns;
  p->k = (long)v[X_K];
  p->t = v[X_T];
  p->tip_max = v[X_TIPMAX];
  p->energy_error_max = v[X_EMAX];
  p->frame_angle = v[X_ANG0];
  p->n_vtu = (long)v[X_NVTU];
  p->next_vtu = v[X_NEXTVTU];
  p->wall = v[X_WALL];
  for (int i = 0; i < ns; i++) p->angle[i] = v[X_ANG + i];
  return CSUB_OK;
}
