/* SPDX-License-Identifier: GPL-3.0-or-later */
/* PVD time series: the whole small file is rewritten atomically at every step. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/mesh.h"
#include "corosub/output.h"
#include "mesh/xml.h"

typedef struct pvd_entry {
  csub_real time;
  char *file;
} pvd_entry;

struct csub_pvd {
  char *path;
  int n, capacity;
  pvd_entry *entries;
};

static int pvd_write(csub_context *ctx, const csub_pvd *pvd)
{
  csub_atomic_file af;
  int status = csub_atomic_file_open(ctx, pvd->path, &af);
  if (status) return status;
  fputs("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n  <Collection>\n",
        af.f);
  for (int i = 0; i < pvd->n; i++) {
    fprintf(af.f, "    <DataSet timestep=\"" CSUB_REAL_FMT "\" group=\"\" part=\"0\" file=\"",
            pvd->entries[i].time);
    csub_xml_escape(af.f, pvd->entries[i].file);
    fputs("\"/>\n", af.f);
  }
  fputs("  </Collection>\n</VTKFile>\n", af.f);
  return csub_atomic_file_commit(ctx, &af);
}

static void pvd_free(csub_pvd **pvd)
{
  if (pvd == NULL || *pvd == NULL) return;
  for (int i = 0; i < (*pvd)->n; i++) free((*pvd)->entries[i].file);
  free((*pvd)->entries);
  free((*pvd)->path);
  free(*pvd);
  *pvd = NULL;
}

int csub_pvd_open(csub_context *ctx, const char *path, csub_pvd **out)
{
  if (out == NULL || path == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "pvd: NULL argument");
  *out = NULL;
  csub_pvd *p = calloc(1, sizeof *p);
  size_t n = strlen(path);
  if (p == NULL || (p->path = malloc(n + 1)) == NULL) {
    free(p);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "pvd: out of memory");
  }
  memcpy(p->path, path, n + 1);
  int status = pvd_write(ctx, p);
  if (status) {
    pvd_free(&p);
    return status;
  }
  *out = p;
  return CSUB_OK;
}

int csub_pvd_add(csub_context *ctx, csub_pvd *pvd, csub_real time, const char *file)
{
  if (pvd == NULL || file == NULL || !isfinite(time))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "pvd: NULL series or file, or non-finite time");
  if (pvd->n == pvd->capacity) {
    int cap = pvd->capacity ? 2 * pvd->capacity : 16;
    pvd_entry *grown = realloc(pvd->entries, (size_t)cap * sizeof *grown);
    if (grown == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "pvd: out of memory");
    pvd->entries = grown;
    pvd->capacity = cap;
  }
  size_t n = strlen(file);
  char *copy = malloc(n + 1);
  if (copy == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "pvd: out of memory");
  memcpy(copy, file, n + 1);
  pvd->entries[pvd->n++] = (pvd_entry){time, copy};
  return pvd_write(ctx, pvd);
}

int csub_pvd_count(const csub_pvd *pvd) { return pvd ? pvd->n : 0; }

int csub_pvd_close(csub_context *ctx, csub_pvd **pvd)
{
  if (pvd == NULL || *pvd == NULL) return CSUB_OK;
  int status = pvd_write(ctx, *pvd);
  pvd_free(pvd);
  return status;
}
