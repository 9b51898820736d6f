/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Assembly of f_int = A_lin z + ½A1(z)z, K = A_lin + A1(z), W(z) (seed Eqs. 12–15), accessors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/worker.h"
#include "fe/fe_worker.h"
#include "fe/model.h"

static int check_ready(const csub_fe_model *m)
{
  if (!m) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  return CSUB_OK;
}

static int all_finite(const csub_real *x, csub_index n)
{
  for (csub_index i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

/* Elements [e0, e1) with one set of workspaces: A1(z_e) into K (if K) and ½A1(z_e)z_e into
 * f (if f). A refused element is reported by the caller (*bad, rc). */
typedef struct cubic_range {
  csub_fe_model *m;
  const csub_real *z;
  csub_real *K, *f;
  csub_index e0, e1, bad;
  csub_real *wX, *wz, *wA, *wf, *work;
} cubic_range;

static int cubic_range_run(void *arg)
{
  cubic_range *c = arg;
  csub_fe_model *m = c->m;
  const int ne = m->ne;
  for (csub_index e = c->e0; e < c->e1; e++) {
    fe_element_coords(m, e, c->wX);
    fe_gather(m, e, c->z, c->wz);
    int rc =
        m->kind->cubic(c->wX, &m->sec, c->wz, c->K ? c->wA : NULL, c->f ? c->wf : NULL, c->work);
    if (rc != CSUB_OK) {
      c->bad = e;
      return rc;
    }
    if (c->K) {
      if (m->eslave[e]) fe_transform(m, e, 2, c->wA);
      fe_scatter_matrix(m, e, c->wA, c->K);
    }
    if (c->f) {
      if (m->eslave[e]) fe_transform(m, e, 1, c->wf);
      const csub_index *ed = &m->edof[(size_t)ne * e];
      for (int a = 0; a < ne; a++)
        if (ed[a] >= 0) c->f[ed[a]] += c->wf[a];
    }
  }
  return CSUB_OK;
}

/* Loop over elements (seed Eqs. 13, 15). With a worker (csub_fe_set_threads) the second
 * half of the elements goes to it, into K2/f2, which are then added: the sum does not
 * depend on the timing. */
static int cubic_loop(csub_fe_model *m, const csub_real *z, csub_real *K, csub_real *f)
{
  csub_index half = m->worker ? m->n_elem / 2 : m->n_elem;
  cubic_range a = {m, z, K, f, 0, half, -1, m->wX, m->wz, m->wA, m->wf, m->work};
  cubic_range b = {m,  z,      K ? m->K2 : NULL, f ? m->f2 : NULL, half,   m->n_elem,
                   -1, m->w2X, m->w2z,           m->w2A,           m->w2f, m->w2work};
  if (m->worker) {
    if (K) memset(m->K2, 0, (size_t)m->nnz * sizeof *m->K2);
    if (f) memset(m->f2, 0, (size_t)m->n * sizeof *m->f2);
    csub_worker_start(m->worker, cubic_range_run, &b);
  }
  int rc = cubic_range_run(&a);
  int rc_b = m->worker ? csub_worker_wait(m->worker) : CSUB_OK;
  csub_index bad = a.bad;
  if (rc == CSUB_OK && rc_b != CSUB_OK) rc = rc_b, bad = b.bad;
  if (rc != CSUB_OK)
    return CSUB_ERROR(m->ctx, CSUB_ERECOVERABLE, "fe: element %lld refused the state (%s)",
                      (long long)bad, csub_strerror(rc));
  if (m->worker) {
    if (K)
      for (csub_index k = 0; k < m->nnz; k++) K[k] += m->K2[k];
    if (f)
      for (csub_index i = 0; i < m->n; i++) f[i] += m->f2[i];
  }
  return CSUB_OK;
}

struct csub_worker *csub_fe_worker(const csub_fe_model *m) { return m ? m->worker : NULL; }

int csub_fe_set_threads(csub_fe_model *m, int threads)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (threads < 2 || m->worker || m->n_elem < 2) return CSUB_OK;
  const size_t ne = (size_t)m->ne;
  m->w2X = malloc(3 * (size_t)m->npe * sizeof *m->w2X);
  m->w2z = malloc(ne * sizeof *m->w2z);
  m->w2f = malloc(ne * sizeof *m->w2f);
  m->w2A = malloc(ne * ne * sizeof *m->w2A);
  m->w2work = malloc(((size_t)m->kind->work_size + 1) * sizeof *m->w2work);
  m->K2 = malloc(((size_t)m->nnz + 1) * sizeof *m->K2);
  m->f2 = malloc(((size_t)m->n + 1) * sizeof *m->f2);
  if (!m->w2X || !m->w2z || !m->w2f || !m->w2A || !m->w2work || !m->K2 || !m->f2)
    return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: second element-loop workspaces");
  rc = csub_worker_create(&m->worker);
  return rc == CSUB_ENOMEM ? CSUB_ERROR(m->ctx, rc, "fe: worker thread") : CSUB_OK;
}

int csub_fe_internal_force(csub_fe_model *m, const csub_real *z, csub_real *f)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!z || !f) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL vector");
  if (!all_finite(z, m->n)) return CSUB_ERROR(m->ctx, CSUB_ERECOVERABLE, "fe: non-finite state");
  fe_matvec_lin(m, z, f);
  return cubic_loop(m, z, NULL, f);
}

