/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Model creation and the collection of constraints, rigid sections, masses and loads. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/worker.h"
#include "fe/model.h"

static void section_copy(csub_element_section *dst, const csub_fe_section *src)
{
  memset(dst, 0, sizeof *dst);
  dst->young = src->young;
  dst->poisson = src->poisson;
  dst->density = src->density;
  dst->thickness = src->thickness;
  dst->drill_factor = src->drill_factor;
  dst->area = src->area;
  dst->iy = src->iy;
  dst->iz = src->iz;
  dst->torsion_j = src->torsion_j;
  dst->shear_area_y = src->shear_area_y;
  dst->shear_area_z = src->shear_area_z;
  memcpy(dst->orientation, src->orientation, sizeof dst->orientation);
}

int csub_fe_model_create_kind(csub_context *ctx, csub_index n_nodes, const csub_real *X,
                              csub_index n_elem, int nodes_per_elem, const csub_index *conn,
                              const csub_element_kind *kind, const csub_fe_section *section,
                              csub_fe_model **out)
{
  if (!out) return CSUB_ERROR(ctx, CSUB_EINVAL, "fe: NULL output pointer");
  *out = NULL;
  if (!X || !conn || !kind || !section || n_nodes <= 0 || n_elem <= 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "fe: NULL or empty mesh, kind or section");
  if (nodes_per_elem != kind->n_nodes)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "fe: element family %s has %d nodes, mesh has %d",
                      kind->name, kind->n_nodes, nodes_per_elem);
  for (csub_index i = 0; i < n_elem * nodes_per_elem; i++)
    if (conn[i] < 0 || conn[i] >= n_nodes)
      return CSUB_ERROR(ctx, CSUB_EINPUT, "fe: element %lld refers to node %lld (of %lld)",
                        (long long)(i / nodes_per_elem), (long long)conn[i], (long long)n_nodes);
  for (csub_index i = 0; i < 3 * n_nodes; i++)
    if (!isfinite(X[i]))
      return CSUB_ERROR(ctx, CSUB_EINPUT, "fe: node %lld has a non-finite coordinate",
                        (long long)(i / 3));

  csub_fe_model *m = calloc(1, sizeof *m);
  if (!m) return CSUB_ERROR(ctx, CSUB_ENOMEM, "fe: model");
  m->ctx = ctx;
  m->kind = kind;
  section_copy(&m->sec, section);
  m->npe = kind->n_nodes;
  m->nst = kind->n_stress;
  m->ne = 6 * kind->n_nodes + kind->n_stress;
  m->n_nodes = n_nodes;
  m->n_elem = n_elem;
  m->X = malloc((size_t)(3 * n_nodes) * sizeof *m->X);
  m->conn = malloc((size_t)(n_elem * nodes_per_elem) * sizeof *m->conn);
  m->master = malloc((size_t)n_nodes * sizeof *m->master);
  m->fixed = calloc((size_t)n_nodes, 1);
  m->nload = calloc((size_t)(6 * n_nodes), sizeof *m->nload);
  if (!m->X || !m->conn || !m->master || !m->fixed || !m->nload) goto fail;
  memcpy(m->X, X, (size_t)(3 * n_nodes) * sizeof *m->X);
  memcpy(m->conn, conn, (size_t)(n_elem * nodes_per_elem) * sizeof *m->conn);
  for (csub_index i = 0; i < n_nodes; i++) m->master[i] = -1;
  *out = m;
  return CSUB_OK;
fail:
  csub_fe_model_free(&m);
  return CSUB_ERROR(ctx, CSUB_ENOMEM, "fe: model of %lld nodes", (long long)n_nodes);
}

void csub_fe_model_free(csub_fe_model **model)
{
  if (!model || !*model) return;
  csub_fe_model *m = *model;
  free(m->X);
  free(m->conn);
  free(m->ref);
  free(m->master);
  free(m->fixed);
  free(m->pm);
  free(m->nload);
  free(m->fpress);
  free(m->pdof);
  free(m->sdof);
  free(m->edof);
  free(m->eslave);
  free(m->emap);
  csub_sparse_free(&m->Alin_s);
  csub_sparse_free(&m->M_s);
  csub_sparse_free(&m->Alin_nz);
  free(m->p);
  free(m->wX);
  free(m->wz);
  free(m->wA);
  free(m->wf);
  free(m->wT);
  free(m->wtmp);
  free(m->work);
  csub_worker_free(&m->worker);
  free(m->w2X);
  free(m->w2z);
  free(m->w2A);
  free(m->w2f);
  free(m->w2work);
  free(m->K2);
  free(m->f2);
  free(m);
  *model = NULL;
}

