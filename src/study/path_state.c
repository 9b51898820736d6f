/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, state files and resume: the states C and D as binary files
 * (CSUBZST1), read back by callers and on resume, and the old rows of path.csv copied
 * into the resumed table with the critical points they hold. */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study/path_run.h"

static const char state_magic[8] = {'C', 'S', 'U', 'B', 'Z', 'S', 'T', '1'};

int csub_study_path_state_write(ps_run *r, const char *name, const csub_real *z, csub_real lambda,
                                csub_real w)
{
  if (r->dir == NULL) return CSUB_OK;
  size_t size = 8 + 8 + 3 * 8 + (size_t)r->n * sizeof(double);
  char *buf = malloc(size);
  if (buf == NULL) return CSUB_ERROR(r->ctx, CSUB_ENOMEM, "path: state file buffer");
  int64_t n = r->n;
  double head[3] = {lambda, lambda * r->load_ref, w};
  memcpy(buf, state_magic, 8);
  memcpy(buf + 8, &n, 8);
  memcpy(buf + 16, head, sizeof head);
  memcpy(buf + 40, z, (size_t)r->n * sizeof(double));
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", r->dir, name);
  int rc = csub_write_file_atomic(r->ctx, path, buf, size);
  free(buf);
  return rc;
}

int csub_study_path_state_read(csub_context *ctx, const char *file, csub_index n, csub_real *z,
                               csub_real *lambda, csub_real *load, csub_real *deflection)
{
  if (file == NULL || z == NULL || n < 1) return CSUB_EINVAL;
  FILE *f = fopen(file, "rb");
  if (f == NULL) return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot open the state file", file);
  char magic[8];
  int64_t nf = 0;
  double head[3];
  int rc = CSUB_OK;
  if (fread(magic, 1, 8, f) != 8 || memcmp(magic, state_magic, 8) != 0)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s: not a corosub state file (expected CSUBZST1)", file);
  else if (fread(&nf, 8, 1, f) != 1 || fread(head, sizeof head, 1, f) != 1)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s: truncated header", file);
  else if (nf != n)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s: the state has %lld unknowns, expected %lld", file,
                    (long long)nf, (long long)n);
  else if (fread(z, sizeof(double), (size_t)n, f) != (size_t)n)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s: truncated state", file);
  fclose(f);
  if (rc == CSUB_OK) {
    if (lambda) *lambda = head[0];
    if (load) *load = head[1];
    if (deflection) *deflection = head[2];
  }
  return rc;
}

/* On resume: copy the rows of the previous path.csv(.partial) up to the checkpointed
 * step into the new table and recover the critical points and C from them. */
int csub_study_path_resume_rows(ps_run *r, const char *csv, long upto)
{
  FILE *f = fopen(csv, "r");
  if (f == NULL) return CSUB_OK;
  char line[4096];
  int rc = CSUB_OK, first = 1;
  while (rc == CSUB_OK && fgets(line, sizeof line, f)) {
    if (first) {
      first = 0;
      continue;
    }
    line[strcspn(line, "\r\n")] = 0;
    char *cell[PS_N_COLS], *save = NULL;
    int nc = 0;
    for (char *t = strtok_r(line, ",", &save); t && nc < PS_N_COLS; t = strtok_r(NULL, ",", &save))
      cell[nc++] = t;
    if (nc != PS_N_COLS || atol(cell[0]) > upto) continue;
    for (int k = 0; k < PS_N_COLS; k++) csub_table_put_text(r->table, cell[k]);
    rc = csub_table_end_row(r->table);
    r->res->n_points++;
    const char *type = cell[PS_N_COLS - 1];
    double lam = atof(cell[2]), w = atof(cell[13]), ov = atof(cell[11]);
    csub_study_path_result *res = r->res;
    if (isfinite(ov) &&
        (!isfinite(res->max_ovalization) || fabs(ov) > fabs(res->max_ovalization))) {
      res->max_ovalization = ov;
      res->max_ovalization_x = atof(cell[12]);
    }
    if (strcmp(type, "limit_max") == 0 && res->lambda_c == 0) {
      res->lambda_c = lam;
      res->deflection_c = w;
    }
    if ((strcmp(type, "limit_max") == 0 || strcmp(type, "limit_min") == 0) &&
        r->n_lim_rows < PS_MAX_ROWS) {
      res->limit_load[r->n_lim_rows] = lam * r->load_ref;
      res->limit_deflection[r->n_lim_rows] = w;
      res->limit_is_max[r->n_lim_rows] = type[6] == 'm' && type[7] == 'a';
      r->lim_step[r->n_lim_rows++] = atol(cell[0]);
    }
    if (strcmp(type, "bifurcation") == 0 && r->n_bif_rows < PS_MAX_ROWS) {
      res->bifurcation_load[r->n_bif_rows] = lam * r->load_ref;
      res->bifurcation_deflection[r->n_bif_rows] = w;
      r->bif_step[r->n_bif_rows++] = atol(cell[0]);
    }
  }
  fclose(f);
  return rc;
}

/* On resume: C and D found before the interruption come back from their files. */
void csub_study_path_restore_states(ps_run *r)
{
  char file[4200];
  csub_real lam, w;
  snprintf(file, sizeof file, "%s/state_C.bin", r->dir);
  if (r->res->lambda_c != 0 &&
      csub_study_path_state_read(r->ctx, file, r->n, r->zc, &lam, NULL, &w) == CSUB_OK) {
    r->res->have_c = 1;
    r->res->lambda_c = lam;
    r->res->deflection_c = w;
    snprintf(file, sizeof file, "%s/state_D.bin", r->dir);
    if (csub_study_path_state_read(r->ctx, file, r->n, r->zd, &lam, NULL, &w) == CSUB_OK) {
      r->res->have_d = 1;
      r->res->lambda_d = lam;
      r->res->deflection_d = w;
    }
  }
  csub_context_clear_error(r->ctx);
}
