/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint/restart of the integration: (t, y, y', counters, caller values) in one file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "corosub/output.h"
#include "dyn/dyn_impl.h"
#include "dyn/ida_history.h"

/* Layout (native doubles / int64, written and read on the same machine kind), format 2:
 * "CSUBDCK2", int64 ny, int64 n_extra, int64 n, int64 counters[8], double t, double h_last,
 * unsigned char algebraic[n], y[ny], y'[ny], extra[n_extra], "CSUBEND\0".
 * `algebraic` is the layout of the coordinates (d->alg: stress unknowns, massless or
 * quasi-static modal coordinates, docs/dynamics.md §4d) when the file was written: a run
 * whose quasi-static coordinates turned dynamic at a tangent crossing
 * (csub_dyn_modal_dynamic) must resume dynamic, not quasi-static as its set-up makes it.
 * Format 1 ("CSUBDCK1": the same without n and algebraic) is still read, except for a
 * reduced system with algebraic coordinates, where it cannot tell the layout (refused).
 * Format 3 ("CSUBDCK3", written) appends IDA's step history after extra
 * (dyn/ida_history.c: order, step sizes, divided differences), so the resumed run takes
 * the steps the uninterrupted one would have; format 2 (still read) has none, and IDAReInit
 * restarts at order 1 with a quarter of the last step as the first.
 * Format 4 ("CSUBDCK4", written) appends the iteration matrix's factorization after the
 * history: int64 m, then m doubles (today 4: 1 when the two-substructure KLU had been
 * given up for one KLU, the c_j of the active factor's last fresh factorization, the KLU
 * factorizations and refactorizations so far); a later build may append values. Format 3
 * (still read) resumes on the two substructures with the c_j of the first factorization;
 * when the interrupted run had given them up (their pivots crossed the border), the
 * resumed one found out again at its own c_j, with other pivots. */
static const char MAGIC[8] = {'C', 'S', 'U', 'B', 'D', 'C', 'K', '4'};
static const char MAGIC3[8] = {'C', 'S', 'U', 'B', 'D', 'C', 'K', '3'};
static const char MAGIC2[8] = {'C', 'S', 'U', 'B', 'D', 'C', 'K', '2'};
static const char MAGIC1[8] = {'C', 'S', 'U', 'B', 'D', 'C', 'K', '1'};
static const char END[8] = {'C', 'S', 'U', 'B', 'E', 'N', 'D', 0};

static void counters_of(const csub_dyn *d, int64_t c[8])
{
  csub_dyn_stats s;
  csub_dyn_get_stats(d, &s);
  c[0] = s.steps;
  c[1] = s.residual_evals;
  c[2] = s.jacobian_evals;
  c[3] = s.linsolv_setups;
  c[4] = s.newton_iters;
  c[5] = s.newton_fails;
  c[6] = s.error_test_fails;
  c[7] = s.bad_states;
}

/* Format 4's factorization block (the layout above). */
enum {
  F_DROPPED, /* 1: the two-substructure KLU given up for one KLU */
  F_CJ_FRESH,
  F_NFACTOR,
  F_NREFACTOR,
  F_STATES, /* 1: y_fresh and y_setup follow the values */
  F_T_FRESH,
  F_T_SETUP,
  F_CJ_SETUP,
  NFACT
};

static int write_factor(const csub_dyn *d, FILE *f)
{
  csub_dyn_stats s;
  csub_dyn_get_stats(d, &s);
  int states = d->R != NULL && d->opts.linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU;
  int64_t m = NFACT;
  double v[NFACT] = {d->split_dropped,
                     d->cj_pivots,
                     s.klu_factor > 0 ? (double)s.klu_factor : 0,
                     s.klu_refactor > 0 ? (double)s.klu_refactor : 0,
                     states,
                     d->t_fresh,
                     d->t_setup,
                     d->cj};
  size_t ny = (size_t)d->ny;
  return fwrite(&m, sizeof m, 1, f) == 1 && fwrite(v, sizeof *v, NFACT, f) == NFACT &&
                 (!states || (fwrite(d->y_fresh, sizeof *d->y_fresh, ny, f) == ny &&
                              fwrite(d->y_setup, sizeof *d->y_setup, ny, f) == ny))
             ? 0
             : -1;
}

/* Read the block into v[NFACT] (values a later build appended are skipped) and, when it
 * has them, the two states into ys[2 ny] (allocated). */
static int read_factor(FILE *f, csub_index ny, double v[NFACT], csub_real **ys)
{
  int64_t m = 0;
  if (fread(&m, sizeof m, 1, f) != 1 || m < NFACT || m > 1024) return -1;
  for (int64_t i = 0; i < m; i++) {
    double x;
    if (fread(&x, sizeof x, 1, f) != 1) return -1;
    if (i < NFACT) v[i] = x;
  }
  if (v[F_STATES] == 0) return 0;
  size_t n2 = 2 * (size_t)ny;
  *ys = malloc(n2 * sizeof **ys);
  return *ys && fread(*ys, sizeof **ys, n2, f) == n2 ? 0 : -1;
}

int csub_dyn_checkpoint_write(csub_dyn *d, const char *path, const csub_real *extra, int n_extra)
{
  if (d == NULL || path == NULL || n_extra < 0 || (n_extra > 0 && extra == NULL))
    return CSUB_EINVAL;
  if (!d->initialized) return CSUB_ERROR(d->ctx, CSUB_EINVAL, "dyn: checkpoint before init");
  csub_atomic_file af;
  if (csub_atomic_file_open(d->ctx, path, &af) != CSUB_OK)
    return CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: cannot write checkpoint %s", path);
  FILE *f = af.f;
  int64_t hdr[3] = {d->ny, n_extra, d->n}, c[8];
  counters_of(d, c);
  sunrealtype h = 0;
  IDAGetLastStep(d->ida, &h);
  csub_real hl = h;
  int ok =
      fwrite(MAGIC, 1, 8, f) == 8 && fwrite(hdr, sizeof *hdr, 3, f) == 3 &&
      fwrite(c, sizeof *c, 8, f) == 8 && fwrite(&d->t, sizeof d->t, 1, f) == 1 &&
      fwrite(&hl, sizeof hl, 1, f) == 1 && fwrite(d->alg, 1, (size_t)d->n, f) == (size_t)d->n &&
      fwrite(N_VGetArrayPointer(d->y), sizeof(csub_real), (size_t)d->ny, f) == (size_t)d->ny &&
      fwrite(N_VGetArrayPointer(d->yp), sizeof(csub_real), (size_t)d->ny, f) == (size_t)d->ny &&
      (n_extra == 0 || fwrite(extra, sizeof *extra, (size_t)n_extra, f) == (size_t)n_extra) &&
      csub_dyn_history_write(d->ida, d->ny, d->cj_pivots, f) == 0 && write_factor(d, f) == 0 &&
      fwrite(END, 1, 8, f) == 8;
  if (ok)
    ok = csub_atomic_file_commit(d->ctx, &af) == CSUB_OK; /* temporary + rename */
  else
    csub_atomic_file_abort(&af);
  return ok ? CSUB_OK : CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: writing checkpoint %s failed", path);
}

/* Bring the coordinates' layout to the one stored in a checkpoint (alg[n]). The one
 * change a run makes after its set-up is csub_dyn_modal_dynamic (quasi-static coordinates
 * dynamic at a tangent crossing), so that is the one restored; any other difference is
 * refused. Leaves dyn uninitialized when it relayouts (IDA is rebuilt). */
static int restore_layout(csub_dyn *d, const char *path, const unsigned char *alg)
{
  csub_index first = -1;
  int fewer = 1; /* the file has the same or fewer algebraic coordinates */
  for (csub_index i = 0; i < d->n; i++) {
    if ((alg[i] != 0) != (d->alg[i] != 0) && first < 0) first = i;
    if (alg[i] && !d->alg[i]) fewer = 0;
  }
  if (first < 0) return CSUB_OK;
  if (fewer && d->kind->all_dynamic && d->kind->all_dynamic(d->sub) > 0) {
    d->initialized = 0;
    int rc = csub_dyn_relayout(d);
    if (rc) return rc;
    csub_log(d->ctx, 1,
             "dyn: checkpoint %s: the quasi-static coordinates had turned dynamic "
             "(field algebraic): resumed dynamic",
             path);
    first = -1;
    for (csub_index i = 0; i < d->n && first < 0; i++)
      if ((alg[i] != 0) != (d->alg[i] != 0)) first = i;
    if (first < 0) return CSUB_OK;
  }
  return CSUB_ERROR(d->ctx, CSUB_EINPUT,
                    "dyn: checkpoint %s: field algebraic: coordinate %lld "
                    "is %s there and %s in this system (another model or solver set-up?)",
                    path, (long long)first, alg[first] ? "algebraic" : "differential",
                    d->alg[first] ? "algebraic" : "differential");
}

int csub_dyn_checkpoint_read(csub_dyn *d, const char *path, csub_real *extra, int max_extra,
                             int *n_extra)
{
  if (d == NULL || path == NULL || max_extra < 0) return CSUB_EINVAL;
  if (n_extra) *n_extra = 0;
  FILE *f = fopen(path, "rb");
  if (f == NULL) return CSUB_ERROR(d->ctx, CSUB_EIO, "dyn: cannot read checkpoint %s", path);
  char magic[8], end[8];
  int64_t hdr[3] = {0, 0, 0}, c[8];
  csub_real t = 0, hl = 0;
  csub_real *y = d->dq, *yp = d->F; /* workspaces of ny values */
  unsigned char *alg = NULL;
  csub_dyn_history *hist = NULL;
  double fact[NFACT] = {0}; /* format 4's factorization block */
  csub_real *ys = NULL;     /* its two states */
  int rc = CSUB_OK, version = 0;
  if (fread(magic, 1, 8, f) == 8)
    version = memcmp(magic, MAGIC, 8) == 0    ? 4
              : memcmp(magic, MAGIC3, 8) == 0 ? 3
              : memcmp(magic, MAGIC2, 8) == 0 ? 2
              : memcmp(magic, MAGIC1, 8) == 0 ? 1
                                              : 0;
  size_t nhdr = version >= 2 ? 3 : 2;
  if (version == 0 || fread(hdr, sizeof *hdr, nhdr, f) != nhdr) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT, "dyn: %s is not a dyn checkpoint", path);
  } else if (hdr[0] != d->ny || hdr[1] < 0 || hdr[1] > max_extra ||
             (version >= 2 && hdr[2] != d->n)) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT,
                    "dyn: checkpoint %s holds %lld state values (%lld extra), the system %lld",
                    path, (long long)hdr[0], (long long)hdr[1], (long long)d->ny);
  } else if ((alg = calloc((size_t)d->n + 1, 1)) == NULL) {
    rc = CSUB_ENOMEM;
  } else if (fread(c, sizeof *c, 8, f) != 8 || fread(&t, sizeof t, 1, f) != 1 ||
             fread(&hl, sizeof hl, 1, f) != 1 ||
             (version >= 2 && fread(alg, 1, (size_t)d->n, f) != (size_t)d->n) ||
             fread(y, sizeof *y, (size_t)d->ny, f) != (size_t)d->ny ||
             fread(yp, sizeof *yp, (size_t)d->ny, f) != (size_t)d->ny ||
             (hdr[1] > 0 && fread(extra, sizeof *extra, (size_t)hdr[1], f) != (size_t)hdr[1]) ||
             (version >= 3 && csub_dyn_history_read(f, d->ny, &hist) != 0) ||
             (version >= 4 && read_factor(f, d->ny, fact, &ys) != 0) || fread(end, 1, 8, f) != 8 ||
             memcmp(end, END, 8) != 0) {
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT, "dyn: checkpoint %s is truncated or damaged", path);
  }
  fclose(f);
  if (rc == CSUB_OK && version == 1) {
    int has_alg = 0;
    for (csub_index i = 0; i < d->n; i++) has_alg |= d->alg[i];
    if (d->kind->quasistatic && has_alg) /* a kind whose layout can change */
      rc = CSUB_ERROR(d->ctx, CSUB_EINPUT,
                      "dyn: checkpoint %s is of format 1 (CSUBDCK1), "
                      "which has no field algebraic: it cannot tell whether the quasi-static "
                      "coordinates had turned dynamic at a tangent crossing; run again without "
                      "--resume",
                      path);
  } else if (rc == CSUB_OK) {
    /* y, yp live in workspaces that a relayout keeps (they are sized by ny) */
    rc = restore_layout(d, path, alg);
  }
  free(alg);
  if (rc) {
    csub_dyn_history_free(&hist);
    free(ys);
    return rc;
  }
  memcpy(N_VGetArrayPointer(d->y), y, (size_t)d->ny * sizeof *y);
  memcpy(N_VGetArrayPointer(d->yp), yp, (size_t)d->ny * sizeof *yp);
  d->ida_message[0] = 0;
  d->status = CSUB_OK;
  int fl = IDAReInit(d->ida, t, d->y, d->yp);
  /* first step of order 1: a quarter of the last step keeps its local error in scale */
  if (fl == IDA_SUCCESS && hl > 0) fl = IDASetInitStep(d->ida, 0.25 * hl);
  if (fl != IDA_SUCCESS) {
    csub_dyn_history_free(&hist);
    free(ys);
    return CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDAReInit flag %d", fl);
  }
  if (version >= 4 && fact[F_DROPPED] != 0) d->split_dropped = 1; /* one KLU, as the run had */
  /* format 4: the iteration matrix the run was using (its pivots, its last set-up), so
   * that IDA goes on with it as the uninterrupted run does, instead of a set-up at the
   * resume (a Jacobian more, and a modified-Newton matrix of another age: 11 Jacobians
   * instead of 4 after the resume in test_dyn_resume_split) */
  int factored = 0;
  const csub_real cj_setup = fact[F_CJ_SETUP];
  if (ys && hist && d->R == NULL && cj_setup > 0 &&
      fabs(cj_setup - csub_dyn_history_cj_setup(hist)) <= 1e-12 * cj_setup) {
    memcpy(d->y_fresh, ys, (size_t)d->ny * sizeof *ys);
    memcpy(d->y_setup, ys + d->ny, (size_t)d->ny * sizeof *ys);
    d->t_fresh = fact[F_T_FRESH];
    factored = csub_dyn_linsol_replay(d, fact[F_CJ_FRESH], fact[F_T_SETUP], cj_setup) == CSUB_OK;
    if (!factored) {
      csub_log(d->ctx, 1,
               "dyn: checkpoint %s: warning = the iteration matrix could not be rebuilt "
               "(%s): IDA sets up a new one",
               path, csub_context_last_error(d->ctx));
      csub_context_clear_error(d->ctx);
    }
  }
  free(ys);
  int restored = hist ? csub_dyn_history_restore(d->ida, hist, y, yp, factored) : 0;
  if (restored > 0 && !factored) /* format 3: the c_j of the run's first factorization */
    d->cj_pivots_pending = version >= 4 ? fact[F_CJ_FRESH] : csub_dyn_history_cj_pivots(hist);
  csub_dyn_history_free(&hist);
  if (restored < 0)
    return CSUB_ERROR(d->ctx, CSUB_ESOLVER,
                      "dyn: checkpoint %s: IDA's step history could not "
                      "be restored (set-up or root function failed)",
                      path);
  if (restored == 0)
    csub_log(d->ctx, 2,
             "dyn: checkpoint %s: no IDA step history (format %d): IDA restarts "
             "at order 1",
             path, version);
  d->t = t;
  d->initialized = 1;
  long *base[8] = {&d->base.steps,
                   &d->base.residual_evals,
                   &d->base.jacobian_evals,
                   &d->base.linsolv_setups,
                   &d->base.newton_iters,
                   &d->base.newton_fails,
                   &d->base.error_test_fails,
                   &d->base.bad_states};
  for (int k = 0; k < 8; k++) *base[k] = (long)c[k];
  d->base.klu_factor = (long)fact[F_NFACTOR];
  d->base.klu_refactor = (long)fact[F_NREFACTOR];
  if (restored > 0) d->base.steps -= 1; /* the restored history counts as IDA's one step */
  d->bad_states = 0;
  if (n_extra) *n_extra = (int)hdr[1];
  return CSUB_OK;
}