static int check_open(csub_fe_model *m)
{
  if (!m) return CSUB_EINVAL;
  if (m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model already finalized");
  return CSUB_OK;
}

static int check_points(csub_fe_model *m, const csub_index *pts, csub_index n)
{
  if (!pts && n > 0) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL point list");
  for (csub_index i = 0; i < n; i++)
    if (pts[i] < 0 || pts[i] >= m->n_nodes + m->n_ref)
      return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: point %lld out of range (0..%lld)",
                        (long long)pts[i], (long long)(m->n_nodes + m->n_ref - 1));
  return CSUB_OK;
}

int csub_fe_add_rigid_section(csub_fe_model *m, const csub_index *nodes, csub_index n,
                              const csub_real X_ref[3], csub_index *point)
{
  int rc = check_open(m);
  if (rc) return rc;
  if (!nodes || n <= 0 || !X_ref)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: rigid section needs nodes and a reference point");
  for (csub_index i = 0; i < n; i++) {
    if (nodes[i] < 0 || nodes[i] >= m->n_nodes)
      return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: rigid section node %lld is not a mesh node",
                        (long long)nodes[i]);
    if (m->master[nodes[i]] >= 0)
      return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: node %lld already belongs to rigid section %lld",
                        (long long)nodes[i], (long long)m->master[nodes[i]]);
  }
  if (m->n_ref == m->cap_ref) {
    csub_index cap = m->cap_ref ? 2 * m->cap_ref : 4;
    fe_ref_node *r = realloc(m->ref, (size_t)cap * sizeof *r);
    if (!r) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: rigid sections");
    m->ref = r;
    m->cap_ref = cap;
  }
  fe_ref_node *r = &m->ref[m->n_ref];
  memset(r, 0, sizeof *r);
  memcpy(r->X, X_ref, sizeof r->X);
  for (csub_index i = 0; i < n; i++) m->master[nodes[i]] = m->n_ref;
  if (point) *point = m->n_nodes + m->n_ref;
  m->n_ref++;
  return CSUB_OK;
}

int csub_fe_clamp(csub_fe_model *m, const csub_index *pts, csub_index n, unsigned dofs)
{
  int rc = check_open(m);
  if (rc || (rc = check_points(m, pts, n))) return rc;
  dofs &= CSUB_FE_ALL;
  for (csub_index i = 0; i < n; i++) {
    if (pts[i] < m->n_nodes)
      m->fixed[pts[i]] |= (unsigned char)dofs;
    else
      m->ref[pts[i] - m->n_nodes].fixed |= dofs;
  }
  return CSUB_OK;
}

int csub_fe_symmetry_plane(csub_fe_model *m, const csub_index *pts, csub_index n, int normal_axis)
{
  if (!m) return CSUB_EINVAL;
  if (normal_axis < 0 || normal_axis > 2)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: symmetry normal axis %d not in 0..2", normal_axis);
  /* mirror symmetry: normal displacement and the rotations about the two
   * in-plane axes vanish; the rotation about the normal is free */
  unsigned bits = (1u << normal_axis) | (CSUB_FE_ALL & ~(7u | (8u << normal_axis)));
  return csub_fe_clamp(m, pts, n, bits);
}

int csub_fe_add_point_mass(csub_fe_model *m, csub_index point, csub_real mass,
                           const csub_real inertia[3])
{
  int rc = check_open(m);
  if (rc || (rc = check_points(m, &point, 1))) return rc;
  if (!(mass >= 0) || (inertia && !(inertia[0] >= 0 && inertia[1] >= 0 && inertia[2] >= 0)))
    return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: point mass and inertia must be >= 0");
  if (m->n_pm == m->cap_pm) {
    csub_index cap = m->cap_pm ? 2 * m->cap_pm : 4;
    fe_point_mass *p = realloc(m->pm, (size_t)cap * sizeof *p);
    if (!p) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: point masses");
    m->pm = p;
    m->cap_pm = cap;
  }
  fe_point_mass *p = &m->pm[m->n_pm++];
  p->point = point;
  p->mass = mass;
  for (int k = 0; k < 3; k++) p->inertia[k] = inertia ? inertia[k] : 0.0;
  return CSUB_OK;
}

int csub_fe_set_mass_kind(csub_fe_model *m, csub_fe_mass_kind kind)
{
  int rc = check_open(m);
  if (rc) return rc;
  if (kind != CSUB_FE_MASS_CONSISTENT && kind != CSUB_FE_MASS_LUMPED)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: unknown mass kind %d", (int)kind);
  m->lumped = kind == CSUB_FE_MASS_LUMPED;
  return CSUB_OK;
}

int csub_fe_set_factorization(csub_fe_model *m, csub_factor_backend backend)
{
  if (!m) return CSUB_EINVAL;
  if ((int)backend < 0 || csub_factor_backend_name(backend) == NULL)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: unknown factorization backend %d", (int)backend);
  m->factorization = backend;
  return CSUB_OK;
}

csub_factor_backend csub_fe_factorization(const csub_fe_model *m)
{
  return m ? m->factorization : CSUB_FACTOR_AUTO;
}

