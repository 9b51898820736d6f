/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sparse pattern builder: collects element blocks, finalizes into a CSC matrix. */
#include <stdlib.h>
#include <string.h>

#include "corosub/sparse.h"
#include "la/sparse_impl.h"

/* A block is stored by its index lists, not by its n² pairs: a 24-dof shell
 * block costs 24 indices instead of 576 pairs, so the builder of a 10⁵-element
 * mesh stays in the megabytes. Finalization inverts "block → columns" into
 * "column → blocks" and merges the rows of the blocks touching each column
 * with a marker array. */
typedef struct {
  csub_index rows; /* offset of the row list in pool */
  csub_index cols; /* offset of the column list in pool (== rows for square blocks) */
  int nr, nc;
} pattern_block;

struct csub_sparse_pattern {
  csub_context *ctx;
  csub_index nrows, ncols;
  csub_index *pool; /* valid (non-negative) indices of all blocks */
  csub_index pool_len, pool_cap;
  pattern_block *blocks;
  csub_index nblocks, blocks_cap;
  int diagonal;
};

int csub_sparse_pattern_create(csub_context *ctx, csub_index nrows, csub_index ncols,
                               csub_sparse_pattern **out)
{
  if (out == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_pattern_create: out is NULL");
  *out = NULL;
  if (nrows < 0 || ncols < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_pattern_create: negative size %lld x %lld",
                      (long long)nrows, (long long)ncols);
  csub_sparse_pattern *p = calloc(1, sizeof *p);
  if (p == NULL) goto fail;
  p->ctx = ctx;
  p->nrows = nrows;
  p->ncols = ncols;
  p->pool_cap = 1024;
  p->blocks_cap = 128;
  p->pool = malloc((size_t)p->pool_cap * sizeof *p->pool);
  p->blocks = malloc((size_t)p->blocks_cap * sizeof *p->blocks);
  if (p->pool == NULL || p->blocks == NULL) goto fail;
  *out = p;
  return CSUB_OK;
fail:
  csub_sparse_pattern_free(&p);
  return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_pattern_create: out of memory");
}

void csub_sparse_pattern_free(csub_sparse_pattern **p)
{
  if (p == NULL || *p == NULL) return;
  free((*p)->pool);
  free((*p)->blocks);
  free(*p);
  *p = NULL;
}

static int pattern_reserve(csub_sparse_pattern *p, csub_index extra)
{
  if (p->pool_len + extra > p->pool_cap) {
    csub_index cap = p->pool_cap;
    while (cap < p->pool_len + extra) cap *= 2;
    csub_index *np = realloc(p->pool, (size_t)cap * sizeof *np);
    if (np == NULL) return CSUB_ENOMEM;
    p->pool = np;
    p->pool_cap = cap;
  }
  if (p->nblocks + 1 > p->blocks_cap) {
    csub_index cap = p->blocks_cap * 2;
    pattern_block *nb = realloc(p->blocks, (size_t)cap * sizeof *nb);
    if (nb == NULL) return CSUB_ENOMEM;
    p->blocks = nb;
    p->blocks_cap = cap;
  }
  return CSUB_OK;
}

/* Validate an index list against the limit (negative entries mean "skip"). */
static int pattern_check(const csub_sparse_pattern *p, int n, const csub_index *idx,
                         csub_index limit, const char *what)
{
  if (n < 0 || (n > 0 && idx == NULL))
    return CSUB_ERROR(p->ctx, CSUB_EINVAL, "sparse_pattern: invalid %s list (n = %d)", what, n);
  for (int i = 0; i < n; ++i)
    if (idx[i] >= limit)
      return CSUB_ERROR(p->ctx, CSUB_EINPUT,
                        "sparse_pattern: %s index %lld out of range (size %lld)", what,
                        (long long)idx[i], (long long)limit);
  return CSUB_OK;
}

/* Append the non-negative entries of idx to the pool; returns how many were kept. */
static int pattern_append(csub_sparse_pattern *p, int n, const csub_index *idx)
{
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (idx[i] >= 0) p->pool[p->pool_len + kept++] = idx[i];
  p->pool_len += kept;
  return kept;
}

int csub_sparse_pattern_add_block_rect(csub_sparse_pattern *p, int nr, const csub_index *rows,
                                       int nc, const csub_index *cols)
{
  if (p == NULL) return CSUB_EINVAL;
  int st = pattern_check(p, nr, rows, p->nrows, "row");
  if (st == CSUB_OK) st = pattern_check(p, nc, cols, p->ncols, "column");
  if (st != CSUB_OK) return st;
  if (pattern_reserve(p, (csub_index)nr + nc) != CSUB_OK)
    return CSUB_ERROR(p->ctx, CSUB_ENOMEM, "sparse_pattern: out of memory");
  pattern_block b;
  b.rows = p->pool_len;
  b.nr = pattern_append(p, nr, rows);
  b.cols = p->pool_len;
  b.nc = pattern_append(p, nc, cols);
  if (b.nr > 0 && b.nc > 0)
    p->blocks[p->nblocks++] = b;
  else
    p->pool_len = b.rows; /* nothing to couple: drop it */
  return CSUB_OK;
}

int csub_sparse_pattern_add_block(csub_sparse_pattern *p, int n, const csub_index *dofs)
{
  if (p == NULL) return CSUB_EINVAL;
  int st = pattern_check(p, n, dofs, p->nrows, "row");
  if (st == CSUB_OK) st = pattern_check(p, n, dofs, p->ncols, "column");
  if (st != CSUB_OK) return st;
  if (pattern_reserve(p, n) != CSUB_OK)
    return CSUB_ERROR(p->ctx, CSUB_ENOMEM, "sparse_pattern: out of memory");
  pattern_block b;
  b.rows = b.cols = p->pool_len;
  b.nr = b.nc = pattern_append(p, n, dofs);
  if (b.nr > 0) p->blocks[p->nblocks++] = b;
  return CSUB_OK;
}

int csub_sparse_pattern_add_entry(csub_sparse_pattern *p, csub_index row, csub_index col)
{
  return csub_sparse_pattern_add_block_rect(p, 1, &row, 1, &col);
}

void csub_sparse_pattern_add_diagonal(csub_sparse_pattern *p)
{
  if (p) p->diagonal = 1;
}

static int cmp_index(const void *a, const void *b)
{
  csub_index x = *(const csub_index *)a, y = *(const csub_index *)b;
  return (x > y) - (x < y);
}

int csub_sparse_pattern_finalize(const csub_sparse_pattern *p, csub_sparse **out)
{
  if (out == NULL || p == NULL) return CSUB_EINVAL;
  *out = NULL;
  csub_context *ctx = p->ctx;
  csub_index nr = p->nrows, nc = p->ncols;
  csub_index *cb_ptr = NULL, *cb_list = NULL, *marker = NULL;
  csub_sparse *A = NULL;

  /* column → blocks incidence (CSR) */
  cb_ptr = calloc((size_t)nc + 1, sizeof *cb_ptr);
  marker = malloc(((size_t)nr + 1) * sizeof *marker);
  if (cb_ptr == NULL || marker == NULL) goto fail;
  for (csub_index b = 0; b < p->nblocks; ++b) {
    const pattern_block *blk = &p->blocks[b];
    for (int j = 0; j < blk->nc; ++j) cb_ptr[p->pool[blk->cols + j] + 1]++;
  }
  for (csub_index j = 0; j < nc; ++j) cb_ptr[j + 1] += cb_ptr[j];
  cb_list = malloc(((size_t)cb_ptr[nc] + 1) * sizeof *cb_list);
  if (cb_list == NULL) goto fail;
  for (csub_index b = 0; b < p->nblocks; ++b) {
    const pattern_block *blk = &p->blocks[b];
    for (int j = 0; j < blk->nc; ++j) cb_list[cb_ptr[p->pool[blk->cols + j]]++] = b;
  }
  for (csub_index j = nc; j > 0; --j) cb_ptr[j] = cb_ptr[j - 1];
  cb_ptr[0] = 0;

  /* pass 1: count distinct rows per column; pass 2: fill and sort */
  A = calloc(1, sizeof *A);
  if (A == NULL) goto fail;
  A->nrows = nr;
  A->ncols = nc;
  A->colptr = calloc((size_t)nc + 1, sizeof *A->colptr);
  if (A->colptr == NULL) goto fail;
  for (int pass = 0; pass < 2; ++pass) {
    for (csub_index i = 0; i < nr; ++i) marker[i] = -1;
    for (csub_index j = 0; j < nc; ++j) {
      csub_index count = 0, start = pass ? A->colptr[j] : 0;
      if (p->diagonal && j < nr) {
        marker[j] = j;
        if (pass) A->rowind[start + count] = j;
        count++;
      }
      for (csub_index q = cb_ptr[j]; q < cb_ptr[j + 1]; ++q) {
        const pattern_block *blk = &p->blocks[cb_list[q]];
        for (int i = 0; i < blk->nr; ++i) {
          csub_index r = p->pool[blk->rows + i];
          if (marker[r] == j) continue;
          marker[r] = j;
          if (pass) A->rowind[start + count] = r;
          count++;
        }
      }
      if (pass)
        qsort(A->rowind + start, (size_t)count, sizeof *A->rowind, cmp_index);
      else
        A->colptr[j + 1] = count;
    }
    if (pass == 0) {
      for (csub_index j = 0; j < nc; ++j) A->colptr[j + 1] += A->colptr[j];
      A->nnz = A->colptr[nc];
      A->rowind = malloc(((size_t)A->nnz + 1) * sizeof *A->rowind);
      A->values = calloc((size_t)A->nnz + 1, sizeof *A->values);
      if (A->rowind == NULL || A->values == NULL) goto fail;
    }
  }
  free(cb_ptr);
  free(cb_list);
  free(marker);
  *out = A;
  return CSUB_OK;
fail:
  free(cb_ptr);
  free(cb_list);
  free(marker);
  csub_sparse_free(&A);
  return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_pattern_finalize: out of memory");
}