static int check_matrix(const csub_fe_model *m, const csub_sparse *A)
{
  if (!A) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL matrix");
  if (A->ncols != m->n || A->nnz != m->nnz)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL,
                      "fe: matrix does not have the model's pattern "
                      "(make it with csub_fe_matrix_create)");
  return CSUB_OK;
}

int csub_fe_matrix_create(const csub_fe_model *m, csub_sparse **out)
{
  int rc = check_ready(m);
  if (rc) return rc;
  return csub_sparse_create_like(m->ctx, m->Alin_s, out);
}

int csub_fe_tangent_values(csub_fe_model *m, const csub_real *z, csub_real *K)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!z || !K) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL argument");
  if (!all_finite(z, m->n)) return CSUB_ERROR(m->ctx, CSUB_ERECOVERABLE, "fe: non-finite state");
  memcpy(K, m->Alin, (size_t)m->nnz * sizeof *K);
  return cubic_loop(m, z, K, NULL);
}

int csub_fe_tangent(csub_fe_model *m, const csub_real *z, csub_sparse *K)
{
  int rc = check_ready(m);
  if (rc || (rc = check_matrix(m, K))) return rc;
  return csub_fe_tangent_values(m, z, K->values);
}

int fe_cubic_values(csub_fe_model *m, const csub_real *z, csub_real *V)
{
  memset(V, 0, (size_t)m->nnz * sizeof *V);
  return cubic_loop(m, z, V, NULL);
}

int csub_fe_cubic_matrix(csub_fe_model *m, const csub_real *z, csub_sparse *A1)
{
  int rc = check_ready(m);
  if (rc || (rc = check_matrix(m, A1))) return rc;
  if (!z) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL state");
  return fe_cubic_values(m, z, A1->values);
}

int csub_fe_linear_matrix(const csub_fe_model *m, csub_sparse *K)
{
  int rc = check_ready(m);
  if (rc || (rc = check_matrix(m, K))) return rc;
  memcpy(K->values, m->Alin, (size_t)m->nnz * sizeof *K->values);
  return CSUB_OK;
}

int csub_fe_mass(const csub_fe_model *m, csub_sparse *M)
{
  int rc = check_ready(m);
  if (rc || (rc = check_matrix(m, M))) return rc;
  memcpy(M->values, m->M, (size_t)m->nnz * sizeof *M->values);
  return CSUB_OK;
}

/* W = ½ z·A_lin z + ⅙ z·A1(z)z = ½ z·A_lin z + ⅓ z·f3 with f3 = ½A1(z)z (seed Eq. 12). */
int csub_fe_energy(csub_fe_model *m, const csub_real *z, csub_real *W)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!z || !W) return CSUB_EINVAL;
  csub_real *y = m->wtmp;
  fe_matvec_lin(m, z, y);
  csub_real w2 = 0, w3 = 0;
  for (csub_index i = 0; i < m->n; i++) w2 += z[i] * y[i];
  memset(y, 0, (size_t)m->n * sizeof *y);
  if ((rc = cubic_loop(m, z, NULL, y))) return rc;
  for (csub_index i = 0; i < m->n; i++) w3 += z[i] * y[i];
  *W = 0.5 * w2 + w3 / 3.0;
  return CSUB_OK;
}

csub_real csub_fe_point_value(const csub_fe_model *m, const csub_real *z, csub_index point, int dof)
{
  if (!m || !m->finalized || !z || point < 0 || point >= m->n_nodes + m->n_ref || dof < 0 ||
      dof > 5)
    return 0.0;
  if (point < m->n_nodes && m->master[point] >= 0) {
    csub_index r = m->n_nodes + m->master[point];
    csub_real v[6];
    for (int k = 0; k < 6; k++) v[k] = m->pdof[6 * r + k] >= 0 ? z[m->pdof[6 * r + k]] : 0.0;
    if (dof >= 3) return v[dof];
    const csub_real *Xr = m->ref[m->master[point]].X, *Xi = &m->X[3 * point];
    csub_real d[3] = {Xi[0] - Xr[0], Xi[1] - Xr[1], Xi[2] - Xr[2]};
    csub_real c[3] = {v[4] * d[2] - v[5] * d[1], v[5] * d[0] - v[3] * d[2],
                      v[3] * d[1] - v[4] * d[0]}; /* θ × d */
    return v[dof] + c[dof];
  }
  csub_index i = m->pdof[6 * point + dof];
  return i >= 0 ? z[i] : 0.0;
}

