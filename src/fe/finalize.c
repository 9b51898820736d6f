/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Dof manager: numbering with constraint elimination, the one CSC pattern, scatter maps,
 * A_lin, mass and load vector (seed Eqs. 10–12: Boolean maps B, rigid-section transform). */
#include <stdlib.h>
#include <string.h>

#include "fe/model.h"

/* Group of an element node: its own node group, or its rigid section's reference group. */
static csub_index node_group(const csub_fe_model *m, csub_index node)
{
  return m->master[node] >= 0 ? m->n_nodes + m->master[node] : node;
}

static int cmp_index(const void *a, const void *b)
{
  csub_index x = *(const csub_index *)a, y = *(const csub_index *)b;
  return (x > y) - (x < y);
}

/* Position of row r in column c of the pattern (binary search), -1 if absent. */
static csub_index pattern_find(const csub_fe_model *m, csub_index r, csub_index c)
{
  csub_index lo = m->colptr[c], hi = m->colptr[c + 1] - 1;
  while (lo <= hi) {
    csub_index mid = lo + (hi - lo) / 2;
    if (m->rowind[mid] == r) return mid;
    if (m->rowind[mid] < r)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}

/* Apply the rigid-section transform T_e (block diagonal; slave node blocks
 * [I S; 0 I], S = -skew(X_i - X_r), from u_i = u_r + θ_r × (X_i − X_r)).
 * mode 0: vector x <- T x (gather); mode 1: vector x <- Tᵀ x (force);
 * mode 2: matrix A <- Tᵀ A T (ne x ne column-major). */
static void slave_S(const csub_fe_model *m, csub_index node, csub_real S[3][3])
{
  const csub_real *Xr = m->ref[m->master[node]].X, *Xi = &m->X[3 * node];
  csub_real d[3] = {Xi[0] - Xr[0], Xi[1] - Xr[1], Xi[2] - Xr[2]};
  /* S θ = θ × d = -d × θ */
  S[0][0] = 0;
  S[0][1] = d[2];
  S[0][2] = -d[1];
  S[1][0] = -d[2];
  S[1][1] = 0;
  S[1][2] = d[0];
  S[2][0] = d[1];
  S[2][1] = -d[0];
  S[2][2] = 0;
}

void fe_transform(const csub_fe_model *m, csub_index e, int mode, csub_real *x)
{
  const int ne = m->ne;
  for (int a = 0; a < m->npe; a++) {
    csub_index node = m->conn[m->npe * e + a];
    if (m->master[node] < 0) continue;
    csub_real S[3][3];
    slave_S(m, node, S);
    const int u = 6 * a, t = 6 * a + 3;
    if (mode == 0) {
      for (int i = 0; i < 3; i++)
        x[u + i] += S[i][0] * x[t] + S[i][1] * x[t + 1] + S[i][2] * x[t + 2];
    } else if (mode == 1) {
      for (int j = 0; j < 3; j++)
        x[t + j] += S[0][j] * x[u] + S[1][j] * x[u + 1] + S[2][j] * x[u + 2];
    } else {
      /* columns: A[:, t+j] += Σ_i A[:, u+i] S[i][j] */
      for (int j = 0; j < 3; j++)
        for (int r = 0; r < ne; r++)
          x[(size_t)(t + j) * ne + r] += S[0][j] * x[(size_t)u * ne + r] +
                                         S[1][j] * x[(size_t)(u + 1) * ne + r] +
                                         S[2][j] * x[(size_t)(u + 2) * ne + r];
      /* rows: A[t+j, :] += Σ_i S[i][j] A[u+i, :] */
      for (int c = 0; c < ne; c++) {
        csub_real *col = &x[(size_t)c * ne];
        for (int j = 0; j < 3; j++)
          col[t + j] += S[0][j] * col[u] + S[1][j] * col[u + 1] + S[2][j] * col[u + 2];
      }
    }
  }
}

void fe_element_coords(const csub_fe_model *m, csub_index e, csub_real *Xe)
{
  for (int a = 0; a < m->npe; a++)
    memcpy(&Xe[3 * a], &m->X[3 * m->conn[m->npe * e + a]], 3 * sizeof *Xe);
}

void fe_gather(const csub_fe_model *m, csub_index e, const csub_real *z, csub_real *ze)
{
  const csub_index *ed = &m->edof[(size_t)m->ne * e];
  for (int a = 0; a < m->ne; a++) ze[a] = ed[a] >= 0 ? z[ed[a]] : 0.0;
  if (m->eslave[e]) fe_transform(m, e, 0, ze);
}

void fe_matvec(const csub_fe_model *m, const csub_real *A, const csub_real *x, csub_real *y)
{
  memset(y, 0, (size_t)m->n * sizeof *y);
  for (csub_index c = 0; c < m->n; c++) {
    const csub_real xc = x[c];
    if (xc == 0.0) continue;
    for (csub_index k = m->colptr[c]; k < m->colptr[c + 1]; k++) y[m->rowind[k]] += A[k] * xc;
  }
}

void fe_matvec_lin(const csub_fe_model *m, const csub_real *x, csub_real *y)
{
  if (m->Alin_nz)
    csub_sparse_matvec(m->Alin_nz, x, y);
  else
    fe_matvec(m, m->Alin, x, y);
}

/* Add an element matrix (already transformed) into values V through the scatter map. */
void fe_scatter_matrix(const csub_fe_model *m, csub_index e, const csub_real *Ae, csub_real *V)
{
  const size_t ne2 = (size_t)m->ne * m->ne;
  const int *map = &m->emap[ne2 * e];
  for (size_t k = 0; k < ne2; k++)
    if (map[k] >= 0) V[map[k]] += Ae[k];
}

/* Number the unknowns group by group: node groups, reference groups, stress groups. */
static int number_unknowns(csub_fe_model *m)
{
  const csub_index np = m->n_nodes + m->n_ref;
  m->pdof = malloc((size_t)(6 * np) * sizeof *m->pdof);
  m->sdof = malloc((size_t)(m->n_elem * (m->nst ? m->nst : 1)) * sizeof *m->sdof);
  if (!m->pdof || !m->sdof) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: dof tables");
  csub_index n = 0;
  memset(&m->counts, 0, sizeof m->counts);
  /* a constraint on a slave node acts on its reference node (exact for symmetry planes
   * through the reference point, the case met in practice) */
  for (csub_index p = 0; p < m->n_nodes; p++)
    if (m->master[p] >= 0 && m->fixed[p]) m->ref[m->master[p]].fixed |= m->fixed[p];
  for (csub_index p = 0; p < np; p++) {
    int slave = p < m->n_nodes && m->master[p] >= 0;
    unsigned fixed = slave ? 0u : p < m->n_nodes ? m->fixed[p] : m->ref[p - m->n_nodes].fixed;
    for (int k = 0; k < 6; k++) {
      csub_index *d = &m->pdof[6 * p + k];
      if (slave) {
        *d = CSUB_FE_SLAVE;
        m->counts.slave++;
      } else if (fixed & (1u << k)) {
        *d = CSUB_FE_ELIMINATED;
        m->counts.eliminated++;
      } else {
        *d = n++;
        if (k < 3)
          m->counts.displacement++;
        else
          m->counts.rotation++;
      }
    }
  }
  for (csub_index i = 0; i < m->n_elem * m->nst; i++) m->sdof[i] = n++;
  m->counts.stress = m->n_elem * m->nst;
  m->counts.total = n;
  m->n = n;
  return CSUB_OK;
}

/* Group ranges: unknowns of group g are [gfirst[g], gfirst[g] + gcount[g]).
 * Within a node group the unknowns are contiguous because of the numbering order. */
static void group_range(const csub_fe_model *m, csub_index g, csub_index *first, csub_index *cnt)
{
  const csub_index np = m->n_nodes + m->n_ref;
  *first = -1;
  *cnt = 0;
  if (g < np) {
    for (int k = 0; k < 6; k++) {
      csub_index d = m->pdof[6 * g + k];
      if (d >= 0) {
        if (*first < 0) *first = d;
        (*cnt)++;
      }
    }
  } else {
    *first = m->sdof[(g - np) * m->nst];
    *cnt = m->nst;
  }
}

static int build_pattern(csub_fe_model *m)
{
  const csub_index np = m->n_nodes + m->n_ref;
  const csub_index ng = np + (m->nst ? m->n_elem : 0);
  const int gpe = m->npe + (m->nst ? 1 : 0);
  int rc = CSUB_ENOMEM;
  csub_index npair = ng + m->n_elem * gpe * gpe;
  csub_index *pairs = malloc((size_t)npair * sizeof *pairs);
  csub_index *adjptr = calloc((size_t)ng + 1, sizeof *adjptr);
  csub_index *gfirst = malloc((size_t)ng * sizeof *gfirst);
  csub_index *gcnt = malloc((size_t)ng * sizeof *gcnt);
  if (!pairs || !adjptr || !gfirst || !gcnt) goto fail;
  /* group adjacency as sorted unique keys g1*ng + g2 */
  csub_index q = 0;
  for (csub_index g = 0; g < ng; g++) pairs[q++] = g * ng + g;
  for (csub_index e = 0; e < m->n_elem; e++) {
    csub_index gr[16];
    for (int a = 0; a < m->npe; a++) gr[a] = node_group(m, m->conn[m->npe * e + a]);
    if (m->nst) gr[m->npe] = np + e;
    for (int a = 0; a < gpe; a++)
      for (int b = 0; b < gpe; b++) pairs[q++] = gr[a] * ng + gr[b];
  }
  qsort(pairs, (size_t)q, sizeof *pairs, cmp_index);
  csub_index u = 0;
  for (csub_index i = 0; i < q; i++)
    if (u == 0 || pairs[i] != pairs[u - 1]) pairs[u++] = pairs[i];
  for (csub_index i = 0; i < u; i++) adjptr[pairs[i] / ng + 1]++;
  for (csub_index g = 0; g < ng; g++) adjptr[g + 1] += adjptr[g];
  for (csub_index g = 0; g < ng; g++) group_range(m, g, &gfirst[g], &gcnt[g]);

  /* column counts: every unknown of group g has the rows of all adjacent groups */
  m->colptr = calloc((size_t)m->n + 1, sizeof *m->colptr);
  if (!m->colptr) goto fail;
  for (csub_index g = 0; g < ng; g++) {
    csub_index rows = 0;
    for (csub_index k = adjptr[g]; k < adjptr[g + 1]; k++) rows += gcnt[pairs[k] % ng];
    for (csub_index j = 0; j < gcnt[g]; j++) m->colptr[gfirst[g] + j + 1] = rows;
  }
  for (csub_index c = 0; c < m->n; c++) m->colptr[c + 1] += m->colptr[c];
  m->nnz = m->colptr[m->n];
  if (m->nnz > 2147483647) {
    rc = CSUB_ERROR(m->ctx, CSUB_ERANGE, "fe: %lld nonzeros exceed the 32-bit scatter map",
                    (long long)m->nnz);
    goto fail;
  }
  m->rowind = malloc((size_t)m->nnz * sizeof *m->rowind);
  if (!m->rowind) goto fail;
  /* adjacent groups are sorted, and group ranges increase with g, so rows come sorted */
  for (csub_index g = 0; g < ng; g++)
    for (csub_index j = 0; j < gcnt[g]; j++) {
      csub_index pos = m->colptr[gfirst[g] + j];
      for (csub_index k = adjptr[g]; k < adjptr[g + 1]; k++) {
        csub_index h = pairs[k] % ng;
        for (csub_index r = 0; r < gcnt[h]; r++) m->rowind[pos++] = gfirst[h] + r;
      }
    }
  rc = CSUB_OK;
fail:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: sparse pattern");
  if (rc) {
    free(m->colptr);
    free(m->rowind);
    m->colptr = m->rowind = NULL;
  }
  free(pairs);
  free(adjptr);
  free(gfirst);
  free(gcnt);
  return rc;
}

static int build_element_maps(csub_fe_model *m)
{
  const int ne = m->ne;
  const size_t ne2 = (size_t)ne * ne;
  m->edof = malloc((size_t)m->n_elem * ne * sizeof *m->edof);
  m->eslave = calloc((size_t)m->n_elem, 1);
  m->emap = malloc((size_t)m->n_elem * ne2 * sizeof *m->emap);
  if (!m->edof || !m->eslave || !m->emap)
    return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: element maps (%lld elements)",
                      (long long)m->n_elem);
  for (csub_index e = 0; e < m->n_elem; e++) {
    csub_index *ed = &m->edof[(size_t)ne * e];
    for (int a = 0; a < m->npe; a++) {
      csub_index node = m->conn[m->npe * e + a];
      csub_index p = node;
      if (m->master[node] >= 0) {
        p = m->n_nodes + m->master[node];
        m->eslave[e] = 1;
      }
      for (int k = 0; k < 6; k++) ed[6 * a + k] = m->pdof[6 * p + k];
    }
    for (int s = 0; s < m->nst; s++) ed[6 * m->npe + s] = m->sdof[e * m->nst + s];
    int *map = &m->emap[ne2 * e];
    for (int b = 0; b < ne; b++)
      for (int a = 0; a < ne; a++) {
        csub_index pos = -1;
        if (ed[a] >= 0 && ed[b] >= 0) {
          pos = pattern_find(m, ed[a], ed[b]);
          if (pos < 0) return CSUB_ERROR(m->ctx, CSUB_EINTERNAL, "fe: pattern misses an entry");
        }
        map[(size_t)b * ne + a] = (int)pos;
      }
  }
  return CSUB_OK;
}

