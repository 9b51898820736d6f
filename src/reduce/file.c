/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced-substructure file (docs/reduction.md): little-endian binary with a
 * magic, version, model hash, sizes, mode list, Ψ, Ā_lin, T, M̄, load, couplings and
 * an end marker; written atomically, read back with bounds checks. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "reduce/reduce_internal.h"

#define RED_MAGIC "CSUBRED"
#define RED_END "CSUBEND"
#define RED_VERSION 2u
#define RED_MODE_BYTES (4 + 4 + 8 + 8 + CSUB_MODE_LABEL_MAX)

typedef struct wbuf {
  char *p;
  size_t n, cap;
  int failed;
} wbuf;

static void put(wbuf *b, const void *data, size_t size)
{
  if (b->failed) return;
  if (b->n + size > b->cap) {
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->n + size) cap *= 2;
    char *q = realloc(b->p, cap);
    if (!q) {
      b->failed = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, data, size);
  b->n += size;
}
static void put_i64(wbuf *b, int64_t v) { put(b, &v, 8); }
static void put_i32(wbuf *b, int32_t v) { put(b, &v, 4); }
static void put_text(wbuf *b, const char *s, size_t width)
{
  char tmp[128] = {0}; /* fixed width, NUL-padded; a full-width text has no NUL */
  if (s) {
    size_t len = strlen(s);
    memcpy(tmp, s, len < width ? len : width);
  }
  put(b, tmp, width);
}

static int little_endian(void)
{
  const uint32_t one = 1;
  unsigned char c;
  memcpy(&c, &one, 1);
  return c == 1;
}

int csub_reduced_write(csub_context *ctx, const csub_reduced *red, const char *file,
                       const char *hash, const char *name)
{
  if (!red || !file) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  if (!little_endian())
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL, "reduce: files are little-endian only");
  const size_t n = (size_t)red->n, N = (size_t)red->N;
  wbuf b = {0};
  put(&b, RED_MAGIC "", 8);
  put_i32(&b, RED_VERSION);
  put_i32(&b, (int32_t)red->stress);
  put_text(&b, hash, 64);
  put_text(&b, name, 64);
  put_i64(&b, red->N);
  put_i64(&b, red->n);
  put_i64(&b, red->n_frame);
  put_i64(&b, red->n_points);
  put_i64(&b, red->n_elements);
  for (size_t i = 0; i < n; i++) {
    const csub_mode_info *m = &red->info[i];
    put_i32(&b, (int32_t)m->kind);
    put_i32(&b, m->dof);
    put_i64(&b, m->point);
    put(&b, &m->value, 8);
    put_text(&b, m->label, CSUB_MODE_LABEL_MAX);
  }
  put(&b, red->psi, N * n * 8);
  put(&b, red->alin, n * n * 8);
  put(&b, red->T, n * n * n * 8);
  if (red->T4) put(&b, red->T4, n * n * n * n * 8);
  if (red->stress == CSUB_STRESS_SPLIT) { /* stress space size m, then R (n × m × n) */
    put_i64(&b, red->n_sigma);
    put(&b, red->R, n * n * (size_t)red->n_sigma * 8);
  }
  put(&b, red->mass, n * n * 8);
  put(&b, red->load, n * 8);
  put(&b, red->coupling, 6 * n * 8);
  put(&b, red->rigid_mass, 36 * 8);
  for (int k = 0; k < 6; k++) put_i32(&b, red->rigid_mask[k]);
  put(&b, &red->tensor_asymmetry, 8);
  put(&b, RED_END "", 8);
  if (b.failed) {
    free(b.p);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: file buffer (%zu bytes)", b.n);
  }
  int rc = csub_write_file_atomic(ctx, file, b.p, b.n);
  free(b.p);
  return rc;
}

typedef struct rbuf {
  const char *p;
  size_t n, at;
} rbuf;

static int get(rbuf *b, void *out, size_t size)
{
  if (b->at + size > b->n) return 0;
  memcpy(out, b->p + b->at, size);
  b->at += size;
  return 1;
}