int csub_fe_expand(const csub_fe_model *m, const csub_real *z, csub_real *u)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!z || !u) return CSUB_EINVAL;
  for (csub_index p = 0; p < m->n_nodes + m->n_ref; p++)
    for (int k = 0; k < 6; k++) u[6 * p + k] = csub_fe_point_value(m, z, p, k);
  return CSUB_OK;
}

int csub_fe_n_outputs(const csub_fe_model *m) { return m ? m->kind->n_output : 0; }

const char *csub_fe_output_name(const csub_fe_model *m, int i)
{
  if (!m || i < 0 || i >= m->kind->n_output || !m->kind->output_names) return NULL;
  return m->kind->output_names[i];
}

int csub_fe_element_output(csub_fe_model *m, const csub_real *z, csub_real *out)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!z || !out) return CSUB_EINVAL;
  if (!m->kind->output || m->kind->n_output <= 0)
    return CSUB_ERROR(m->ctx, CSUB_EUNAVAIL, "fe: %s has no output fields", m->kind->name);
  for (csub_index e = 0; e < m->n_elem; e++) {
    fe_element_coords(m, e, m->wX);
    fe_gather(m, e, z, m->wz);
    rc = m->kind->output(m->wX, &m->sec, m->wz, &out[(size_t)e * m->kind->n_output], m->work);
    if (rc) return CSUB_ERROR(m->ctx, rc, "fe: output of element %lld", (long long)e);
  }
  return CSUB_OK;
}

int csub_fe_element_axes(const csub_fe_model *m, csub_index e, csub_real axes[9])
{
  if (!m || !axes || e < 0 || e >= m->n_elem) return CSUB_EINVAL;
  if (!m->kind->axes) return CSUB_EUNAVAIL;
  csub_real X[3 * 8];
  if (m->kind->n_nodes > 8) return CSUB_EUNAVAIL;
  fe_element_coords(m, e, X);
  return m->kind->axes(X, axes);
}

/* ------------------------------------------------------------ accessors */

csub_index csub_fe_n_nodes(const csub_fe_model *m) { return m ? m->n_nodes : 0; }
csub_index csub_fe_n_elements(const csub_fe_model *m) { return m ? m->n_elem : 0; }
csub_index csub_fe_n_points(const csub_fe_model *m) { return m ? m->n_nodes + m->n_ref : 0; }
csub_index csub_fe_n_unknowns(const csub_fe_model *m) { return m && m->finalized ? m->n : 0; }

int csub_fe_counts_get(const csub_fe_model *m, csub_fe_counts *c)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!c) return CSUB_EINVAL;
  *c = m->counts;
  return CSUB_OK;
}

csub_index csub_fe_dof_index(const csub_fe_model *m, csub_index point, int dof)
{
  if (!m || !m->finalized || point < 0 || point >= m->n_nodes + m->n_ref || dof < 0 || dof > 5)
    return CSUB_FE_ELIMINATED;
  return m->pdof[6 * point + dof];
}

csub_index csub_fe_stress_index(const csub_fe_model *m, csub_index e, int k)
{
  if (!m || !m->finalized || e < 0 || e >= m->n_elem || k < 0 || k >= m->nst) return -1;
  return m->sdof[e * m->nst + k];
}

int csub_fe_point_coords(const csub_fe_model *m, csub_index point, csub_real X[3])
{
  if (!m || !X || point < 0 || point >= m->n_nodes + m->n_ref) return CSUB_EINVAL;
  memcpy(X, point < m->n_nodes ? &m->X[3 * point] : m->ref[point - m->n_nodes].X, 3 * sizeof *X);
  return CSUB_OK;
}

int csub_fe_load_vector(const csub_fe_model *m, csub_real *p)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (!p) return CSUB_EINVAL;
  memcpy(p, m->p, (size_t)m->n * sizeof *p);
  return CSUB_OK;
}

int csub_fe_pattern(const csub_fe_model *m, csub_index *nnz, const csub_index **colptr,
                    const csub_index **rowind)
{
  int rc = check_ready(m);
  if (rc) return rc;
  if (nnz) *nnz = m->nnz;
  if (colptr) *colptr = m->colptr;
  if (rowind) *rowind = m->rowind;
  return CSUB_OK;
}
