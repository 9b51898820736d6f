/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of the finite-element model (dof manager, pattern, workspaces). */
#ifndef CSUB_FE_MODEL_H
#define CSUB_FE_MODEL_H

#include "corosub/fe.h"
#include "fe/element.h"

typedef struct fe_point_mass {
  csub_index point;
  csub_real mass, inertia[3];
} fe_point_mass;

typedef struct fe_ref_node {
  csub_real X[3];
  unsigned fixed;    /* clamped dof bits */
  csub_real load[6]; /* nodal load, global axes */
} fe_ref_node;

struct csub_fe_model {
  csub_context *ctx;
  const csub_element_kind *kind;
  csub_element_section sec;
  int npe, ne, nst; /* nodes per element, element unknowns, stress per element */

  csub_index n_nodes, n_elem, n_ref, cap_ref;
  csub_real *X;         /* n_nodes x 3 */
  csub_index *conn;     /* n_elem x npe */
  fe_ref_node *ref;     /* n_ref reference nodes */
  csub_index *master;   /* n_nodes: reference index of the rigid section or -1 */
  unsigned char *fixed; /* n_nodes: clamped dof bits */

  fe_point_mass *pm;
  csub_index n_pm, cap_pm;
  csub_real *nload;  /* n_nodes x 6 nodal loads, global axes */
  csub_real *fpress; /* n_elem follower pressures [Pa] (NULL: none) */

  int lumped;                        /* csub_fe_mass_kind: 1 = lumped element mass */
  csub_factor_backend factorization; /* of static solves, modes, buckling [AUTO] */
  int finalized;
  /* ---- after finalize */
  csub_index n; /* unknowns */
  csub_fe_counts counts;
  csub_index *pdof;      /* (n_nodes + n_ref) x 6 -> z index, -1 eliminated, -2 slave */
  csub_index *sdof;      /* n_elem x nst -> z index */
  csub_index *edof;      /* n_elem x ne: element reduced dofs (master's for slave nodes), -1 none */
  unsigned char *eslave; /* n_elem: element has slave nodes (needs the transform) */
  csub_index nnz;
  csub_index *colptr, *rowind;
  int *emap;                 /* n_elem x ne x ne positions in values (-1 skipped), column-major */
  csub_sparse *Alin_s, *M_s; /* own the pattern (colptr/rowind point into Alin_s) */
  csub_real *Alin, *M;       /* their values */
  csub_sparse *Alin_nz;      /* A_lin's nonzeros only, for products: the mixed pattern holds the
                           membrane uu and stress-stress blocks A_lin leaves empty */
  csub_real *p;              /* n load vector */
  /* workspaces (sized at finalize) */
  csub_real *wX, *wz, *wA, *wf, *wT, *wtmp, *work;
  /* csub_fe_set_threads: the second half of the element loop on a worker, with its own
   * workspaces and outputs (K2: nnz values, f2: n), added after the join */
  struct csub_worker *worker;
  csub_real *w2X, *w2z, *w2A, *w2f, *w2work, *K2, *f2;
};

/** Create with an element family given by pointer (tests loop over kinds this way). */
int csub_fe_model_create_kind(csub_context *ctx, csub_index n_nodes, const csub_real *X,
                              csub_index n_elem, int nodes_per_elem, const csub_index *conn,
                              const csub_element_kind *kind, const csub_fe_section *section,
                              csub_fe_model **out);

/* Internals shared between files of the room. */
void fe_gather(const csub_fe_model *m, csub_index e, const csub_real *z, csub_real *ze);
void fe_element_coords(const csub_fe_model *m, csub_index e, csub_real *Xe);
/** Rigid-section transform of element e: mode 0 x <- T x, 1 x <- Tᵀx, 2 A <- TᵀAT. */
void fe_transform(const csub_fe_model *m, csub_index e, int mode, csub_real *x);
/** Add a (transformed) element matrix into pattern values V. */
void fe_scatter_matrix(const csub_fe_model *m, csub_index e, const csub_real *Ae, csub_real *V);
/** y = A_lin x (its nonzeros only). */
void fe_matvec_lin(const csub_fe_model *m, const csub_real *x, csub_real *y);
/** y = A x for values A in the model's pattern (symmetric storage of both triangles). */
void fe_matvec(const csub_fe_model *m, const csub_real *A, const csub_real *x, csub_real *y);
/** f += alpha * follower pressure forces at state z (z NULL: reference geometry). */
void fe_follower_force_add(csub_fe_model *m, const csub_real *z, csub_real alpha, csub_real *f);
/** V += alpha * load stiffness ∂f_follower/∂z at z (z NULL: reference geometry). */
void fe_load_stiffness_add(csub_fe_model *m, const csub_real *z, csub_real alpha, csub_real *V);
/** A1(z) values into V (zeroed first). */
int fe_cubic_values(csub_fe_model *m, const csub_real *z, csub_real *V);

#endif