static csub_real *point_load(csub_fe_model *m, csub_index point)
{
  return point < m->n_nodes ? &m->nload[6 * point] : m->ref[point - m->n_nodes].load;
}

int csub_fe_add_nodal_load(csub_fe_model *m, csub_index point, const csub_real load[6])
{
  return csub_fe_add_node_set_load(m, &point, 1, load);
}

int csub_fe_add_node_set_load(csub_fe_model *m, const csub_index *pts, csub_index n,
                              const csub_real per_node[6])
{
  int rc = check_open(m);
  if (rc || (rc = check_points(m, pts, n))) return rc;
  if (!per_node) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL load");
  for (int k = 0; k < 6; k++)
    if (!isfinite(per_node[k])) return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: non-finite load");
  for (csub_index i = 0; i < n; i++) {
    csub_real *l = point_load(m, pts[i]);
    for (int k = 0; k < 6; k++) l[k] += per_node[k];
  }
  return CSUB_OK;
}

/* Consistent loads of a uniform traction on a bilinear 4-node surface:
 * F_i = ∫ N_i q dA with dA = |x_ξ × x_η| dξ dη (2x2 Gauss, exact for the
 * flat quadrilateral). With normal_p != 0 the traction is p n, n the unit
 * normal x_ξ × x_η / |.|, so F_i = p ∫ N_i (x_ξ × x_η) dξ dη. */
static void quad_surface_load(const csub_fe_model *m, csub_index e, const csub_real *q,
                              csub_real pressure, int normal_p)
{
  static const csub_real xi[4] = {-1, 1, 1, -1}, eta[4] = {-1, -1, 1, 1};
  const csub_real g = 1.0 / sqrt(3.0);
  const csub_index *nd = &m->conn[4 * e];
  for (int gp = 0; gp < 4; gp++) {
    csub_real s = xi[gp] * g, t = eta[gp] * g, a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, N[4];
    for (int i = 0; i < 4; i++) {
      N[i] = 0.25 * (1 + xi[i] * s) * (1 + eta[i] * t);
      csub_real dns = 0.25 * xi[i] * (1 + eta[i] * t), dnt = 0.25 * eta[i] * (1 + xi[i] * s);
      for (int k = 0; k < 3; k++) {
        a[k] += dns * m->X[3 * nd[i] + k];
        b[k] += dnt * m->X[3 * nd[i] + k];
      }
    }
    csub_real c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0]};
    csub_real dA = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    for (int i = 0; i < 4; i++)
      for (int k = 0; k < 3; k++)
        m->nload[6 * nd[i] + k] += N[i] * (normal_p ? pressure * c[k] : q[k] * dA);
  }
}

static int surface_load(csub_fe_model *m, const csub_index *elems, csub_index n, const csub_real *q,
                        csub_real p, int normal_p)
{
  int rc = check_open(m);
  if (rc) return rc;
  if (m->npe != 4)
    return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: surface loads need 4-node shell elements");
  csub_index cnt = elems ? n : m->n_elem;
  for (csub_index i = 0; i < cnt; i++)
    if (elems && (elems[i] < 0 || elems[i] >= m->n_elem))
      return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: element %lld out of range", (long long)elems[i]);
  for (csub_index i = 0; i < cnt; i++) quad_surface_load(m, elems ? elems[i] : i, q, p, normal_p);
  return CSUB_OK;
}

int csub_fe_add_surface_traction(csub_fe_model *m, const csub_index *elems, csub_index n,
                                 const csub_real q[3])
{
  if (!m || !q) return CSUB_EINVAL;
  return surface_load(m, elems, n, q, 0.0, 0);
}

int csub_fe_add_pressure(csub_fe_model *m, const csub_index *elems, csub_index n, csub_real p)
{
  if (!m) return CSUB_EINVAL;
  return surface_load(m, elems, n, NULL, p, 1);
}

/* Follower pressure: its reference-geometry loads go into p like a dead pressure's;
 * the change with the deformation (and its load stiffness) is added by the studies. */
int csub_fe_add_follower_pressure(csub_fe_model *m, const csub_index *elems, csub_index n,
                                  csub_real p)
{
  if (!m) return CSUB_EINVAL;
  if (!isfinite(p)) return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: non-finite pressure");
  int rc = check_open(m);
  if (rc) return rc;
  if (m->npe != 4)
    return CSUB_ERROR(m->ctx, CSUB_EINPUT, "fe: surface loads need 4-node shell elements");
  if (!m->fpress && !(m->fpress = calloc((size_t)m->n_elem, sizeof *m->fpress)))
    return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: follower pressures");
  if ((rc = surface_load(m, elems, n, NULL, p, 1))) return rc;
  csub_index cnt = elems ? n : m->n_elem;
  for (csub_index i = 0; i < cnt; i++) m->fpress[elems ? elems[i] : i] += p;
  return CSUB_OK;
}
