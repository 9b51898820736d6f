/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub stiffness`: linearized natural frequencies about rotating, static-path and maneuver states. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/eigen.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "study/study_impl.h"

enum { LABEL_LEN = 32, DENSE_MAX = 700 };

/* ------------------------------------------------------------ options */

static int param_string(const csub_model *m, const char *name, const csub_model_param **p)
{
  return csub_model_parameter(m, name, p) == CSUB_OK && *p != NULL;
}

int csub_study_stiffness_options_from_model(csub_context *ctx, const csub_model *model,
                                            csub_study_stiffness_options *o)
{
  if (model == NULL || o == NULL) return CSUB_EINVAL;
  const csub_model_param *p = NULL;
  if (param_string(model, "stiffness_study", &p)) {
    const char *v = p->is_string ? p->string : "";
    if (strcmp(v, "rotating") == 0)
      o->kind = CSUB_STIFFNESS_ROTATING;
    else if (strcmp(v, "path") == 0)
      o->kind = CSUB_STIFFNESS_PATH;
    else if (strcmp(v, "maneuver") == 0)
      o->kind = CSUB_STIFFNESS_MANEUVER;
    else
      return csub_model_report(ctx, CSUB_EINPUT, &p->loc, "parameters.stiffness_study",
                               "unknown stiffness study '%s' (expected rotating, path or "
                               "maneuver)",
                               v);
  }
  if (param_string(model, "stiffness_method", &p)) {
    const char *v = p->is_string ? p->string : "";
    if (strcmp(v, "auto") == 0)
      o->method = CSUB_STIFFNESS_AUTO;
    else if (strcmp(v, "gyroscopic") == 0)
      o->method = CSUB_STIFFNESS_GYROSCOPIC;
    else if (strcmp(v, "symmetric") == 0)
      o->method = CSUB_STIFFNESS_SYMMETRIC;
    else
      return csub_model_report(ctx, CSUB_EINPUT, &p->loc, "parameters.stiffness_method",
                               "unknown method '%s' (expected auto, gyroscopic or symmetric)", v);
  }
  struct {
    const char *name;
    int *dst;
    int lo, hi;
  } ints[] = {{"stiffness_points", &o->n_points, 1, 100000},
              {"stiffness_modes", &o->n_modes, 1, 200},
              {"stiffness_every", &o->path_every, 1, 100000}};
  for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++) {
    if (!param_string(model, ints[k].name, &p)) continue;
    if (p->is_string || p->number != floor(p->number) || p->number < ints[k].lo ||
        p->number > ints[k].hi)
      return csub_model_report(ctx, CSUB_EINPUT, &p->loc, ints[k].name,
                               "expected an integer in [%d, %d]", ints[k].lo, ints[k].hi);
    *ints[k].dst = (int)p->number;
  }
  if (param_string(model, "stiffness_rate_max", &p)) {
    if (p->is_string || !(p->number >= 0))
      return csub_model_report(ctx, CSUB_EINPUT, &p->loc, "stiffness_rate_max",
                               "expected a hub rate >= 0 [rad/s]");
    o->rate_max = p->number;
  }
  return CSUB_OK;
}

/* ------------------------------------------------------------ the study object */

typedef struct stiff {
  csub_context *ctx;
  const csub_model *model;
  csub_study_stiffness_options o;
  csub_study_fe *s;
  csub_dyn *d;
  csub_index n, ny; /* coordinates, first-order state */
  int gyro;         /* 1: dense QZ on the DAE pencil */
  int nm;           /* frequencies per state */
  /* geometry for the labels: drive axis a, span direction e_r, chord e_c = a × e_r */
  csub_real a[3], er[3], ec[3], span;
  csub_eigen_pencil *pencil; /* dense pencil (gyroscopic) */
  /* sparse symmetric problem */
  csub_sparse *K, *M;
  csub_real *Jv0, *eval, *evec;
  unsigned char *alg;
  /* results of one state */
  csub_real *freq, *work6, *re, *im;
  char (*label)[LABEL_LEN];
  const char **label_ptr;
  csub_table *table;
  int n_lead; /* parameter columns of the table */
  long n_samples;
  /* summary */
  csub_real *sum_par, *sum_low;
  long sum_cap;
  int stop;  /* point_cb asked to stop */
  int rc_cb; /* error inside the path callback */
} stiff;

static void unit3(csub_real v[3])
{
  csub_real n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0)
    for (int k = 0; k < 3; k++) v[k] /= n;
}

static void cross3(const csub_real a[3], const csub_real b[3], csub_real c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Drive joint on the first interface's node (the run study's convention). */
static const csub_model_motion *find_drive(const csub_model *m, int *node)
{
  if (m->n_substructures < 1 || m->substructures[0].n_interfaces < 1) return NULL;
  int fnode = m->substructures[0].interfaces[0].node_index;
  for (int i = 0; i < m->n_joints; i++) {
    const csub_model_joint *j = &m->joints[i];
    if (j->kind == CSUB_JOINT_PRESCRIBED_ROTATION && j->other_index < 0 && j->node_index == fnode &&
        j->motion_index >= 0) {
      *node = fnode;
      return &m->motions[j->motion_index];
    }
  }
  return NULL;
}

/* Label directions: drive axis (z without a drive) and the span from the first
 * interface to the farthest point. */
static void set_geometry(stiff *st, const csub_real axis[3], const csub_real origin[3])
{
  memcpy(st->a, axis, sizeof st->a);
  unit3(st->a);
  csub_index np = csub_fe_n_points(st->s->fe);
  csub_real best = -1;
  for (csub_index p = 0; p < np; p++) {
    csub_real X[3], r2 = 0;
    if (csub_fe_point_coords(st->s->fe, p, X)) continue;
    for (int k = 0; k < 3; k++) r2 += (X[k] - origin[k]) * (X[k] - origin[k]);
    if (r2 > best) {
      best = r2;
      for (int k = 0; k < 3; k++) st->er[k] = X[k] - origin[k];
    }
  }
  st->span = sqrt(best > 0 ? best : 1);
  unit3(st->er);
  cross3(st->a, st->er, st->ec);
  unit3(st->ec);
}

/* Beam-like class of a (complex) shape from its point displacements: the
 * largest of Σ|u·a|² (flapwise), Σ|u·e_c|² (chordwise), Σ|u·e_r|² (axial) and
 * span²·Σ|θ·e_r|² (torsion). */
static int direction_label(stiff *st, const csub_real *re, const csub_real *im, char *out)
{
  static const char *const names[] = {"flapwise", "chordwise", "axial", "torsion"};
  csub_real e[4] = {0, 0, 0, 0};
  const csub_real *parts[2] = {re, im};
  csub_index np = csub_fe_n_points(st->s->fe);
  for (int h = 0; h < 2; h++) {
    if (parts[h] == NULL) continue;
    int rc = csub_fe_expand(st->s->fe, parts[h], st->work6);
    if (rc) return rc;
    for (csub_index p = 0; p < np; p++) {
      const csub_real *u = st->work6 + 6 * p, *th = u + 3;
      csub_real fa = 0, fc = 0, fr = 0, tr = 0;
      for (int k = 0; k < 3; k++) {
        fa += u[k] * st->a[k];
        fc += u[k] * st->ec[k];
        fr += u[k] * st->er[k];
        tr += th[k] * st->er[k];
      }
      e[0] += fa * fa;
      e[1] += fc * fc;
      e[2] += fr * fr;
      e[3] += st->span * st->span * tr * tr * 1e-2; /* 1e-2: radius of gyration ~ span/10 */
    }
  }
  int best = 0;
  for (int k = 1; k < 4; k++)
    if (e[k] > e[best]) best = k;
  snprintf(out, LABEL_LEN, "%s", names[best]);
  return CSUB_OK;
}

/* ------------------------------------------------------------ eigen solvers */

/* Sort the nm frequencies (with their labels) ascending. */
static void sort_freq(stiff *st, int n)
{
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && st->freq[j - 1] > st->freq[j]; j--) {
      csub_real t = st->freq[j];
      st->freq[j] = st->freq[j - 1];
      st->freq[j - 1] = t;
      char l[LABEL_LEN];
      memcpy(l, st->label[j], LABEL_LEN);
      memcpy(st->label[j], st->label[j - 1], LABEL_LEN);
      memcpy(st->label[j - 1], l, LABEL_LEN);
    }
}

/* Linearized DAE about (t, y, y'): F_y x + s F_y' x = 0, i.e. the real pencil
 * A x = s B x with A = F_y = J(c_j = 0), B = −F_y' = J(0) − J(1), solved by the la room
 * (csub_eigen_pencil: dense QZ, the massless stress rows' infinite s and the drive-work
 * row's s = 0 dropped). Returns the number of frequencies found in st->freq. */
static int solve_gyroscopic(stiff *st, csub_real t, const csub_real *y, const csub_real *yp,
                            int *found)
{
  const csub_sparse *J = NULL;
  csub_index ny = st->ny;
  csub_real *A = csub_eigen_pencil_matrix(st->pencil, 0),
            *B = csub_eigen_pencil_matrix(st->pencil, 1);
  int rc = csub_dyn_jacobian(st->d, t, y, yp, 0.0, &J);
  if (rc) return rc;
  memset(A, 0, (size_t)(ny * ny) * sizeof *A);
  memset(B, 0, (size_t)(ny * ny) * sizeof *B);
  for (csub_index c = 0; c < ny; c++)
    for (csub_index k = J->colptr[c]; k < J->colptr[c + 1]; k++) {
      A[J->rowind[k] + ny * c] = J->values[k];
      B[J->rowind[k] + ny * c] = J->values[k];
    }
  if ((rc = csub_dyn_jacobian(st->d, t, y, yp, 1.0, &J))) return rc;
  for (csub_index c = 0; c < ny; c++)
    for (csub_index k = J->colptr[c]; k < J->colptr[c + 1]; k++)
      B[J->rowind[k] + ny * c] -= J->values[k];
  int n = 0;
  if ((rc = csub_eigen_pencil_frequencies(st->pencil, st->nm, st->freq, &n))) return rc;
  for (int i = 0; i < n; i++) { /* with their labels */
    const csub_real *vre = NULL, *vim = NULL;
    if ((rc = csub_eigen_pencil_mode(st->pencil, i, &vre, &vim))) return rc;
    if ((rc = direction_label(st, vre, vim, st->label[i]))) return rc;
  }
  *found = n;
  return CSUB_OK;
}

/* Binary search of (row r, column c) in a CSC matrix; -1 if not stored. */
static csub_index find_entry(const csub_sparse *S, csub_index r, csub_index c)
{
  csub_index lo = S->colptr[c], hi = S->colptr[c + 1] - 1;
  while (lo <= hi) {
    csub_index mid = lo + (hi - lo) / 2;
    if (S->rowind[mid] == r) return mid;
    if (S->rowind[mid] < r)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}

/* Symmetric K x = ω² M x by ARPACK shift-invert; K is symmetrized first. */
static int solve_symmetric_km(stiff *st, int *found)
{
  csub_sparse *K = st->K;
  for (csub_index c = 0; c < K->ncols; c++)
    for (csub_index k = K->colptr[c]; k < K->colptr[c + 1]; k++) {
      csub_index r = K->rowind[k];
      if (r >= c) continue;
      csub_index kt = find_entry(K, c, r);
      if (kt < 0) continue;
      csub_real v = 0.5 * (K->values[k] + K->values[kt]);
      K->values[k] = K->values[kt] = v;
    }
  int nev = st->nm;
  csub_real sigma = st->model->solver.eigen.shift != 0 ? st->model->solver.eigen.shift : -1.0;
  int rc = csub_eigen_shift_invert_on(st->ctx, st->model->solver.factorization, K, st->M, sigma,
                                      nev, NULL, st->eval, st->evec, NULL);
  if (rc) return rc;
  for (int i = 0; i < nev; i++) {
    csub_real l = st->eval[i];
    st->freq[i] = (l >= 0 ? sqrt(l) : -sqrt(-l)) / (2 * M_PI);
    const csub_real *x = st->evec + (size_t)i * (size_t)st->n;
    csub_fe_mode_class cls;
    if (st->d == NULL && csub_fe_mode_classify(st->s->fe, x, &cls) == CSUB_OK)
      snprintf(st->label[i], LABEL_LEN, "%s", cls.label);
    else if ((rc = direction_label(st, x, NULL, st->label[i])))
      return rc;
  }
  sort_freq(st, nev);
  *found = nev;
  return CSUB_OK;
}

/* K_eff and M from the DAE Jacobian, by the row layout of dyn's residual
 * (src/dyn/system.c): massive coordinate i has rows i (q' − v) and n + i (the
 * equation of motion), an algebraic (stress) coordinate the row i (f_σ = 0).
 * K_eff = ∂(equation)/∂q, M = ∂(equation)/∂v'; the Coriolis block ∂/∂v is dropped. */
static int solve_symmetric_dyn(stiff *st, csub_real t, const csub_real *y, const csub_real *yp,
                               int *found)
{
  const csub_sparse *J = NULL;
  csub_index n = st->n;
  int rc = csub_dyn_jacobian(st->d, t, y, yp, 0.0, &J);
  if (rc) return rc;
  memcpy(st->Jv0, J->values, (size_t)J->nnz * sizeof *st->Jv0);
  if ((rc = csub_dyn_jacobian(st->d, t, y, yp, 1.0, &J))) return rc;
  for (csub_index i = 0; i < n; i++) {
    csub_index k = find_entry(J, i, i);
    st->alg[i] = (unsigned char)(k < 0 || J->values[k] - st->Jv0[k] == 0);
  }
  memset(st->K->values, 0, (size_t)st->K->nnz * sizeof *st->K->values);
  memset(st->M->values, 0, (size_t)st->M->nnz * sizeof *st->M->values);
  long dropped = 0;
  for (csub_index c = 0; c < 2 * n; c++)
    for (csub_index k = J->colptr[c]; k < J->colptr[c + 1]; k++) {
      csub_index r = J->rowind[k], i;
      if (r < n && st->alg[r])
        i = r;
      else if (r >= n && r < 2 * n && !st->alg[r - n])
        i = r - n;
      else
        continue;
      csub_sparse *T = c < n ? st->K : st->M;
      csub_real v = c < n ? st->Jv0[k] : J->values[k] - st->Jv0[k];
      csub_index cc = c < n ? c : c - n;
      if (v == 0) continue;
      csub_index e = find_entry(T, i, cc);
      if (e < 0)
        dropped++;
      else
        T->values[e] += v;
    }
  if (dropped)
    return CSUB_ERROR(st->ctx, CSUB_EINTERNAL,
                      "stiffness: %ld Jacobian entries outside the fe pattern", dropped);
  return solve_symmetric_km(st, found);
}

/* ------------------------------------------------------------ output */

static int open_table(stiff *st, const char *dir, const char *name, int n_lead,
                      const char *const *lead)
{
  st->n_lead = n_lead;
  if (dir == NULL) return CSUB_OK;
  int nc = n_lead + 2 * st->nm + 2;
  char(*names)[24] = malloc((size_t)nc * sizeof *names);
  const char **ptr = malloc((size_t)nc * sizeof *ptr);
  int rc = names && ptr ? CSUB_OK : CSUB_ENOMEM;
  if (rc == CSUB_OK) {
    for (int k = 0; k < n_lead; k++) ptr[k] = lead[k];
    for (int m = 0; m < st->nm; m++) {
      snprintf(names[2 * m], 24, "f%02d_hz", m + 1);
      snprintf(names[2 * m + 1], 24, "class%02d", m + 1);
      ptr[n_lead + 2 * m] = names[2 * m];
      ptr[n_lead + 2 * m + 1] = names[2 * m + 1];
    }
    ptr[nc - 2] = "flapwise1_hz";
    ptr[nc - 1] = "chordwise1_hz";
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    rc = csub_table_open(st->ctx, path, nc, ptr, &st->table);
  }
  free(names);
  free(ptr);
  return rc;
}

/* One row (lead values already put by the caller), the callback and the summary. */
static int emit(stiff *st, csub_real parameter, csub_real rate, int n, const char *type,
                csub_real deflection)
{
  csub_real flap = NAN, chord = NAN;
  for (int m = 0; m < n; m++) {
    if (isnan(flap) && strcmp(st->label[m], "flapwise") == 0) flap = st->freq[m];
    if (isnan(chord) && strcmp(st->label[m], "chordwise") == 0) chord = st->freq[m];
  }
  int rc = CSUB_OK;
  if (st->table) {
    for (int m = 0; m < st->nm; m++) {
      csub_table_put_real(st->table, m < n ? st->freq[m] : NAN);
      csub_table_put_text(st->table, m < n ? st->label[m] : "none");
    }
    csub_table_put_real(st->table, flap);
    csub_table_put_real(st->table, chord);
    rc = csub_table_end_row(st->table);
    if (rc) return rc;
  }
  if (st->n_samples >= st->sum_cap) {
    long cap = st->sum_cap ? 2 * st->sum_cap : 64;
    csub_real *p = realloc(st->sum_par, (size_t)cap * sizeof *p);
    if (p) st->sum_par = p;
    csub_real *l = p ? realloc(st->sum_low, (size_t)cap * sizeof *l) : NULL;
    if (l) st->sum_low = l;
    if (!p || !l) return CSUB_ENOMEM;
    st->sum_cap = cap;
  }
  st->sum_par[st->n_samples] = parameter;
  st->sum_low[st->n_samples] = n > 0 ? st->freq[0] : NAN;
  for (int m = 0; m < n; m++) st->label_ptr[m] = st->label[m];
  csub_study_stiffness_sample smp = {st->o.kind, st->n_samples, parameter, rate,      n,
                                     st->freq,   st->label_ptr, type,      deflection};
  st->n_samples++;
  csub_log(st->ctx, 1, "stiffness: sample = %ld, parameter = %.6g, f1_hz = %.6g (%s)", smp.index,
           parameter, n > 0 ? st->freq[0] : NAN, n > 0 ? st->label[0] : "none");
  if (st->o.point_cb && st->o.point_cb(st->o.point_user, &smp)) st->stop = 1;
  return CSUB_OK;
}

/* ------------------------------------------------------------ set-up */

static int alloc_ws(stiff *st)
{
  st->n = csub_fe_n_unknowns(st->s->fe);
  st->ny = st->d ? csub_dyn_n_state(st->d) : st->n;
  int method = st->o.method;
  if (st->d == NULL) method = CSUB_STIFFNESS_SYMMETRIC;
  if (method == CSUB_STIFFNESS_AUTO)
    method = st->ny <= DENSE_MAX ? CSUB_STIFFNESS_GYROSCOPIC : CSUB_STIFFNESS_SYMMETRIC;
  st->gyro = method == CSUB_STIFFNESS_GYROSCOPIC;
  if (!st->gyro && 2 * (csub_index)st->nm + 2 > st->n) st->nm = (int)(st->n / 2 - 1);
  if (st->nm < 1) return CSUB_ERROR(st->ctx, CSUB_EINPUT, "stiffness: model too small");
  size_t nm = (size_t)st->nm, n = (size_t)st->n, ny = (size_t)st->ny;
  st->freq = malloc(nm * sizeof *st->freq);
  st->label = malloc(nm * sizeof *st->label);
  st->label_ptr = malloc(nm * sizeof *st->label_ptr);
  st->work6 = malloc((size_t)csub_fe_n_points(st->s->fe) * 6 * sizeof *st->work6);
  if (!st->freq || !st->label || !st->label_ptr || !st->work6) return CSUB_ENOMEM;
  if (st->gyro) {
    int rc = csub_eigen_pencil_create(st->ctx, st->ny, &st->pencil);
    if (rc) return rc;
  } else {
    int rc = csub_fe_matrix_create(st->s->fe, &st->K);
    if (rc == CSUB_OK) rc = csub_fe_matrix_create(st->s->fe, &st->M);
    if (rc) return rc;
    st->eval = malloc(nm * sizeof *st->eval);
    st->evec = malloc(nm * n * sizeof *st->evec);
    st->alg = malloc(n);
    if (!st->eval || !st->evec || !st->alg) return CSUB_ENOMEM;
    if (st->d) {
      const csub_sparse *J = NULL;
      csub_real *y0 = calloc(2 * ny + 2, sizeof *y0);
      if (!y0) return CSUB_ENOMEM;
      rc = csub_dyn_jacobian(st->d, 0, y0, y0 + ny, 0.0, &J);
      free(y0);
      if (rc) return rc;
      st->Jv0 = malloc((size_t)J->nnz * sizeof *st->Jv0);
      if (!st->Jv0) return CSUB_ENOMEM;
    }
  }
  csub_log(st->ctx, 1, "stiffness: unknowns = %lld, state = %lld, method = %s, modes = %d",
           (long long)st->n, (long long)st->ny, st->gyro ? "gyroscopic" : "symmetric", st->nm);
  return CSUB_OK;
}

static void free_ws(stiff *st)
{
  if (st->table) csub_table_close(&st->table, 0);
  csub_eigen_pencil_free(&st->pencil);
  csub_sparse_free(&st->K);
  csub_sparse_free(&st->M);
  free(st->Jv0);
  free(st->eval);
  free(st->evec);
  free(st->alg);
  free(st->freq);
  free(st->label);
  free(st->label_ptr);
  free(st->work6);
  free(st->sum_par);
  free(st->sum_low);
  csub_dyn_free(&st->d);
  csub_study_fe_free(&st->s);
}

/* Constant-rate law for the rotating study (rate changed between samples). */
typedef struct spin_law {
  csub_real rate;
} spin_law;
static int spin_eval(void *user, csub_real t, csub_real out[3])
{
  const spin_law *l = user;
  out[0] = l->rate * t;
  out[1] = l->rate;
  out[2] = 0;
  return CSUB_OK;
}
static int model_law(void *user, csub_real t, csub_real out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

static int make_dyn(stiff *st, const csub_model_motion *mot, int node, spin_law *spin)
{
  const csub_model *m = st->model;
  if (m->substructures[0].reduction.kind != CSUB_REDUCTION_FULL)
    return csub_model_report(st->ctx, CSUB_EUNAVAIL, &m->substructures[0].reduction.loc,
                             "reduction",
                             "stiffness studies of rotating states need "
                             "`reduction: full` in this version");
  int rc = csub_study_fe_build(st->ctx, m, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &st->s);
  if (rc) return rc;
  csub_dyn_frame_motion fm;
  memset(&fm, 0, sizeof fm);
  memcpy(fm.axis, mot->axis, sizeof fm.axis);
  memcpy(fm.origin, m->nodes[node].position, sizeof fm.origin);
  fm.eval = spin ? spin_eval : model_law;
  fm.user = spin ? (void *)spin : (void *)mot;
  csub_dyn_options o;
  csub_study_dyn_options(m, &o);
  if ((rc = csub_dyn_create(st->ctx, st->s->fe, &fm, &o, &st->d))) return rc;
  set_geometry(st, fm.axis, fm.origin);
  return CSUB_OK;
}

/* ------------------------------------------------------------ the three studies */

static int study_rotating(stiff *st, const char *dir)
{
  int node = -1;
  const csub_model_motion *mot = find_drive(st->model, &node);
  if (mot == NULL)
    return CSUB_ERROR(st->ctx, CSUB_EUNAVAIL,
                      "%s: stiffness: the rotating study needs a "
                      "prescribed_rotation joint on the first interface's node",
                      st->model->path);
  spin_law spin = {0};
  int rc = make_dyn(st, mot, node, &spin);
  if (rc == CSUB_OK) rc = alloc_ws(st);
  if (rc) return rc;
  csub_real rmax = st->o.rate_max;
  if (rmax <= 0) {
    for (int k = 0; k <= 1000; k++) {
      csub_real r = 0;
      csub_model_motion_eval(mot, st->model->solver.t_end * k / 1000.0, NULL, &r, NULL);
      rmax = fmax(rmax, fabs(r));
    }
  }
  int np = st->o.n_points > 0 ? st->o.n_points : 11;
  static const char *const lead[] = {"hub_rate_rad_per_s", "hub_rate_rpm"};
  if ((rc = open_table(st, dir, "stiffness_rotating.csv", 2, lead))) return rc;
  csub_index ny = st->ny;
  csub_real *y = calloc((size_t)(2 * ny), sizeof *y), *yp = y ? y + ny : NULL;
  if (!y) return CSUB_ENOMEM;
  for (int k = 0; k < np && !st->stop; k++) {
    spin.rate = np > 1 ? rmax * k / (np - 1) : rmax;
    /* warm start from the previous rate: the steady state moves smoothly with Ω */
    if ((rc = csub_dyn_steady_state(st->d, 0.0, y))) {
      CSUB_ERROR(st->ctx, rc, "stiffness: no steady state at hub rate %g rad/s", spin.rate);
      break;
    }
    memset(y + st->n, 0, (size_t)(ny - st->n) * sizeof *y);
    memset(yp, 0, (size_t)ny * sizeof *yp);
    int n = 0;
    rc = st->gyro ? solve_gyroscopic(st, 0.0, y, yp, &n) : solve_symmetric_dyn(st, 0.0, y, yp, &n);
    if (rc) break;
    if (st->table) {
      csub_table_put_real(st->table, spin.rate);
      csub_table_put_real(st->table, spin.rate * 30 / M_PI);
    }
    if ((rc = emit(st, spin.rate, spin.rate, n, NULL, 0))) break;
  }
  free(y);
  return rc;
}

static int study_maneuver(stiff *st, const char *dir)
{
  int node = -1;
  const csub_model_motion *mot = find_drive(st->model, &node);
  if (mot == NULL)
    return CSUB_ERROR(st->ctx, CSUB_EUNAVAIL,
                      "%s: stiffness: the maneuver study needs a "
                      "prescribed_rotation joint on the first interface's node",
                      st->model->path);
  int rc = make_dyn(st, mot, node, NULL);
  if (rc == CSUB_OK) rc = alloc_ws(st);
  if (rc) return rc;
  static const char *const lead[] = {"time_s",   "hub_rate_rad_per_s", "hub_accel_rad_per_s2",
                                     "tip_ux_m", "tip_uy_m",           "tip_uz_m"};
  if ((rc = open_table(st, dir, "stiffness_maneuver.csv", 6, lead))) return rc;
  if ((rc = csub_dyn_init(st->d, 0.0, NULL, NULL))) return rc;
  int np = st->o.n_points > 0 ? st->o.n_points : 21;
  csub_real t_end = st->model->solver.t_end;
  for (int k = 0; k < np && !st->stop; k++) {
    csub_real t = np > 1 ? t_end * k / (np - 1) : t_end, tr = 0;
    int event = CSUB_DYN_REACHED;
    if (k > 0 && (rc = csub_dyn_advance(st->d, t, &tr, &event))) break;
    const csub_real *y, *yp;
    csub_dyn_quantities q;
    if ((rc = csub_dyn_state(st->d, &y, &yp)) || (rc = csub_dyn_get_quantities(st->d, &q))) break;
    int n = 0;
    rc = st->gyro ? solve_gyroscopic(st, q.t, y, yp, &n) : solve_symmetric_dyn(st, q.t, y, yp, &n);
    if (rc) break;
    if (st->table) {
      const csub_real lead_v[6] = {q.t, q.rate, q.accel, q.tip[0], q.tip[1], q.tip[2]};
      for (int c = 0; c < 6; c++) csub_table_put_real(st->table, lead_v[c]);
    }
    if ((rc = emit(st, q.t, q.rate, n, NULL, 0))) break;
    if (event != CSUB_DYN_REACHED) {
      csub_log(st->ctx, 1, "stiffness: run stopped at t = %.6g s (tip bound)", q.t);
      break;
    }
  }
  return rc;
}

typedef struct path_ctx {
  stiff *st;
  long count;
} path_ctx;

static int path_point(void *user, const csub_study_path_sample *p)
{
  path_ctx *pc = user;
  stiff *st = pc->st;
  int every = st->o.path_every > 0 ? st->o.path_every : 1;
  int critical = strcmp(p->type, "regular") != 0;
  if (!critical && (pc->count++ % every) != 0) return 0;
  int rc = csub_fe_tangent(st->s->fe, p->z, st->K);
  if (rc == CSUB_OK) rc = csub_fe_mass(st->s->fe, st->M);
  int n = 0;
  if (rc == CSUB_OK) rc = solve_symmetric_km(st, &n);
  if (rc == CSUB_OK && st->table) {
    csub_table_put_int(st->table, p->step);
    csub_table_put_text(st->table, p->type);
    csub_table_put_real(st->table, p->lambda);
    csub_table_put_real(st->table, p->load);
    csub_table_put_real(st->table, p->deflection);
  }
  if (rc == CSUB_OK) rc = emit(st, p->load, 0.0, n, p->type, p->deflection);
  if (rc) {
    st->rc_cb = rc;
    return 1;
  }
  return st->stop;
}

static int study_path(stiff *st, const char *dir)
{
  const csub_model *m = st->model;
  int rc = csub_study_fe_build(st->ctx, m, 0, m->solver.path.load_case, CSUB_SUPPORT_JOINTS_FIXED,
                               &st->s);
  if (rc) return rc;
  int node = -1;
  const csub_model_motion *mot = find_drive(m, &node);
  csub_real z[3] = {0, 0, 1}, o[3] = {0, 0, 0};
  if (m->substructures[0].n_interfaces > 0)
    memcpy(o, m->nodes[m->substructures[0].interfaces[0].node_index].position, sizeof o);
  set_geometry(st, mot ? mot->axis : z, o);
  if ((rc = alloc_ws(st))) return rc;
  static const char *const lead[] = {"step", "type", "lambda", "load_N", "tip_deflection_m"};
  if ((rc = open_table(st, dir, "stiffness_path.csv", 5, lead))) return rc;
  path_ctx pc = {st, 0};
  csub_study_path_options po;
  memset(&po, 0, sizeof po);
  po.vtu_every = -1;
  po.point_cb = path_point;
  po.point_user = &pc;
  rc = csub_study_path(st->ctx, m, NULL, &po, NULL);
  if (st->rc_cb) return st->rc_cb;
  return rc;
}

int csub_study_stiffness(csub_context *ctx, const csub_model *model, const char *dir,
                         const csub_study_stiffness_options *opts)
{
  if (model == NULL) return CSUB_EINVAL;
  if (model->n_substructures < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "%s: stiffness: no substructure", model->path);
  double wall0 = csub_wall_seconds();
  stiff st;
  memset(&st, 0, sizeof st);
  st.ctx = ctx;
  st.model = model;
  if (opts) st.o = *opts;
  st.nm = st.o.n_modes > 0 ? st.o.n_modes : 6;
  static const char *const kinds[] = {"rotating", "path", "maneuver"};
  static const char *const pnames[] = {"hub_rate_rad_per_s", "load_N", "time_s"};
  if ((unsigned)st.o.kind > CSUB_STIFFNESS_MANEUVER) return CSUB_EINVAL;
  int rc;
  switch (st.o.kind) {
  case CSUB_STIFFNESS_PATH:
    rc = study_path(&st, dir);
    break;
  case CSUB_STIFFNESS_MANEUVER:
    rc = study_maneuver(&st, dir);
    break;
  default:
    rc = study_rotating(&st, dir);
    break;
  }
  char errmsg[1024] = "";
  if (rc) snprintf(errmsg, sizeof errmsg, "%s", csub_context_last_error(ctx));
  if (st.table) {
    int rt = csub_table_close(&st.table, rc == CSUB_OK);
    if (rc == CSUB_OK) rc = rt;
  }
  if (dir) {
    csub_json *js = NULL;
    if (csub_json_create(&js) == CSUB_OK) {
      csub_json_string(js, "model", model->name);
      csub_json_string(js, "model_hash", model->hash);
      csub_json_string(js, "study", "stiffness");
      csub_json_string(js, "kind", kinds[st.o.kind]);
      csub_json_string(js, "method",
                       st.o.kind == CSUB_STIFFNESS_PATH || !st.gyro
                           ? "symmetric: K_eff x = omega^2 M x, Coriolis dropped"
                           : "gyroscopic: F_y x + s F_y' x = 0 (dense QZ)");
      csub_json_string(js, "parameter", pnames[st.o.kind]);
      csub_json_int(js, "samples", st.n_samples);
      csub_json_real_array(js, "parameter_values", (int)st.n_samples, st.sum_par);
      csub_json_real_array(js, "lowest_frequency_hz", (int)st.n_samples, st.sum_low);
      csub_real lo = INFINITY;
      for (long k = 0; k < st.n_samples; k++) lo = fmin(lo, st.sum_low[k]);
      if (st.n_samples) csub_json_real(js, "lowest_frequency_min_hz", lo);
      csub_json_real(js, "wall_time_s", csub_wall_seconds() - wall0);
      if (errmsg[0]) csub_json_string(js, "error", errmsg);
      char path[4200];
      snprintf(path, sizeof path, "%s/summary.json", dir);
      int rj = csub_json_write(ctx, js, path);
      if (rc == CSUB_OK) rc = rj;
    }
    csub_json_free(&js);
  }
  csub_log(ctx, 1, "stiffness: samples = %ld, wall_time_s = %.3f", st.n_samples,
           csub_wall_seconds() - wall0);
  free_ws(&st);
  return rc;
}
