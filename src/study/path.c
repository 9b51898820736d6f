/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`: the model's static equilibrium path (seed Figs. 2, 5-7) with path.csv,
 * VTU states, summary.json, the saved states C and D, checkpoints and resume; of the full
 * fe model or, with `reduction` other than full, of the reduced substructure. */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/path.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "study/study_impl.h"

enum { N_OUT = 8 }; /* tip ux uy uz rx ry rz, ovalization, its ring's x */
static const char *const out_names[N_OUT] = {"tip_ux_m",    "tip_uy_m",       "tip_uz_m",
                                             "tip_rx_rad",  "tip_ry_rad",     "tip_rz_rad",
                                             "ovalization", "ovalization_x_m"};
static const char state_magic[8] = {'C', 'S', 'U', 'B', 'Z', 'S', 'T', '1'};

/* Everything one tracing needs; workspaces sized at set-up. */
typedef struct ps_run {
  csub_context *ctx;
  const csub_model *model;
  csub_study_fe *s;
  const char *dir; /* NULL: in memory */
  const csub_study_path_options *opts;
  csub_study_path_result *res;
  csub_index n, n_points;
  csub_real *p, *u6, *u3;
  unsigned char *mask;
  csub_sparse *pattern;
  csub_index mon_point, mon_dof; /* monitor point and its dof index in z */
  int mon_comp;                  /* 0..2: component of the deflection */
  csub_real mon_sign;            /* sign of p along that component */
  csub_real load_ref;            /* N per unit λ */
  csub_real radius;
  csub_index n_rings, *ring_a, *ring_b; /* nodes at +R and −R along the load direction */
  csub_real *ring_x;
  csub_table *table;
  int vtu_every;
  /* states C and D */
  csub_real d_factor;
  csub_real *zc, *zd, *zlast, wlast;
  int have_last;
  long last_step;
  csub_real last_lambda;
  /* resume: the previous rows, copied when the restored point arrives */
  const char *resume_csv;
  long lim_step[16], bif_step[16];
  int n_lim_rows, n_bif_rows; /* critical points recovered from the old rows */
  int branch;                 /* 1: switch onto the secondary branch at the first bifurcation */
  csub_real first_ds;         /* arc length of the first step (the path room's units) */
  /* reduced model (reduction != full): the path unknowns x are the basis coordinates
   * without the frame's; s is the fe model the basis was built on (all interfaces free),
   * z = Ψq its expanded state */
  csub_reduced *red;
  csub_reduced_path *rp;
  csub_path_problem inner; /* the reduced problem: force, tangent, load */
  csub_index m;            /* path unknowns */
  csub_real *q, *xlast;    /* n coordinates, m: the x of the state in zx */
  int have_xlast;
  csub_real *zx; /* expanded state (N) */
  double wall0;  /* progress: the start of the tracing */
} ps_run;

static int cb_force(void *user, const csub_real *z, csub_real *f)
{
  ps_run *r = user;
  return csub_fe_internal_force(r->s->fe, z, f) ? CSUB_ERECOVERABLE : 0;
}

static int cb_tangent(void *user, const csub_real *z, csub_sparse *K)
{
  ps_run *r = user;
  return csub_fe_tangent_values(r->s->fe, z, K->values) ? CSUB_ERECOVERABLE : 0;
}

/* Reduced model: the reduced problem's force and tangent (q_frame = 0). */
static int cb_rforce(void *user, const csub_real *x, csub_real *f)
{
  ps_run *r = user;
  return r->inner.force(r->inner.user, x, f);
}

static int cb_rtangent(void *user, const csub_real *x, csub_sparse *K)
{
  ps_run *r = user;
  return r->inner.tangent(r->inner.user, x, K);
}

/* The fe state of path unknowns x: x itself (full model) or the expanded z = Ψq, with
 * the stresses condensed element by element for a CONDENSED basis (the state that model
 * represents) and for a SPLIT basis (stresses recovered from the displacements; the
 * model's own stresses are their projection on its stress space); the last expansion is kept (outputs and point callback share it). NULL
 * on failure. */
static const csub_real *full_state(ps_run *r, const csub_real *x)
{
  if (r->red == NULL) return x;
  if (r->have_xlast && memcmp(x, r->xlast, (size_t)r->m * sizeof *x) == 0) return r->zx;
  r->have_xlast = 0;
  if (csub_reduced_path_expand(r->rp, x, r->q)) return NULL;
  int rc = csub_reduced_stress_kind(r->red) != CSUB_STRESS_TIED
               ? csub_reduced_expand_condensed(r->ctx, r->red, r->s->fe, r->q, r->zx)
               : csub_reduced_expand(r->red, r->q, r->zx);
  if (rc) return NULL;
  memcpy(r->xlast, x, (size_t)r->m * sizeof *x);
  r->have_xlast = 1;
  return r->zx;
}

/* Named outputs: the monitor point's 6 values and the largest ovalization
 * ov_j = (D_j − 2R)/(2R), D_j the deformed distance of the ring's two nodes at ±R along
 * the load direction (the bending plane holds the axis and the load). Rigid motions of
 * the section leave D unchanged to first order; Brazier flattening makes it negative. */
static int cb_outputs(void *user, const csub_real *z, csub_real lambda, csub_real *v)
{
  (void)lambda;
  ps_run *r = user;
  if ((z = full_state(r, z)) == NULL) return CSUB_ERECOVERABLE;
  int rc = csub_fe_expand(r->s->fe, z, r->u6);
  if (rc) return CSUB_ERECOVERABLE;
  for (int k = 0; k < 6; k++) v[k] = r->u6[6 * r->mon_point + k];
  v[6] = v[7] = NAN;
  if (r->n_rings > 0) {
    const csub_real *X = csub_mesh_coordinates(r->s->mesh);
    const int c = r->mon_comp;
    csub_real best = 0;
    csub_index jbest = -1;
    for (csub_index j = 0; j < r->n_rings; j++) {
      csub_index a = r->ring_a[j], b = r->ring_b[j];
      csub_real d = (X[3 * a + c] + r->u6[6 * a + c]) - (X[3 * b + c] + r->u6[6 * b + c]);
      csub_real ov = (fabs(d) - 2 * r->radius) / (2 * r->radius);
      if (jbest < 0 || fabs(ov) > fabs(best)) {
        best = ov;
        jbest = j;
      }
    }
    v[6] = best;
    v[7] = r->ring_x[jbest];
  }
  return 0;
}

/* Ring pairs of a tube mesh: nodes where the load direction's coordinate is ±R and the
 * other transverse coordinate is 0, paired in ring order (the generator numbers ring by
 * ring). Nothing for other meshes. */
static int find_rings(ps_run *r)
{
  const csub_model_substructure *sub = &r->model->substructures[r->s->substructure];
  if (sub->mesh.kind != CSUB_MESH_TUBE || r->mon_comp == 0) return CSUB_OK;
  const csub_index nn = csub_mesh_n_nodes(r->s->mesh);
  const csub_real *X = csub_mesh_coordinates(r->s->mesh), R = sub->mesh.radius;
  const int c = r->mon_comp, o = 3 - c;
  r->radius = R;
  r->ring_a = malloc((size_t)nn * sizeof *r->ring_a);
  r->ring_b = malloc((size_t)nn * sizeof *r->ring_b);
  r->ring_x = malloc((size_t)nn * sizeof *r->ring_x);
  if (!r->ring_a || !r->ring_b || !r->ring_x) return CSUB_ENOMEM;
  csub_index na = 0, nb = 0;
  for (csub_index i = 0; i < nn; i++) {
    if (fabs(X[3 * i + o]) > 1e-9 * R) continue;
    if (X[3 * i + c] > 0)
      r->ring_a[na++] = i;
    else
      r->ring_b[nb++] = i;
  }
  if (na != nb) return CSUB_OK; /* e.g. a full tube with odd n_circ: no diameter pairs */
  for (csub_index j = 0; j < na; j++) {
    if (fabs(X[3 * r->ring_a[j]] - X[3 * r->ring_b[j]]) > 1e-9 * (1 + fabs(X[3 * r->ring_a[j]])))
      return CSUB_OK;
    r->ring_x[j] = X[3 * r->ring_a[j]];
  }
  r->n_rings = na;
  return CSUB_OK;
}

/* Monitor point: the first interface whose node has a free dof, else the mesh node with
 * the largest load; deflection component: its largest load component. */
static int find_monitor(ps_run *r)
{
  const csub_model_substructure *sub = &r->model->substructures[r->s->substructure];
  csub_fe_model *fe = r->s->fe;
  r->mon_point = -1;
  /* a reduced model's fe build has every interface free: its frame (interfaces[0]) is
   * held through q_frame = 0, so it is not the monitor */
  for (int i = r->red ? 1 : 0; i < sub->n_interfaces && r->mon_point < 0; i++) {
    csub_index pt = r->s->node_point[sub->interfaces[i].node_index];
    for (int d = 0; d < 6 && pt >= 0; d++)
      if (csub_fe_dof_index(fe, pt, d) >= 0) {
        r->mon_point = pt;
        break;
      }
  }
  if (r->mon_point < 0) { /* the mesh point with the largest load */
    csub_real best = -1;
    for (csub_index pt = 0; pt < csub_fe_n_points(fe); pt++)
      for (int d = 0; d < 3; d++) {
        csub_index k = csub_fe_dof_index(fe, pt, d);
        if (k >= 0 && fabs(r->p[k]) > best) {
          best = fabs(r->p[k]);
          r->mon_point = pt;
        }
      }
  }
  r->mon_dof = -1;
  csub_real best = 0;
  for (int d = 0; d < 3 && r->mon_point >= 0; d++) {
    csub_index k = csub_fe_dof_index(fe, r->mon_point, d);
    if (k >= 0 && fabs(r->p[k]) > best) {
      best = fabs(r->p[k]);
      r->mon_dof = k;
      r->mon_comp = d;
      r->mon_sign = r->p[k] > 0 ? 1 : -1;
    }
  }
  if (r->mon_dof < 0) { /* a load on other points only (e.g. a moment): free dof of the point */
    for (int d = 0; d < 3 && r->mon_point >= 0 && r->mon_dof < 0; d++) {
      csub_index k = csub_fe_dof_index(fe, r->mon_point, d);
      if (k >= 0) {
        r->mon_dof = k;
        r->mon_comp = d;
        r->mon_sign = 1;
      }
    }
  }
  if (r->mon_dof < 0)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "path: no free translation to monitor (the model "
                      "has no free interface node and no loaded free node)");
  return CSUB_OK;
}

static int state_write(ps_run *r, const char *name, const csub_real *z, csub_real lambda,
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

/* state_<point>.vtu (FieldData: point, load factor, load, tip deflection) and path.pvd
 * of every state in the folder, the point number as its time. */
static int write_vtu(ps_run *r, long step, const csub_real *z, csub_real lambda, csub_real load,
                     csub_real deflection)
{
  if (r->dir == NULL || r->vtu_every < 0) return CSUB_OK;
  int rc = csub_study_shape_to_nodes(r->s, z, r->u6, r->u3);
  if (rc) return rc;
  char path[4200];
  snprintf(path, sizeof path, "%s/state_%04ld.vtu", r->dir, step);
  csub_vtu_value fd[4] = {{"point", (csub_real)step},
                          {"load_factor", lambda},
                          {"load_N", load},
                          {"tip_deflection_m", deflection}};
  csub_study_cells c;
  rc = csub_study_cells_fill(r->ctx, r->s, z, &c);
  if (rc == CSUB_OK)
    rc = csub_vtu_write_ex(r->ctx, path, r->s->mesh, r->u3, c.n_point, c.point, c.n_cell, c.cell, 4,
                           fd);
  csub_study_cells_free(&c);
  return rc ? rc : csub_study_vtu_series(r->ctx, r->dir, "state", "path.pvd");
}

/* C = the first limit maximum of branch 0; D = the first later point with
 * w ≥ d_factor w_C, interpolated linearly from the point before. Files written at once,
 * so an interrupted run keeps them. */
static int capture_states(ps_run *r, const csub_path_point *pt, csub_real w)
{
  csub_study_path_result *res = r->res;
  int rc = CSUB_OK;
  if (!res->have_c && pt->type == CSUB_PATH_LIMIT_MAX && pt->branch == 0) {
    memcpy(r->zc, pt->z, (size_t)r->n * sizeof *r->zc);
    res->have_c = 1;
    res->lambda_c = pt->lambda;
    res->deflection_c = w;
    rc = state_write(r, "state_C.bin", pt->z, pt->lambda, w);
  } else if (res->have_c && !res->have_d && pt->type != CSUB_PATH_LIMIT_MAX &&
             w >= r->d_factor * res->deflection_c) {
    csub_real wt = r->d_factor * res->deflection_c;
    csub_real a = r->have_last && w > r->wlast ? (wt - r->wlast) / (w - r->wlast) : 1;
    for (csub_index i = 0; i < r->n; i++)
      r->zd[i] = r->have_last ? (1 - a) * r->zlast[i] + a * pt->z[i] : pt->z[i];
    res->have_d = 1;
    res->lambda_d = r->have_last ? (1 - a) * r->last_lambda + a * pt->lambda : pt->lambda;
    res->deflection_d = wt;
    rc = state_write(r, "state_D.bin", r->zd, res->lambda_d, wt);
  }
  memcpy(r->zlast, pt->z, (size_t)r->n * sizeof *r->zlast);
  r->wlast = w;
  r->have_last = 1;
  return rc;
}

static const char *const csv_cols[] = {"step",
                                       "branch",
                                       "load_factor",
                                       "load_N",
                                       "arc_length",
                                       "tip_ux_m",
                                       "tip_uy_m",
                                       "tip_uz_m",
                                       "tip_rx_rad",
                                       "tip_ry_rad",
                                       "tip_rz_rad",
                                       "ovalization",
                                       "ovalization_x_m",
                                       "deflection_m",
                                       "det_sign",
                                       "unstable_parity",
                                       "n_unstable",
                                       "eig_min",
                                       "newton_iters",
                                       "point_type"};
enum { N_COLS = (int)(sizeof csv_cols / sizeof csv_cols[0]) };

/* On resume: copy the rows of the previous path.csv(.partial) up to the checkpointed
 * step into the new table and recover the critical points and C from them. */
static int resume_rows(ps_run *r, const char *csv, long upto)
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
    char *cell[N_COLS], *save = NULL;
    int nc = 0;
    for (char *t = strtok_r(line, ",", &save); t && nc < N_COLS; t = strtok_r(NULL, ",", &save))
      cell[nc++] = t;
    if (nc != N_COLS || atol(cell[0]) > upto) continue;
    for (int k = 0; k < N_COLS; k++) csub_table_put_text(r->table, cell[k]);
    rc = csub_table_end_row(r->table);
    r->res->n_points++;
    const char *type = cell[N_COLS - 1];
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
    if ((strcmp(type, "limit_max") == 0 || strcmp(type, "limit_min") == 0) && r->n_lim_rows < 16) {
      res->limit_load[r->n_lim_rows] = lam * r->load_ref;
      res->limit_deflection[r->n_lim_rows] = w;
      res->limit_is_max[r->n_lim_rows] = type[6] == 'm' && type[7] == 'a';
      r->lim_step[r->n_lim_rows++] = atol(cell[0]);
    }
    if (strcmp(type, "bifurcation") == 0 && r->n_bif_rows < 16) {
      res->bifurcation_load[r->n_bif_rows] = lam * r->load_ref;
      res->bifurcation_deflection[r->n_bif_rows] = w;
      r->bif_step[r->n_bif_rows++] = atol(cell[0]);
    }
  }
  fclose(f);
  return rc;
}

/* On resume: C and D found before the interruption come back from their files. */
static void restore_states(ps_run *r)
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

static int cb_point(void *user, const csub_path_point *pt_in)
{
  ps_run *r = user;
  if (pt_in->step == 1 && !(r->first_ds > 0)) r->first_ds = pt_in->ds;
  csub_path_point pt_full = *pt_in; /* reduced model: the expanded state */
  if ((pt_full.z = full_state(r, pt_in->z)) == NULL)
    return CSUB_ERROR(r->ctx, CSUB_ECONV,
                      "path: expansion of the reduced state at point %ld "
                      "failed",
                      pt_in->step);
  const csub_path_point *pt = &pt_full;
  csub_study_path_result *res = r->res;
  const csub_real *v = pt->outputs;
  csub_study_path_sample smp = {.step = pt->step,
                                .type = csub_path_point_type_name(pt->type),
                                .lambda = pt->lambda,
                                .load = pt->lambda * r->load_ref,
                                .arc = pt->arc,
                                .newton_iters = pt->newton_iters,
                                .det_sign = pt->det_sign,
                                .n_unstable = pt->n_unstable,
                                .ovalization = v[6],
                                .ovalization_x = v[7],
                                .z = pt->z};
  memcpy(smp.tip, v, 6 * sizeof *v);
  smp.deflection = r->mon_sign * v[r->mon_comp];
  /* det_sign = (−1)^(n_unstable + n_stress) for the mixed saddle-point tangent; a reduced
   * tangent has no stress unknowns (CONDENSED, TIED) or the SPLIT stress columns */
  csub_fe_counts cnt;
  csub_fe_counts_get(r->s->fe, &cnt);
  csub_index nst = r->red ? r->inner.n_stress : cnt.stress;
  smp.unstable_parity = pt->det_sign == 0 ? -1 : (int)(((pt->det_sign < 0 ? 1 : 0) + nst) % 2);
  if (isfinite(v[6]) &&
      (!isfinite(res->max_ovalization) || fabs(v[6]) > fabs(res->max_ovalization))) {
    res->max_ovalization = v[6];
    res->max_ovalization_x = v[7];
  }
  res->n_points++;
  /* progress by deflection (the path stops at max_deflection) or by points */
  const double max_pts = r->model->solver.path.max_points,
               max_defl = r->model->solver.path.max_deflection;
  double frac = max_pts > 0 ? (double)pt->step / max_pts : 0;
  if (max_defl > 0 && fabs(smp.deflection) / max_defl > frac)
    frac = fabs(smp.deflection) / max_defl;
  char eta[96];
  csub_log(r->ctx, 1,
           "path: point = %ld, lambda = %.6g, load_N = %.6g, tip = %.6g, "
           "type = %s, iters = %d%s",
           pt->step, pt->lambda, smp.load, smp.deflection, smp.type, pt->newton_iters,
           csub_study_progress(eta, sizeof eta, r->wall0, frac));
  int rc = CSUB_OK;
  if (r->resume_csv && pt->type == CSUB_PATH_START) {
    rc = resume_rows(r, r->resume_csv, pt->step - 1);
    remove(r->resume_csv);
    r->resume_csv = NULL;
    if (rc) return rc;
    restore_states(r);
  }
  if (r->table) {
    csub_table_put_int(r->table, pt->step);
    csub_table_put_int(r->table, pt->branch);
    csub_table_put_real(r->table, pt->lambda);
    csub_table_put_real(r->table, smp.load);
    csub_table_put_real(r->table, pt->arc);
    for (int k = 0; k < N_OUT; k++) csub_table_put_real(r->table, v[k]);
    csub_table_put_real(r->table, smp.deflection);
    csub_table_put_int(r->table, pt->det_sign);
    csub_table_put_int(r->table, smp.unstable_parity);
    csub_table_put_int(r->table, pt->n_unstable);
    csub_table_put_real(r->table, pt->eig_min);
    csub_table_put_int(r->table, pt->newton_iters);
    csub_table_put_text(r->table, smp.type);
    rc = csub_table_end_row(r->table);
  }
  int critical = pt->type == CSUB_PATH_LIMIT_MAX || pt->type == CSUB_PATH_LIMIT_MIN ||
                 pt->type == CSUB_PATH_BIFURCATION;
  if (rc == CSUB_OK && (critical || (r->vtu_every > 0 && pt->step % r->vtu_every == 0)))
    rc = write_vtu(r, pt->step, pt->z, pt->lambda, smp.load, smp.deflection);
  if (rc == CSUB_OK) rc = capture_states(r, pt, smp.deflection);
  r->last_step = pt->step;
  r->last_lambda = pt->lambda;
  if (rc) return rc;
  if (r->opts->point_cb && r->opts->point_cb(r->opts->point_user, &smp)) return 1;
  return 0;
}

/* path_branch (0 primary, 1 secondary) and path_branch_side (+1/-1) from the model's
 * parameters; absent parameters keep the primary branch. */
static int branch_parameters(csub_context *ctx, const csub_model *model, int *branch, int *side)
{
  const csub_model_param *pa = NULL;
  if (csub_model_parameter(model, "path_branch", &pa) == CSUB_OK && pa) {
    if (pa->is_string) {
      if (strcmp(pa->string, "primary") == 0)
        *branch = 0;
      else if (strcmp(pa->string, "secondary") == 0)
        *branch = 1;
      else
        return CSUB_ERROR(ctx, CSUB_EINPUT,
                          "%s: path: parameter path_branch = '%s' (expected "
                          "primary, secondary, 0 or 1)",
                          model->path, pa->string);
    } else if (pa->number == 0 || pa->number == 1) {
      *branch = (int)pa->number;
    } else {
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: path: parameter path_branch = %g (expected 0: "
                        "primary or 1: secondary)",
                        model->path, pa->number);
    }
  }
  pa = NULL;
  if (csub_model_parameter(model, "path_branch_side", &pa) == CSUB_OK && pa) {
    if (pa->is_string || (pa->number != 1 && pa->number != -1))
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s: path: parameter path_branch_side must be +1 or "
                        "-1",
                        model->path);
    *side = (int)pa->number;
  }
  csub_context_clear_error(ctx);
  return CSUB_OK;
}

/* Reduced model: the basis (cached or built), its path problem and the expansion
 * buffers; checks that the fe build s is the one the basis was made on. */
static int reduced_setup(ps_run *r, int isub, const csub_model_load_case *lc, csub_reduce_stats *st,
                         int *cached, double *time_s)
{
  const csub_model_substructure *sub = &r->model->substructures[isub];
  if (strcmp(sub->reduction.load_case, lc->name) != 0)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "%s: path: the reduced substructure '%s' carries the "
                      "load of load case '%s' (reduction.static_states.load_case), but "
                      "solver.path.load_case is '%s' (expected the same case)",
                      r->model->path, sub->name, sub->reduction.load_case, lc->name);
  double t0 = csub_wall_seconds();
  /* the model's formulation; `stress: auto` (the model2 default) is the mixed (split)
   * reduced model, as in every study (docs/reduction.md, "Defaults") */
  int rc = csub_study_reduce_as(r->ctx, r->model, isub, -1, NULL, 0, &r->red, st, cached);
  *time_s = csub_wall_seconds() - t0;
  if (rc) return rc;
  if (csub_reduced_n_full(r->red) != r->n)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "path: the reduced basis has %lld fe unknowns, the "
                      "substructure %lld",
                      (long long)csub_reduced_n_full(r->red), (long long)r->n);
  if ((rc = csub_reduced_path_create(r->ctx, r->red, &r->rp, &r->inner))) return rc;
  r->m = r->inner.n;
  r->q = calloc((size_t)csub_reduced_size(r->red), sizeof *r->q);
  r->xlast = malloc((size_t)r->m * sizeof *r->xlast);
  r->zx = malloc((size_t)r->n * sizeof *r->zx);
  if (!r->q || !r->xlast || !r->zx) return CSUB_ENOMEM;
  return CSUB_OK;
}

/* Reduced model: linear response x = Ā⁻¹ Ψᵀp on the path unknowns (Ā restricted to the
 * non-frame coordinates: the tangent at q = 0), expanded into z. */
static int reduced_linear(ps_run *r, csub_real *z)
{
  const int n = csub_reduced_size(r->red), nf = csub_reduced_n_frame(r->red), m = (int)r->m;
  const csub_real *A = csub_reduced_linear(r->red);
  csub_real *K = malloc((size_t)m * m * sizeof *K), *x = malloc((size_t)m * sizeof *x);
  lapack_int *piv = malloc((size_t)m * sizeof *piv);
  int rc = CSUB_ENOMEM;
  if (K && x && piv) {
    for (int j = 0; j < m; j++)
      for (int i = 0; i < m; i++) K[i + (size_t)m * j] = A[nf + i + (size_t)n * (nf + j)];
    memcpy(x, r->inner.load, (size_t)m * sizeof *x);
    rc = LAPACKE_dgesv(LAPACK_COL_MAJOR, m, 1, K, m, piv, x, m) ? CSUB_ESINGULAR : CSUB_OK;
    const csub_real *zx = rc ? NULL : full_state(r, x);
    if (rc == CSUB_OK && zx == NULL) rc = CSUB_ECONV;
    if (zx) memcpy(z, zx, (size_t)r->n * sizeof *z);
  }
  free(K), free(x), free(piv);
  if (rc == CSUB_ESINGULAR)
    CSUB_ERROR(r->ctx, rc, "path: the reduced stiffness with the frame held is singular");
  return rc;
}

/* Reduced model: index in x of the constraint column that is the monitor point's dof
 * (its coordinate is that displacement exactly: internal modes vanish on interfaces);
 * −1 if the monitor is not an interface dof. */
static csub_index reduced_monitor(const ps_run *r)
{
  const int n = csub_reduced_size(r->red), nf = csub_reduced_n_frame(r->red);
  for (int i = nf; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(r->red, i);
    if (mi->kind == CSUB_MODE_CONSTRAINT && mi->point == r->mon_point && mi->dof == r->mon_comp)
      return i - nf;
  }
  return -1;
}

/* Trace the path. sign: 0 keeps the load case's sign, ±1 replaces it. reduced: trace
 * the reduced substructure (reduction != full). zc, zd receive the states (zd may stay
 * unset). */
static int trace(csub_context *ctx, const csub_model *model, int isub, int sign, int reduced,
                 const char *dir, const csub_study_path_options *opts_in,
                 csub_study_path_result *res, csub_real *zc_out, csub_real *zd_out)
{
  csub_study_path_options defaults = {0};
  const csub_study_path_options *opts = opts_in ? opts_in : &defaults;
  memset(res, 0, sizeof *res);
  res->max_ovalization = res->max_ovalization_x = NAN;
  res->stop = "none";
  const int lci = model->solver.path.load_case_index;
  if (lci < 0 || lci >= model->n_load_cases)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: path: solver.path.load_case '%s' is not a load "
                      "case of the model (expected a key of `loads:`)",
                      model->path, model->solver.path.load_case);
  const csub_model_load_case *lc = &model->load_cases[lci];
  ps_run r = {.ctx = ctx,
              .model = model,
              .dir = dir,
              .opts = opts,
              .res = res,
              .wall0 = csub_wall_seconds()};
  r.vtu_every = opts->vtu_every == 0 ? 10 : opts->vtu_every;
  r.d_factor = model->substructures[isub].reduction.d_factor > 0
                   ? model->substructures[isub].reduction.d_factor
                   : 1.5;
  csub_path *P = NULL;
  char file[4200], ckpt[4200];
  csub_real *z0 = NULL;
  csub_reduce_stats bstats;
  int bcached = 0;
  double btime = 0;
  csub_index mon_x = -1; /* reduced: the monitor's coordinate in x */
  /* a reduced basis is built on the fe model with every interface free (its frame held
   * by q_frame = 0), so the expanded states live in that model */
  int rc = csub_study_fe_build(ctx, model, isub, lc->name,
                               reduced ? CSUB_SUPPORT_FREE : CSUB_SUPPORT_JOINTS_FIXED, &r.s);
  if (rc) return rc;
  csub_fe_model *fe = r.s->fe;
  r.n = csub_fe_n_unknowns(fe);
  r.n_points = csub_fe_n_points(fe);
  if (reduced && (rc = reduced_setup(&r, isub, lc, &bstats, &bcached, &btime))) goto done;
  res->n_unknowns = reduced ? r.m : r.n;
  rc = CSUB_ENOMEM;
  r.p = malloc((size_t)r.n * sizeof *r.p);
  r.mask = calloc((size_t)r.n, 1);
  r.u6 = malloc((size_t)r.n_points * 6 * sizeof *r.u6);
  r.u3 = malloc((size_t)csub_mesh_n_nodes(r.s->mesh) * 3 * sizeof *r.u3);
  r.zc = malloc((size_t)r.n * sizeof *r.zc);
  r.zd = malloc((size_t)r.n * sizeof *r.zd);
  r.zlast = malloc((size_t)r.n * sizeof *r.zlast);
  z0 = calloc((size_t)r.n, sizeof *z0);
  if (!r.p || !r.mask || !r.u6 || !r.u3 || !r.zc || !r.zd || !r.zlast || !z0) goto done;
  if ((rc = csub_fe_load_vector(fe, r.p))) goto done;
  if (sign != 0 && sign != lc->sign)
    for (csub_index i = 0; i < r.n; i++) r.p[i] = -r.p[i];
  const int applied_sign = sign != 0 ? sign : lc->sign;
  /* reference magnitude: the load case's resultant force (whole structure) times factor */
  csub_real F[3] = {0, 0, 0}, pres = 0;
  for (int i = 0; i < lc->n_items; i++) {
    for (int k = 0; k < 3; k++) F[k] += lc->items[i].force[k];
    if (lc->items[i].kind == CSUB_LOAD_PRESSURE) pres += fabs(lc->items[i].pressure);
  }
  r.load_ref = fabs(lc->factor) * (sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) + pres);
  if (!(r.load_ref > 0)) r.load_ref = 1;
  res->load_ref = r.load_ref;
  csub_index nnz;
  const csub_index *cp, *ri;
  csub_fe_counts cnt;
  if ((rc = csub_fe_counts_get(fe, &cnt)) || (rc = csub_fe_pattern(fe, &nnz, &cp, &ri)) ||
      (rc = csub_sparse_create_csc(ctx, r.n, r.n, cp, ri, NULL, &r.pattern)))
    goto done;
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64; k++) {
      csub_index i = csub_fe_stress_index(fe, e, k);
      if (i < 0) break;
      r.mask[i] = 1;
    }
  if ((rc = find_monitor(&r)) || (rc = find_rings(&r))) goto done;

  /* λ scale of the steps */
  csub_real lambda_ref = 1;
  if (model->solver.path.max_load > 0) {
    lambda_ref = model->solver.path.max_load / r.load_ref;
  } else if (model->solver.path.max_deflection > 0) {
    /* linear tip deflection per unit λ; sign-independent */
    if ((rc = reduced ? reduced_linear(&r, z0) : csub_fe_solve_linear(fe, 1.0, z0))) goto done;
    if (fabs(r.p[r.mon_dof]) == 0) {
      /* no force at the monitored point (e.g. a pure moment): monitor its
       * translation with the largest linear response instead */
      csub_real best = 0;
      for (int d = 0; d < 3; d++) {
        csub_index k = csub_fe_dof_index(fe, r.mon_point, d);
        if (k >= 0 && fabs(z0[k]) > best) {
          best = fabs(z0[k]);
          r.mon_dof = k;
          r.mon_comp = d;
          r.mon_sign = z0[k] > 0 ? 1 : -1;
        }
      }
      if (r.ring_a == NULL && (rc = find_rings(&r))) goto done; /* rings along the new direction */
    }
    csub_real wl = fabs(z0[r.mon_dof]);
    memset(z0, 0, (size_t)r.n * sizeof *z0);
    if (wl > 0) lambda_ref = model->solver.path.max_deflection / wl;
  }
  res->lambda_ref = lambda_ref;
  if (reduced) {
    mon_x = reduced_monitor(&r);
    if (mon_x < 0)
      csub_log(ctx, 1,
               "path: the monitor point is not an interface of the reduced model: no "
               "deflection bound, limit deflections 0");
  }
  csub_real ai = model->solver.path.arc_initial > 0 ? model->solver.path.arc_initial : 1e-2;
  csub_real amax = model->solver.path.arc_max > 0 ? model->solver.path.arc_max : 1e-1;
  csub_real amin = model->solver.path.arc_min > 0 ? model->solver.path.arc_min : 1e-6;
  csub_path_problem pb = {.n = r.n,
                          .force = cb_force,
                          .tangent = cb_tangent,
                          .pattern = r.pattern,
                          .load = r.p,
                          .n_stress = cnt.stress,
                          .stress_mask = r.mask,
                          .n_outputs = N_OUT,
                          .output_names = out_names,
                          .outputs = cb_outputs,
                          .user = &r,
                          .symmetric = 1}; /* dead loads: K is the Hessian of the energy */
  if (reduced) { /* the reduced coordinates; outputs from the expanded states */
    pb.n = r.m;
    pb.force = cb_rforce;
    pb.tangent = cb_rtangent;
    pb.pattern = r.inner.pattern;
    pb.load = r.inner.load;
    pb.n_stress = r.inner.n_stress;
    pb.stress_mask = r.inner.stress_mask;
    pb.symmetric = 0; /* small and dense: KLU with the dense count (inertia_max_n) */
  }
  csub_path_options po = {
      .step0 = ai * lambda_ref,
      .dlambda_max = amax * lambda_ref,
      .max_points = opts->max_points > 0                ? opts->max_points
                    : model->solver.path.max_points > 0 ? model->solver.path.max_points
                                                        : 200,
      .lambda_max = model->solver.path.max_load > 0 ? lambda_ref * (1 + 1e-9) : 0,
      .monitor_dof = reduced ? mon_x : r.mon_dof,
      .max_deflection = model->solver.path.max_deflection,
      .load_drop = opts->load_drop < 0   ? 0
                   : opts->load_drop > 0 ? opts->load_drop
                                         : 0.5,
      .eigenvalue = opts->eigenvalue,
      .factorization = model->solver.factorization,
      .point_cb = cb_point,
      .point_user = &r};
  /* Branch choice (issue #4): the model parameter `path_branch` (1: at the first simple
   * bifurcation of the primary path, switch onto the secondary branch along the critical
   * eigenvector and follow it; 0: stay on the primary branch) and `path_branch_side`
   * (+1/-1: which side of the null vector). Parameters, so `--set path_branch=1` works
   * for any model that declares them. */
  int branch = 0, side = 1;
  if ((rc = branch_parameters(ctx, model, &branch, &side))) goto done;
  if (branch) {
    po.switch_branch = 1;
    po.switch_index = 0;
    po.branch_choice = side;
  }
  r.branch = branch;
  if (dir) {
    snprintf(ckpt, sizeof ckpt, "%s/path.ckpt", dir);
    po.checkpoint_file = ckpt;
  }
  if ((rc = csub_path_create(ctx, &pb, &po, &P))) goto done;
  char old[4200];
  if (dir) {
    snprintf(file, sizeof file, "%s/path.csv", dir);
    if (opts->resume) {
      FILE *f = fopen(ckpt, "rb");
      if (f == NULL) {
        rc = CSUB_ERROR(ctx, CSUB_EIO,
                        "%s: --resume: no checkpoint in this folder (run "
                        "without --resume first)",
                        ckpt);
        goto done;
      }
      fclose(f);
      /* the old rows go aside; the restored point copies those before it */
      char partial[4300];
      snprintf(old, sizeof old, "%s/path.csv.resume", dir);
      snprintf(partial, sizeof partial, "%s.partial", file);
      if (rename(partial, old) == 0 || rename(file, old) == 0) r.resume_csv = old;
    }
    if ((rc = csub_table_open(ctx, file, N_COLS, csv_cols, &r.table))) goto done;
  }
  double t0 = csub_wall_seconds();
  if (dir && opts->resume) {
    rc = csub_path_resume(P, ckpt);
    if (rc == CSUB_OK)
      csub_log(ctx, 1, "path: resumed = %s, point = %ld, lambda = %.6g", ckpt, r.last_step,
               r.last_lambda);
  } else {
    rc = csub_path_start(P, z0, 0.0);
    /* solver.path.arc_min: no step below arc_min / arc_initial times the first step. The
     * path room measures steps in its own weighted arc length, known after the first step
     * (arc_initial · λ_ref as a load step); its ds_min is set from that step's length. */
    csub_path_stop st1 = CSUB_PATH_RUNNING;
    if (rc == CSUB_OK) rc = csub_path_step(P, &st1);
    if (rc == CSUB_OK && st1 == CSUB_PATH_RUNNING && r.first_ds > 0) {
      po.ds_min = amin / ai * r.first_ds;
      rc = csub_path_set_options(P, &po);
    }
  }
  csub_path_result pr;
  memset(&pr, 0, sizeof pr);
  if (rc == CSUB_OK) rc = csub_path_run(P, &pr);
  csub_path_get_result(P, &pr);
  res->time_s = csub_wall_seconds() - t0;
  res->stop = csub_path_stop_name(pr.stop);
  res->max_load = fmax(fabs(pr.max_load), 0) * r.load_ref;
  res->newton_iters = pr.newton_iters;
  res->failed_steps = pr.failed_steps;
  res->n_limit = r.n_lim_rows;
  for (int i = 0; i < pr.n_limit && i < CSUB_PATH_MAX_CRITICAL && res->n_limit < 16; i++) {
    int k = res->n_limit++;
    res->limit_load[k] = pr.limit_points[i].lambda * r.load_ref;
    res->limit_deflection[k] = r.mon_sign * pr.limit_points[i].monitor;
    res->limit_is_max[k] = pr.limit_points[i].type == CSUB_PATH_LIMIT_MAX;
    r.lim_step[k] = pr.limit_points[i].step;
  }
  res->n_bifurcation = r.n_bif_rows;
  for (int i = 0; i < pr.n_bifurcation && i < CSUB_PATH_MAX_CRITICAL && res->n_bifurcation < 16;
       i++) {
    int k = res->n_bifurcation++;
    res->bifurcation_load[k] = pr.bifurcation_points[i].lambda * r.load_ref;
    res->bifurcation_deflection[k] = r.mon_sign * pr.bifurcation_points[i].monitor;
    r.bif_step[k] = pr.bifurcation_points[i].step;
  }
  if (rc == CSUB_OK && pr.stop == CSUB_PATH_STEP_FAILED) {
    char why[600];
    snprintf(why, sizeof why, "%s", csub_context_last_error(ctx));
    rc = CSUB_ERROR(ctx, CSUB_ECONV,
                    "path: the step after point %ld (lambda = %.6g, load = "
                    "%.6g N) failed below the smallest arc length; last solver message: %s",
                    r.last_step, r.last_lambda, r.last_lambda * r.load_ref, why[0] ? why : "none");
  } else if (rc != CSUB_OK && rc != CSUB_ENOMEM) {
    char why[600];
    snprintf(why, sizeof why, "%s", csub_context_last_error(ctx));
    rc = CSUB_ERROR(ctx, rc, "path: failed after point %ld (lambda = %.6g): %s", r.last_step,
                    r.last_lambda, why);
  }
  if (r.table) {
    int crc = csub_table_close(&r.table, rc == CSUB_OK);
    if (rc == CSUB_OK) rc = crc;
  }
  if (dir) { /* summary even after a failure: it says how far the path got */
    csub_json *js = NULL;
    int jrc = csub_json_create(&js);
    if (jrc == CSUB_OK) {
      csub_json_string(js, "model", model->name);
      csub_json_string(js, "model_hash", model->hash);
      csub_json_string(js, "study", "path");
      csub_json_string(js, "load_case", lc->name);
      csub_json_int(js, "load_sign", applied_sign);
      csub_json_string(js, "branch_requested", r.branch ? "secondary" : "primary");
      csub_json_real(js, "load_ref_N", r.load_ref);
      csub_json_real(js, "lambda_ref", lambda_ref);
      csub_json_int(js, "unknowns", reduced ? r.m : r.n);
      const csub_model_reduction *rd = &model->substructures[isub].reduction;
      static const char *const kinds[] = {"full", "model1", "model2", "custom"};
      csub_json_string(js, "reduction",
                       reduced && (int)rd->kind >= 0 && (int)rd->kind < 4 ? kinds[rd->kind]
                                                                          : "full");
      if (reduced) {
        static const char *const stresses[] = {"condensed", "tied", "split"};
        const int sk = (int)csub_reduced_stress_kind(r.red);
        int cnt_k[8] = {0};
        const int nb = csub_reduced_size(r.red);
        for (int i = 0; i < nb; i++) {
          const csub_mode_info *mi = csub_reduced_mode(r.red, i);
          if ((int)mi->kind >= 0 && (int)mi->kind < 8) cnt_k[mi->kind]++;
        }
        char key[65] = "";
        csub_study_reduce_key(ctx, model, isub, (int)csub_reduced_stress_kind(r.red), key);
        csub_json_int(js, "full_unknowns", r.n);
        csub_json_begin_object(js, "basis");
        csub_json_string(js, "stress", sk >= 0 && sk < 3 ? stresses[sk] : "?");
        csub_json_int(js, "modes", nb);
        csub_json_int(js, "frame", cnt_k[CSUB_MODE_FRAME]);
        csub_json_int(js, "constraint", cnt_k[CSUB_MODE_CONSTRAINT]);
        csub_json_int(js, "natural", cnt_k[CSUB_MODE_NATURAL]);
        csub_json_int(js, "static", cnt_k[CSUB_MODE_STATIC]);
        csub_json_int(js, "critical", cnt_k[CSUB_MODE_CRITICAL]);
        csub_json_int(js, "derivative", cnt_k[CSUB_MODE_DERIVATIVE]);
        /* the split model's stress space Σ (m columns; a caller's stress-only columns) */
        csub_json_int(js, "stress_columns",
                      csub_reduced_stress_dim(r.red) + cnt_k[CSUB_MODE_STRESS]);
        csub_json_string(js, "stress_pairs", csub_stress_pairs_name(rd->stress_pairs));
        csub_json_string(js, "key", key);
        csub_json_bool(js, "cached", bcached);
        csub_json_real(js, "time_s", btime);
        if (!bcached)
          csub_json_real(js, "build_time_s",
                         bstats.time_constraint + bstats.time_natural + bstats.time_static +
                             bstats.time_operators);
        csub_json_string(js, "state_files",
                         "expanded z of the fe model with all interfaces "
                         "free (the basis' fe model)");
        csub_json_end_object(js);
      }
      csub_json_string(js, "stop", res->stop);
      csub_json_bool(js, "complete", rc == CSUB_OK);
      if (rc != CSUB_OK) csub_json_string(js, "error", csub_context_last_error(ctx));
      csub_json_int(js, "points", res->n_points);
      csub_json_real(js, "max_load", res->max_load);
      csub_json_begin_array(js, "limit_points");
      for (int i = 0; i < res->n_limit; i++) {
        csub_json_begin_object(js, NULL);
        csub_json_string(js, "type", res->limit_is_max[i] ? "max" : "min");
        csub_json_real(js, "load_factor", res->limit_load[i] / r.load_ref);
        csub_json_real(js, "load_N", res->limit_load[i]);
        csub_json_real(js, "tip_deflection_m", res->limit_deflection[i]);
        csub_json_int(js, "step", r.lim_step[i]);
        csub_json_end_object(js);
      }
      csub_json_end_array(js);
      csub_json_begin_array(js, "bifurcation_points");
      for (int i = 0; i < res->n_bifurcation; i++) {
        csub_json_begin_object(js, NULL);
        csub_json_real(js, "load_factor", res->bifurcation_load[i] / r.load_ref);
        csub_json_real(js, "load_N", res->bifurcation_load[i]);
        csub_json_real(js, "tip_deflection_m", res->bifurcation_deflection[i]);
        csub_json_int(js, "step", r.bif_step[i]);
        csub_json_end_object(js);
      }
      csub_json_end_array(js);
      csub_json_real(js, "max_ovalization", res->max_ovalization);
      csub_json_real(js, "max_ovalization_x_m", res->max_ovalization_x);
      if (res->have_c) {
        csub_json_begin_object(js, "state_C");
        csub_json_string(js, "file", "state_C.bin");
        csub_json_real(js, "load_N", res->lambda_c * r.load_ref);
        csub_json_real(js, "tip_deflection_m", res->deflection_c);
        csub_json_end_object(js);
      }
      if (res->have_d) {
        csub_json_begin_object(js, "state_D");
        csub_json_string(js, "file", "state_D.bin");
        csub_json_real(js, "load_N", res->lambda_d * r.load_ref);
        csub_json_real(js, "tip_deflection_m", res->deflection_d);
        csub_json_real(js, "d_factor", r.d_factor);
        csub_json_end_object(js);
      }
      csub_json_int(js, "newton_iters", pr.newton_iters);
      csub_json_int(js, "failed_steps", pr.failed_steps);
      csub_json_int(js, "factorizations", pr.factorizations);
      csub_json_string(js, "factorization", csub_factor_backend_name(pr.backend));
      csub_json_bool(js, "unstable_count_exact", pr.inertia);
      csub_json_real(js, "time_s", res->time_s);
      snprintf(file, sizeof file, "%s/summary.json", dir);
      jrc = csub_json_write(ctx, js, file);
    }
    csub_json_free(&js);
    if (rc == CSUB_OK) rc = jrc;
  }
  if (zc_out && res->have_c) memcpy(zc_out, r.zc, (size_t)r.n * sizeof *zc_out);
  if (zd_out && res->have_d) memcpy(zd_out, r.zd, (size_t)r.n * sizeof *zd_out);
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "path: workspace");
  if (r.table) csub_table_close(&r.table, 0);
  csub_path_free(&P);
  csub_sparse_free(&r.pattern);
  csub_study_fe_free(&r.s);
  free(r.p), free(r.mask), free(r.u6), free(r.u3), free(r.zc), free(r.zd), free(r.zlast);
  free(r.ring_a), free(r.ring_b), free(r.ring_x), free(z0);
  csub_reduced_path_free(&r.rp);
  csub_reduced_free(&r.red);
  free(r.q), free(r.xlast), free(r.zx);
  return rc;
}

int csub_study_path(csub_context *ctx, const csub_model *model, const char *dir,
                    const csub_study_path_options *opts, csub_study_path_result *result)
{
  if (model == NULL) return CSUB_EINVAL;
  if (model->n_substructures < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "%s: path: the model has no substructure", model->path);
  csub_study_path_result local;
  const int reduced = model->substructures[0].reduction.kind != CSUB_REDUCTION_FULL;
  return trace(ctx, model, 0, 0, reduced, dir, opts, result ? result : &local, NULL, NULL);
}

int csub_study_path_states(csub_context *ctx, const csub_model *model, int isub, int sign,
                           csub_index n, csub_real *z_C, csub_real *z_D,
                           csub_study_path_result *result)
{
  if (model == NULL || z_C == NULL) return CSUB_EINVAL;
  if (sign != 1 && sign != -1)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "path states: sign must be +1 or -1, got %d", sign);
  if (isub < 0 || isub >= model->n_substructures)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "path states: substructure %d does not exist", isub);
  csub_study_path_result local, *res = result ? result : &local;
  csub_study_path_options o = {.vtu_every = -1};
  /* n is checked before the (costly) trace by a build of the same substructure */
  csub_study_fe *s = NULL;
  int rc = csub_study_fe_build(ctx, model, isub, model->solver.path.load_case,
                               CSUB_SUPPORT_JOINTS_FIXED, &s);
  if (rc) return rc;
  csub_index nu = csub_fe_n_unknowns(s->fe);
  csub_study_fe_free(&s);
  if (nu != n)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "path states: n = %lld, but the substructure has %lld "
                      "unknowns",
                      (long long)n, (long long)nu);
  rc = trace(ctx, model, isub, sign, 0, NULL, &o, res, z_C, z_D);
  if (rc) return rc;
  if (!res->have_c || (z_D && !res->have_d))
    return CSUB_ERROR(ctx, CSUB_ECONV, "path states: the %cP path ended (%s) before state %s%s",
                      sign > 0 ? '+' : '-', res->stop, res->have_c ? "D" : "C",
                      res->have_c ? " (the path snaps back: the deflection falls after the "
                                    "limit point, so it never reaches d_factor times C's)"
                                  : "");
  return CSUB_OK;
}
