/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: one tracing of `corosub path` (path.c), split by job: set-up (path_setup.c; a reduced
 * substructure's basis: path_reduced.c),
 * the stepping loop (path_march.c), each point's row, VTU and outputs (path_point.c), the
 * critical points and the states C and D (path_critical.c), state files and resume
 * (path_state.c), summary.json (path_summary.c). */
#ifndef CSUB_STUDY_PATH_RUN_H
#define CSUB_STUDY_PATH_RUN_H
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/path.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "study/ovalization.h"
#include "study/study_impl.h"

enum { PS_N_OUT = 8 };     /* tip ux uy uz rx ry rz, ovalization, its ring's x */
enum { PS_N_COLS = 20 };   /* the columns of path.csv (path_point.c) */
enum { PS_MAX_ROWS = 16 }; /* critical points kept in the result */
extern const char *const csub_study_path_out_names[PS_N_OUT];
extern const char *const csub_study_path_csv_cols[PS_N_COLS];

/* Everything one tracing needs; workspaces sized at set-up. */
typedef struct ps_run {
  csub_context *ctx;
  const csub_model *model;
  const csub_model_load_case *lc;
  int isub, reduced;
  int applied_sign; /* the sign of the traced load (±1) */
  csub_study_fe *s;
  const char *dir; /* NULL: in memory */
  const csub_study_path_options *opts;
  csub_study_path_result *res;
  csub_index n, n_points;
  csub_real *p, *u6, *u3, *z0;
  unsigned char *mask;
  csub_sparse *pattern;
  csub_index mon_point, mon_dof; /* monitor point and its dof index in z */
  int mon_comp;                  /* 0..2: component of the deflection */
  csub_real mon_sign;            /* sign of p along that component */
  csub_real load_ref;            /* N per unit λ */
  csub_real lambda_ref;          /* λ scale of the steps */
  csub_ovalization oval;         /* the tube's diameter pairs along the load direction, if any */
  csub_table *table;
  int vtu_every;
  /* the path room's problem, options, object and result */
  csub_path_problem pb;
  csub_path_options po;
  csub_path *P;
  csub_path_result pr;
  csub_real arc_initial, arc_min;         /* solver.path.arc_initial, arc_min (defaults set) */
  char file[4200], ckpt[4200], old[4200]; /* path.csv, path.ckpt, the moved rows */
  /* states C and D */
  csub_real d_factor;
  csub_real *zc, *zd, *zlast, wlast;
  int have_last;
  long last_step;
  csub_real last_lambda;
  /* resume: the previous rows, copied when the restored point arrives */
  const char *resume_csv;
  long lim_step[PS_MAX_ROWS], bif_step[PS_MAX_ROWS];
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
  csub_index mon_x;        /* the monitor's coordinate in x (−1: not an interface) */
  csub_real *q, *xlast;    /* n coordinates, m: the x of the state in zx */
  int have_xlast;
  csub_real *zx;            /* expanded state (N) */
  csub_reduce_stats bstats; /* the basis: its build statistics, cached, time [s] */
  int bcached;
  double btime;
  double wall0; /* progress: the start of the tracing */
} ps_run;

/** Set-up (path_setup.c): the fe build (and the reduced basis), load vector and its
 *  reference magnitude, stress mask, monitor and rings, the λ scale, the path room's
 *  problem and options (branch parameters, checkpoint file) and the path object. r holds
 *  ctx, model, lc, isub, reduced, dir, opts and res on entry. On failure the message is
 *  recorded; csub_study_path_release frees what was made. */
int csub_study_path_setup(ps_run *r, int sign);
void csub_study_path_release(ps_run *r);

/** Reduced model (path_reduced.c): the basis (cached or built) and its path problem, the
 *  reduced force and tangent (q_frame = 0), the linear response x = Ā⁻¹Ψᵀp expanded into
 *  z, and the index in x of the monitor's constraint column (−1: not an interface). */
int csub_study_path_reduced_setup(ps_run *r, int isub, const csub_model_load_case *lc,
                                  csub_reduce_stats *st, int *cached, double *time_s);
int csub_study_path_reduced_force(void *user, const csub_real *x, csub_real *f);
int csub_study_path_reduced_tangent(void *user, const csub_real *x, csub_sparse *K);
int csub_study_path_reduced_linear(ps_run *r, csub_real *z);
csub_index csub_study_path_reduced_monitor(const ps_run *r);

/** The stepping loop (path_march.c). _open: path.csv (with --resume: the checkpoint must
 *  exist, the old rows go aside). _march: start or resume, set the smallest step from the
 *  first, run to a stop; r->pr holds the path room's result afterwards, also on failure. */
int csub_study_path_open(ps_run *r);
int csub_study_path_march(ps_run *r);

/** The point callback of the path room (path_point.c): row, VTU, states C/D, the
 *  caller's callback; and the named outputs (the monitor, the largest ovalization). */
int csub_study_path_point(void *user, const csub_path_point *pt);
int csub_study_path_outputs(void *user, const csub_real *z, csub_real lambda, csub_real *v);
/** The fe state of path unknowns x (reduced: the expansion); NULL on failure. */
const csub_real *csub_study_path_full_state(ps_run *r, const csub_real *x);

/** Critical points (path_critical.c): C and D from a point with tip deflection w; the
 *  path's limit and bifurcation points into the result and a failure's message. */
int csub_study_path_capture(ps_run *r, const csub_path_point *pt, csub_real w);
int csub_study_path_collect(ps_run *r, int rc);

/** State files and resume (path_state.c). */
int csub_study_path_state_write(ps_run *r, const char *name, const csub_real *z, csub_real lambda,
                                csub_real w);
int csub_study_path_resume_rows(ps_run *r, const char *csv, long upto);
void csub_study_path_restore_states(ps_run *r);

/** summary.json (path_summary.c), written even after a failure (rc ≠ CSUB_OK): it says
 *  how far the path got. Returns rc, else the writer's status. */
int csub_study_path_summary(ps_run *r, int rc);

#endif