static int alloc_workspaces(csub_fe_model *m)
{
  const size_t ne = (size_t)m->ne;
  m->wX = malloc(3 * (size_t)m->npe * sizeof *m->wX);
  m->wz = malloc(ne * sizeof *m->wz);
  m->wf = malloc(ne * sizeof *m->wf);
  m->wA = malloc(ne * ne * sizeof *m->wA);
  m->wT = malloc(ne * ne * sizeof *m->wT);
  m->wtmp = malloc(((size_t)m->n + 1) * sizeof *m->wtmp);
  m->work = malloc(((size_t)m->kind->work_size + 1) * sizeof *m->work);
  m->p = calloc((size_t)m->n + 1, sizeof *m->p);
  if (!m->wX || !m->wz || !m->wf || !m->wA || !m->wT || !m->wtmp || !m->work || !m->p)
    return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: workspaces");
  return CSUB_OK;
}

/* Constant matrices: A_lin and the (consistent or lumped) mass, element by element. */
static int assemble_constant(csub_fe_model *m)
{
  for (csub_index e = 0; e < m->n_elem; e++) {
    fe_element_coords(m, e, m->wX);
    int rc = m->kind->linear(m->wX, &m->sec, m->wA, m->work);
    if (rc != CSUB_OK)
      return CSUB_ERROR(m->ctx, CSUB_EINPUT,
                        "fe: element %lld (%s) rejected its geometry "
                        "or section: %s",
                        (long long)e, m->kind->name, csub_strerror(rc));
    if (m->eslave[e]) fe_transform(m, e, 2, m->wA);
    fe_scatter_matrix(m, e, m->wA, m->Alin);
    rc = m->kind->mass(m->wX, &m->sec, m->lumped, m->wA, m->work);
    if (rc != CSUB_OK)
      return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: element %lld mass: %s", (long long)e,
                        csub_strerror(rc));
    if (m->eslave[e]) fe_transform(m, e, 2, m->wA);
    fe_scatter_matrix(m, e, m->wA, m->M);
  }
  return CSUB_OK;
}

