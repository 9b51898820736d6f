/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of csub_dyn, shared by the system, integrator and steady-state files. */
#ifndef CSUB_DYN_IMPL_H
#define CSUB_DYN_IMPL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "corosub/dyn.h"
#include "dyn/substructure.h"

/* Below this many unknowns one thread is fast enough: neither the two-substructure KLU of
 * the iteration matrix (linsol.c) nor the split element loop (csub_dyn_create) pays. */
#define CSUB_DYN_THREADS_MIN_SIZE 2000

struct csub_dyn {
  csub_context *ctx;
  csub_dyn_frame_motion motion;
  csub_dyn_options opts;
  /* the substructure */
  const csub_dyn_sub_kind *kind;
  void *sub;
  csub_index n;       /* coordinates; state y = [q (n), v (n), w_hub] */
  csub_index ny;      /* 2n + 1 */
  unsigned char *alg; /* [n] */
  csub_index nnzP;    /* kind's pattern */
  const csub_index *Pcol, *Prow;
  /* the one Jacobian pattern (ny × ny) and the scatter maps of the kind's values */
  csub_sparse *J;
  csub_index *mapTL, *mapBL, *mapBR; /* [nnzP], -1 = not stored */
  csub_index *mapTR;       /* [nnzP] algebraic row r, massive column c: (r, n + c) with β > 0 */
  csub_index idiss, diagD; /* dissipated energy D = y[2n+1] (damping), else -1 */
  int damped;
  /* tangent stability (csub_dyn_tangent_eig, root function); the det-sign factorization
   * of a kind without eigenvalues is the kind's own (its det_sign slot) */
  csub_real *lam; /* [n] eigenvalues of the kind's tangent_eig slot */
  /* csub_dyn_tangent_unstable of a system without tangent eigenvalues: the LDLᵀ count's
   * own state (tangent_count.c), created at its first use */
  struct csub_dyn_count *count;
  int nroots, root_tip, root_tangent; /* IDA root functions and their slots (-1 none) */
  int root_tangent_hold;              /* ≠ 0: λ_1's root function frozen at this sign (csub_dyn_
                                tangent_root_hold: the verdict is decided) */
  /* the step controller through an instability (modal.c, docs/dynamics.md §4h) */
  csub_real *modal_f;     /* [n] pencil frequencies [Hz] of modal coordinates, else NULL */
  csub_real error_cut_hz; /* > 0: modal coordinates above it out of the error test */
  int energy_error;       /* ≠ 0: after the switch, the error weights of the dynamic modal
                             coordinates from the state's energy (csub_dyn_modal_energy_error) */
  csub_index *diagTL, *diagTR, *diagBR; /* [n] */
  csub_index diagW;
  /* workspaces */
  csub_real *f, *fext, *Kq, *Dv; /* f, fext [n]; Kq, Dv [nnzP] */
  csub_real *dq, *F;             /* [ny] steady-state Newton */
  int have_gravity;
  /* IDA */
  SUNContext sun;
  void *ida;
  N_Vector y, yp, id;
  SUNMatrix A;
  SUNLinearSolver LS;
  csub_factor *fac;            /* the factorization of the reduced matrix (CSUB_DYN_LINSOL_KLU:
                                KLU, with its local algebraic blocks condensed under condense
                                LOCAL; linsol.c), unless dd holds it */
  csub_klu_dd *dd;             /* csub_dyn_linsol_splits with threads ≥ 2 on a separable R:
                                two KLU substructures at once (linsol.c) */
  struct csub_worker *worker;  /* the full kind's fe worker, shared with dd (one thread) */
  csub_sparse *R;              /* reduced n × n iteration matrix Kq + c_j Dv (kind's pattern) */
  csub_real *xr;               /* [n] reduced right-hand side */
  csub_index *ve_row, *ve_col; /* [nnzP] the nonzero couplings of the velocity elimination */
  csub_real *ve_val;           /* (rows, columns, ±Dv) gathered at each set-up (linsol.c) */
  csub_index ve_n;             /* their number */
  csub_real cj;                /* c_j of the blocks in Kq, Dv */
  /* KLU keeps the pivot sequence of its last fresh factorization (refactorizations reuse
   * it), whose fill depends on the values: c_j of that one (checkpointed), and on the
   * first set-up after a resume the c_j to factor at first, so the resumed process gets
   * the same pivots and fill as the run it continues (0: none) */
  csub_real cj_pivots, cj_pivots_pending;
  int split_dropped; /* dd's pivots crossed its border once: one KLU from then on (also
                        after a resume: checkpointed) */
  /* the iteration matrix's two states (linsol.c, checkpointed, format 4): where its last
   * set-up evaluated the blocks (t_setup, y_setup, at d->cj) and where the factorization
   * in use chose its pivots (t_fresh, y_fresh, at cj_pivots) */
  csub_real *y_setup, *y_fresh; /* [ny] */
  csub_real t_setup, t_fresh;
  int initialized;
  csub_real t; /* time of the output state in y, yp */
  long bad_states;
  csub_dyn_stats base;   /* counters of the runs before a restart from a checkpoint */
  int status;            /* last status of a callback (for messages) */
  char ida_message[512]; /* IDA's last error message */
};

