/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A reduced substructure as a csub_path problem (seed Fig. 7 with a reduced model):
 * the frame coordinates held at zero (frame clamped), the other n − n_frame
 * coordinates the path unknowns, the tangent dense in a full-pattern CSC container. */
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

struct csub_reduced_path {
  const csub_reduced *red;
  int m, nf;            /* path unknowns, frame columns skipped */
  csub_sparse *pattern; /* m × m, full */
  csub_real *load;      /* m */
  csub_real *q, *f, *K; /* n, n, n² */
  csub_real *work;      /* csub_reduced_work_size */
};

static int rp_force(void *user, const csub_real *x, csub_real *f)
{
  csub_reduced_path *p = user;
  memcpy(p->q + p->nf, x, (size_t)p->m * sizeof *x);
  if (csub_reduced_force(p->red, p->q, p->f, p->work)) return CSUB_ERECOVERABLE;
  memcpy(f, p->f + p->nf, (size_t)p->m * sizeof *f);
  return 0;
}

static int rp_tangent(void *user, const csub_real *x, csub_sparse *K)
{
  csub_reduced_path *p = user;
  const int n = p->red->n, m = p->m, nf = p->nf;
  memcpy(p->q + nf, x, (size_t)m * sizeof *x);
  if (csub_reduced_tangent(p->red, p->q, p->K, p->work)) return CSUB_ERECOVERABLE;
  /* full pattern, rows ascending: values are the column-major m × m block */
  for (int j = 0; j < m; j++)
    memcpy(K->values + (size_t)m * j, p->K + nf + (size_t)n * (nf + j), (size_t)m * sizeof *p->K);
  return 0;
}

void csub_reduced_path_free(csub_reduced_path **p)
{
  if (p == NULL || *p == NULL) return;
  csub_sparse_free(&(*p)->pattern);
  free((*p)->load), free((*p)->q), free((*p)->f), free((*p)->K), free((*p)->work);
  free(*p);
  *p = NULL;
}

int csub_reduced_path_create(csub_context *ctx, const csub_reduced *red, csub_reduced_path **out,
                             csub_path_problem *pb)
{
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (!red || !pb) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  const int n = red->n, nf = red->n_frame, m = n - nf;
  if (m < 1) return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: no coordinates besides the frame");
  csub_reduced_path *p = calloc(1, sizeof *p);
  csub_index *cp = malloc((size_t)(m + 1) * sizeof *cp);
  csub_index *ri = malloc((size_t)m * m * sizeof *ri);
  int rc = CSUB_ENOMEM;
  if (!p || !cp || !ri) goto fail;
  p->red = red;
  p->m = m;
  p->nf = nf;
  p->load = malloc((size_t)m * sizeof *p->load);
  p->q = calloc((size_t)n, sizeof *p->q);
  p->f = malloc((size_t)n * sizeof *p->f);
  p->K = malloc((size_t)n * n * sizeof *p->K);
  p->work = malloc((size_t)csub_reduced_work_size(red) * sizeof *p->work);
  if (!p->load || !p->q || !p->f || !p->K || !p->work) goto fail;
  for (int j = 0; j <= m; j++) cp[j] = (csub_index)j * m;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) ri[i + (size_t)m * j] = i;
  if ((rc = csub_sparse_create_csc(ctx, m, m, cp, ri, NULL, &p->pattern))) goto fail;
  memcpy(p->load, red->load + nf, (size_t)m * sizeof *p->load);
  memset(pb, 0, sizeof *pb);
  pb->n = m;
  pb->force = rp_force;
  pb->tangent = rp_tangent;
  pb->pattern = p->pattern;
  pb->load = p->load;
  pb->n_stress = 0;
  pb->user = p;
  /* caller bases may carry massless stress-only columns: the tangent is a saddle point */
  for (int i = nf; i < n; i++) pb->n_stress += red->info[i].kind == CSUB_MODE_STRESS;
  free(cp), free(ri);
  *out = p;
  return CSUB_OK;
fail:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: path problem workspace");
  free(cp), free(ri);
  csub_reduced_path_free(&p);
  return rc;
}

int csub_reduced_path_expand(const csub_reduced_path *p, const csub_real *x, csub_real *q)
{
  if (!p || !x || !q) return CSUB_EINVAL;
  memset(q, 0, (size_t)p->nf * sizeof *q);
  memcpy(q + p->nf, x, (size_t)p->m * sizeof *x);
  return CSUB_OK;
}
