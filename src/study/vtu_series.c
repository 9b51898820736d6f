/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A ParaView collection (.pvd) of the numbered VTU files a study wrote into its folder. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/mesh.h"
#include "study/study_impl.h"

static int by_number(const void *a, const void *b)
{
  long x = *(const long *)a, y = *(const long *)b;
  return (x > y) - (x < y);
}

/* From the files on disk, not from memory: a resumed path study lists the states of the
 * interrupted run too. */
int csub_study_vtu_series(csub_context *ctx, const char *dir, const char *prefix,
                          const char *pvd_name)
{
  DIR *d = opendir(dir);
  if (d == NULL) return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot list the folder", dir);
  size_t np = strlen(prefix), n = 0, cap = 64;
  long *num = malloc(cap * sizeof *num);
  int rc = num ? CSUB_OK : CSUB_ENOMEM;
  for (struct dirent *e; rc == CSUB_OK && (e = readdir(d)) != NULL;) {
    const char *s = e->d_name;
    size_t len = strlen(s);
    char *end = NULL;
    if (len <= np + 5 || strncmp(s, prefix, np) != 0 || s[np] != '_' ||
        strcmp(s + len - 4, ".vtu") != 0)
      continue;
    long k = strtol(s + np + 1, &end, 10);
    if (end != s + len - 4) continue;
    if (n == cap) {
      long *g = realloc(num, 2 * cap * sizeof *num);
      if (g == NULL) {
        rc = CSUB_ENOMEM;
        break;
      }
      num = g;
      cap *= 2;
    }
    num[n++] = k;
  }
  closedir(d);
  if (rc) {
    free(num);
    return rc;
  }
  qsort(num, n, sizeof *num, by_number);
  /* the file names as the study wrote them: the digits of the first one found */
  char path[4200], file[256];
  snprintf(path, sizeof path, "%s/%s", dir, pvd_name);
  csub_pvd *pvd = NULL;
  rc = csub_pvd_open(ctx, path, &pvd);
  for (size_t i = 0; i < n && rc == CSUB_OK; i++) {
    int width = 2;
    for (; width <= 5; width++) {
      snprintf(file, sizeof file, "%s/%s_%0*ld.vtu", dir, prefix, width, num[i]);
      FILE *f = fopen(file, "r");
      if (f) {
        fclose(f);
        break;
      }
    }
    snprintf(file, sizeof file, "%s_%0*ld.vtu", prefix, width, num[i]);
    rc = csub_pvd_add(ctx, pvd, (csub_real)num[i], file);
  }
  int crc = csub_pvd_close(ctx, &pvd);
  free(num);
  return rc ? rc : crc;
}