/* The iteration matrix's KLU with AMD and the stresses kept: the one that may split in two
 * KLU substructures on two threads (linsol.c) and the det-sign factorization's split. */
static inline int csub_dyn_linsol_splits(const csub_dyn_options *o)
{
  return o->linear_solver == CSUB_DYN_LINSOL_KLU && o->condense == CSUB_FACTOR_CONDENSE_NONE &&
         o->ordering != CSUB_FACTOR_ORDERING_COLAMD;
}

/* Releases the tangent count's state (tangent_count.c); safe with *c NULL. */
void csub_dyn_count_free(struct csub_dyn_count **c);

/* A resumed process's iteration matrix as the interrupted run had it (checkpoint format 4,
 * d->y_fresh, d->t_fresh and d->y_setup filled from the file): the blocks at the fresh
 * factorization's state factored (its pivots), then at the last set-up's state
 * refactored, so that IDA continues with the same modified-Newton matrix and needs no set-up
 * of its own. CSUB_EUNAVAIL: not for SUNLinSol_KLU, or a factorization exists already. */
int csub_dyn_linsol_replay(csub_dyn *d, csub_real cj_fresh, csub_real t_setup, csub_real cj_setup);

/* The counters of the iteration matrix's factorization in use (zero: none yet). */
void csub_dyn_klu_stats(const csub_dyn *d, csub_klu_stats *ks);

/* Frame state at time t from the prescribed motion; motion values into m[3]. */
int csub_dyn_frame_at(const csub_dyn *d, csub_real t, csub_dyn_frame_state *fr, csub_real m[3]);
/* Body force at time t (gravity rotated into the frame), into d->fext. */
int csub_dyn_external(csub_dyn *d, csub_real t, const csub_real m[3]);
/* Jacobian values into d->J->values (pattern fixed). */
/* The SUNDIALS linear solver over csub_klu (linsol.c). */
SUNLinearSolver csub_dyn_linsol_klu(csub_dyn *d);
/* Kq, Dv of the kind at (t, y) and c_j (stored in d->cj). */
int csub_dyn_eval_blocks(csub_dyn *d, csub_real t, const csub_real *y, csub_real c_j);
/* The kind's tangent_setup and the eigenvalue workspace (system.c); CSUB_EINPUT if massless,
 * CSUB_EUNAVAIL if the kind has no tangent eigenvalues. */
int csub_dyn_tangent_prepare(csub_dyn *d);
/* IDA's tolerances again from the options and the error-test cut (integrator.c). */
int csub_dyn_ida_tolerances(csub_dyn *d);
/* Re-read the kind's algebraic flags; rebuild pattern and IDA (system.c). */
int csub_dyn_relayout(csub_dyn *d);
int csub_dyn_fill_jacobian(csub_dyn *d, csub_real t, const csub_real *y, const csub_real *yp,
                           csub_real c_j);

#endif