int csub_reduced_load(csub_context *ctx, const char *file, csub_reduced **out, char *hash_out)
{
  if (out == NULL || file == NULL) return CSUB_EINVAL;
  *out = NULL;
  FILE *f = fopen(file, "rb");
  if (!f) return CSUB_ERROR(ctx, CSUB_EIO, "reduce: cannot open '%s'", file);
  char *data = NULL;
  size_t size = 0, cap = 0;
  for (;;) {
    if (size + 65536 > cap) {
      cap = cap ? 2 * cap : 1 << 20;
      char *q = realloc(data, cap);
      if (!q) {
        free(data);
        fclose(f);
        return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: reading '%s'", file);
      }
      data = q;
    }
    size_t got = fread(data + size, 1, cap - size, f);
    size += got;
    if (got == 0) break;
  }
  int ioerr = ferror(f);
  fclose(f);
  if (ioerr) {
    free(data);
    return CSUB_ERROR(ctx, CSUB_EIO, "reduce: read error on '%s'", file);
  }
  rbuf b = {data, size, 0};
  csub_reduced *r = NULL;
  int rc = CSUB_EINPUT;
  char magic[8], hash[65] = {0}, name[65] = {0};
  uint32_t version = 0, reserved = 0;
  int64_t N, n, nf, npts, nel;
  if (!get(&b, magic, 8) || memcmp(magic, RED_MAGIC, 8) != 0) {
    CSUB_ERROR(ctx, rc, "reduce: '%s' is not a reduced-substructure file (bad magic)", file);
    goto fail;
  }
  if (!get(&b, &version, 4) || !get(&b, &reserved, 4) || version != RED_VERSION) {
    CSUB_ERROR(ctx, rc, "reduce: '%s': version %u, expected %u", file, (unsigned)version,
               RED_VERSION);
    goto fail;
  }
  if (!get(&b, hash, 64) || !get(&b, name, 64) || !get(&b, &N, 8) || !get(&b, &n, 8) ||
      !get(&b, &nf, 8) || !get(&b, &npts, 8) || !get(&b, &nel, 8))
    goto truncated;
  if (N < 1 || n < 1 || n > 100000 || nf < 0 || nf > n ||
      (double)N * (double)n * 8 > (double)size ||
      (double)n * n * n * (reserved == CSUB_STRESS_CONDENSED ? n : 1) * 8 > (double)size) {
    CSUB_ERROR(ctx, rc, "reduce: '%s': inconsistent sizes (N = %lld, n = %lld)", file, (long long)N,
               (long long)n);
    goto fail;
  }
  if (reserved > CSUB_STRESS_SPLIT) {
    CSUB_ERROR(ctx, rc, "reduce: '%s': unknown stress formulation %u", file, (unsigned)reserved);
    goto fail;
  }
  if ((rc = red_alloc(ctx, N, (int)n, &r))) goto fail;
  r->stress = (csub_reduce_stress)reserved;
  if (r->stress == CSUB_STRESS_CONDENSED) {
    r->T4 = malloc((size_t)n * n * n * n * sizeof *r->T4);
    if (!r->T4) {
      rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: quartic tensor of '%s'", file);
      goto fail;
    }
  }
  rc = CSUB_EINPUT;
  r->n_frame = (int)nf;
  r->n_points = npts;
  r->n_elements = nel;
  for (int64_t i = 0; i < n; i++) {
    int32_t kind, dof;
    int64_t point;
    csub_mode_info *m = &r->info[i];
    if (!get(&b, &kind, 4) || !get(&b, &dof, 4) || !get(&b, &point, 8) || !get(&b, &m->value, 8) ||
        !get(&b, m->label, CSUB_MODE_LABEL_MAX))
      goto truncated;
    m->kind = (csub_mode_kind)kind;
    m->dof = dof;
    m->point = point;
    m->label[CSUB_MODE_LABEL_MAX - 1] = 0;
  }
  const size_t nn = (size_t)n * (size_t)n;
  if (!get(&b, r->psi, (size_t)N * (size_t)n * 8) || !get(&b, r->alin, nn * 8) ||
      !get(&b, r->T, nn * (size_t)n * 8) || (r->T4 && !get(&b, r->T4, nn * nn * 8)))
    goto truncated;
  if (r->stress == CSUB_STRESS_SPLIT) {
    int64_t m;
    if (!get(&b, &m, 8)) goto truncated;
    if (m < 0 || (double)m * nn * 8 > (double)size) {
      CSUB_ERROR(ctx, rc, "reduce: '%s': inconsistent stress space size %lld", file, (long long)m);
      goto fail;
    }
    r->n_sigma = (int)m;
    r->R = malloc((size_t)(m > 0 ? m : 1) * nn * sizeof *r->R);
    if (!r->R) {
      rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: stress space of '%s'", file);
      goto fail;
    }
    if (!get(&b, r->R, (size_t)m * nn * 8)) goto truncated;
  }
  if (!get(&b, r->mass, nn * 8) || !get(&b, r->load, (size_t)n * 8) ||
      !get(&b, r->coupling, 6 * (size_t)n * 8) || !get(&b, r->rigid_mass, 36 * 8))
    goto truncated;
  for (int k = 0; k < 6; k++) {
    int32_t v;
    if (!get(&b, &v, 4)) goto truncated;
    r->rigid_mask[k] = v;
  }
  if (!get(&b, &r->tensor_asymmetry, 8) || !get(&b, magic, 8)) goto truncated;
  if (memcmp(magic, RED_END, 8) != 0 || b.at != b.n) {
    CSUB_ERROR(ctx, rc, "reduce: '%s': bad end marker (damaged file)", file);
    goto fail;
  }
  if (hash_out) memcpy(hash_out, hash, 65);
  free(data);
  if ((rc = red_quartic_pairs(r)) != CSUB_OK) goto fail;
  *out = r;
  return CSUB_OK;
truncated:
  rc = CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: '%s' is truncated (%zu bytes)", file, size);
fail:
  csub_reduced_free(&r);
  free(data);
  return rc;
}