/* Point masses and nodal loads; on a slave node they act through Tᵀ(.)T on its
 * reference node. Uses a fake one-node "element" transform on a 6x6 block. */
static void point_block(const csub_fe_model *m, csub_index point, csub_real *Mb, csub_real *fb,
                        csub_index *dof)
{
  csub_index p = point;
  if (point < m->n_nodes && m->master[point] >= 0) {
    csub_real S[3][3];
    slave_S(m, point, S);
    p = m->n_nodes + m->master[point];
    if (Mb) { /* Mb <- Tᵀ Mb T, with T = [I S; 0 I] */
      for (int j = 0; j < 3; j++)
        for (int r = 0; r < 6; r++)
          Mb[(3 + j) * 6 + r] +=
              S[0][j] * Mb[0 * 6 + r] + S[1][j] * Mb[1 * 6 + r] + S[2][j] * Mb[2 * 6 + r];
      for (int c = 0; c < 6; c++)
        for (int j = 0; j < 3; j++)
          Mb[c * 6 + 3 + j] +=
              S[0][j] * Mb[c * 6] + S[1][j] * Mb[c * 6 + 1] + S[2][j] * Mb[c * 6 + 2];
    }
    if (fb)
      for (int j = 0; j < 3; j++) fb[3 + j] += S[0][j] * fb[0] + S[1][j] * fb[1] + S[2][j] * fb[2];
  }
  for (int k = 0; k < 6; k++) dof[k] = m->pdof[6 * p + k];
}

static void assemble_points(csub_fe_model *m)
{
  csub_real Mb[36], fb[6];
  csub_index dof[6];
  for (csub_index i = 0; i < m->n_pm; i++) {
    memset(Mb, 0, sizeof Mb);
    for (int k = 0; k < 3; k++) {
      Mb[k * 7] = m->pm[i].mass;
      Mb[(k + 3) * 7] = m->pm[i].inertia[k];
    }
    point_block(m, m->pm[i].point, Mb, NULL, dof);
    for (int c = 0; c < 6; c++)
      for (int r = 0; r < 6; r++)
        if (dof[r] >= 0 && dof[c] >= 0 && Mb[c * 6 + r] != 0.0)
          m->M[pattern_find(m, dof[r], dof[c])] += Mb[c * 6 + r];
  }
  const csub_index np = m->n_nodes + m->n_ref;
  for (csub_index p = 0; p < np; p++) {
    memcpy(fb, p < m->n_nodes ? &m->nload[6 * p] : m->ref[p - m->n_nodes].load, sizeof fb);
    point_block(m, p, NULL, fb, dof);
    for (int k = 0; k < 6; k++)
      if (dof[k] >= 0) m->p[dof[k]] += fb[k];
  }
}

int csub_fe_model_finalize(csub_fe_model *m)
{
  if (!m) return CSUB_EINVAL;
  if (m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model already finalized");
  int rc;
  if ((rc = number_unknowns(m)) || (rc = build_pattern(m))) return rc;
  /* hand the pattern to csub_sparse matrices: they own it from here on */
  rc = csub_sparse_create_csc(m->ctx, m->n, m->n, m->colptr, m->rowind, NULL, &m->Alin_s);
  free(m->colptr);
  free(m->rowind);
  m->colptr = m->rowind = NULL;
  if (rc) return rc;
  if ((rc = csub_sparse_create_like(m->ctx, m->Alin_s, &m->M_s))) return rc;
  m->colptr = m->Alin_s->colptr;
  m->rowind = m->Alin_s->rowind;
  m->Alin = m->Alin_s->values;
  m->M = m->M_s->values;
  if ((rc = build_element_maps(m)) || (rc = alloc_workspaces(m)) || (rc = assemble_constant(m)))
    return rc;
  assemble_points(m);
  /* A_lin's nonzeros as their own matrix for the products of every residual */
  if ((rc = csub_sparse_create_nonzeros(m->ctx, m->Alin_s, &m->Alin_nz))) return rc;
  m->finalized = 1;
  csub_log(m->ctx, 2, "fe: unknowns = %lld, nnz = %lld, elements = %lld, rigid_sections = %lld",
           (long long)m->n, (long long)m->nnz, (long long)m->n_elem, (long long)m->n_ref);
  return CSUB_OK;
}
