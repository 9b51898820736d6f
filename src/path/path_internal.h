/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private state of the continuation object shared by the path room's files. */
#ifndef CSUB_PATH_INTERNAL_H
#define CSUB_PATH_INTERNAL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "corosub/path.h"

/* A converged point with what we know about it (arrays owned by the path). */
typedef struct path_state {
  csub_real *y; /* [N] (z, λ) */
  csub_real *t; /* [N] unit tangent in the weighted norm */
  int det_sign; /* sign det K (0 singular) */
  csub_real log_abs_det;
  int iters;             /* corrector iterations that produced it */
  csub_index n_unstable; /* n_neg(K) − n_stress, −1 unknown */
  csub_real eig_min;     /* eigenvalue nearest 0 of the displacement problem, NaN unknown */
} path_state;

struct csub_path {
  csub_context *ctx;
  csub_index n, N; /* unknowns z, and N = n + 1 with λ */

  /* problem (copies) */
  csub_path_force_fn force;
  csub_path_tangent_fn tangent;
  csub_path_output_fn outputs;
  void *user;
  int n_outputs;
  csub_index n_stress;
  csub_real *p;           /* [n] reference load */
  csub_real *w;           /* [n] arc-length weights */
  unsigned char *stress;  /* [n] stress mask (all 0 if none given) */
  csub_real *fscale_base; /* [n] 1/(d_i r0): energy-consistent row scaling, set at start */

  /* matrices: K in the user's pattern, B = [K −p; aᵀ] in the bordered pattern */
  csub_sparse *K, *B;
  csub_index *mapK;    /* [nnz K] position in B of each entry of K */
  csub_index *pos_row; /* [N] position of (n, j) in B */
  csub_index *pos_col; /* [n] position of (i, n) in B */
  int symmetric;       /* K(z) symmetric for every z (the problem says so) */

  /* linear algebra (path_linear.c): fac on B, or on K with B solved by bordering */
  csub_factor *fac;         /* one symbolic analysis for the whole path */
  csub_factor *facB;        /* KLU on B where K is singular (on_K only), created on first use */
  csub_factor *facK;        /* K alone for inverse iteration / inertia when fac does not hold it */
  int on_K;                 /* 1: fac is the LDLᵀ of K (MUMPS), B by block elimination */
  int lin_ok;               /* the last path_linear_factor succeeded */
  int lin_on_B;             /* ... and fell back to facB */
  long K_gen;               /* tangent evaluations into P->K (path_eval_tangent) */
  long lin_gen, facK_gen;   /* K_gen of the last factorization of fac, facK */
  csub_index lin_neg;       /* negative pivots of that factorization of K, −1 unknown */
  csub_real lin_den;        /* c_λ + cᵀ K⁻¹p of the bordering */
  csub_real *lin_v;         /* [n] K⁻¹p */
  csub_real *lin_c;         /* [N] the border row of the factorization */
  csub_real *lin_b, *lin_r; /* [N] right-hand side and refinement residual */
  int modified;             /* the corrector reuses the last factorization of K (on_K only) */
  int reuse_ok;             /* fac holds the tangent's K at held_y (no refresh since) */
  csub_real *held_y;        /* [N] the point whose K fac holds (path_tangent_solve) */
  const csub_real *corr_from; /* the step's start of the running corrector (NULL: none) */

  /* KINSOL corrector */
  SUNContext sun;
  void *kin;
  N_Vector u, us, fs;
  SUNMatrix J;
  SUNLinearSolver LS;
  csub_real *a;   /* [N] constraint row of the current corrector */
  csub_real c;    /* its right-hand side: aᵀy = c */
  int last_cb_rc; /* our status of the last failed callback */
  char kin_msg[256];
  long kin_setup_nni;  /* KINSOL iteration of the last setup in the running KINSol call */
  long kin_forced;     /* iteration of a setup forced by PATH_MSBSET in it, −1 none */
  const char *cut_why; /* why path_try's last step failed (the step-cut log) */

  csub_path_options opt;
  int started;
  csub_real psi;          /* λ weight of the arc length */
  csub_real lam_scale;    /* λ scale of the residual tolerance */
  csub_real ds;           /* next step size (units of the control, > 0; 0: derive from step0) */
  csub_real ds0;          /* the first step in control units (for the default bounds) */
  csub_real dsmin, dsmax; /* effective step bounds */
  csub_real ds_last;      /* size of the last accepted step */
  csub_real arc;          /* arc length at the current point */
  long step;              /* index of the last delivered point */
  int branch;
  int after_max;     /* a maximum of λ has been passed */
  int user_stop;     /* the point callback asked to stop */
  long n_accepted;   /* accepted steps since the start (for max_points) */
  csub_real bif_arc; /* arc length of the bifurcation point in bif */

  path_state cur, trial, lo, hi, loc; /* current, trial, bracket and located points */
  path_state bif;                     /* the last located bifurcation point of this branch */
  int have_bif;
  int bif_count;      /* bifurcations located in total */
  int pending_switch; /* run(): the bifurcation to switch at was just located */

  /* scratch */
  csub_real *x;                  /* [N] solution of the tangent system */
  csub_real *ab;                 /* [N] border row of the tangent system */
  csub_real *ypred;              /* [N] */
  csub_real *vec1, *vec2, *vec3; /* [n] inverse iteration */
  csub_real *eigvec;             /* [n] last eigenvector (warm start) */
  csub_real *outv;               /* [n_outputs] */

  csub_path_result res;
};

/* path_create.c */
int path_apply_defaults(csub_context *ctx, const csub_path_options *in, csub_path_options *out);

/* path_corrector.c: KINSOL with the bordered solver of path_linear.c */
/* The modified corrector's refresh at the latest after this many iterations (KINSOL's
 * KINSetMaxSetupCalls). */
#define PATH_MSBSET 10
int path_kinsol_setup(csub_path *P);
void path_kinsol_free(csub_path *P);
/* Converge y (in: predictor, out: solution) under the constraint P->a, P->c; cref is
 * the size of the constraint's increment (scales its residual row).
 * Returns CSUB_OK, CSUB_ECONV (recoverable) or a fatal callback code. */
int path_correct(csub_path *P, csub_real *y, csub_real cref, int *iters);

/* path_linear.c: B x = b for B = [K −p; cᵀ] on the chosen backend */
int path_linear_create(csub_path *P);
void path_linear_free(csub_path *P);
/* K(y) into P->K (the problem's tangent callback), counting the evaluations. */
int path_eval_tangent(csub_path *P, const csub_real *y);
/* Factor B (its values; P->K must hold K's) with border row c [N]. CSUB_ESINGULAR if B is. */
int path_linear_factor(csub_path *P, const csub_sparse *B, const csub_real *c);
/* x ← B⁻¹ x, x [N]. */
int path_linear_solve(csub_path *P, csub_real *x);
/* The factorization of K held (on_K, of the current P->K) with a new border row c: the
 * modified corrector's first iterations. CSUB_EUNAVAIL where none is held (KLU on B, K
 * singular, a tangent evaluated since) or the elimination breaks down with this c. */
int path_linear_reborder(csub_path *P, const csub_real *c);
/* The modified corrector's matrix at s: K(s) factored unless fac holds it already (after
 * a location fac holds the located point's K; on resume nothing). So every step starts
 * from the K of its start point, and a resumed path repeats the uninterrupted one. */
int path_hold_at(csub_path *P, path_state *s);
/* Sign and ln|det B| of the last factorization. */
int path_linear_det(const csub_path *P, int *sign, double *log_abs_det);
/* A factorization of the current P->K (NULL with *rc on failure; *rc = CSUB_ESINGULAR with
 * the object when K is singular). */
csub_factor *path_linear_factor_K(csub_path *P, int *rc);
/* Negative eigenvalues of the current P->K from an LDLᵀ; CSUB_EUNAVAIL without one. */
int path_linear_inertia(csub_path *P, csub_index *n_neg);
csub_factor_backend path_linear_backend(const csub_path *P);
/* Numeric factorizations of B (or K for it) and symbolic analyses of the path's solver. */
void path_linear_stats(const csub_path *P, long *n_factor, long *n_analyze);

/* path_tangent.c */
csub_real path_dot(const csub_path *P, const csub_real *u, const csub_real *v);
csub_real path_norm(const csub_path *P, const csub_real *u);
/* Fill B from K's current values, −p and the border row `a` [N]. */
void path_fill_bordered(csub_path *P, csub_real *values, const csub_real *a);
/* At y: K(z), B with border row a, factor, x = B⁻¹ e_N, det K sign and log|det|.
 * On return s->t is NOT set (x is in P->x). Returns CSUB_OK, CSUB_ESINGULAR, callback codes. */
int path_tangent_solve(csub_path *P, const csub_real *y, const csub_real *a, path_state *s);
/* Unstable directions of the current P->K (−1 if too large) and eig_min, into s. */
int path_stability(csub_path *P, path_state *s);
/* Inverse iteration for the eigenvector of K x = μ M x nearest 0 at z (K evaluated
 * by the caller into P->K). Returns μ and the vector in P->eigvec. */
int path_inverse_iteration(csub_path *P, int max_iter, csub_real *mu);

/* path_step.c */
/* Effective ds_min / ds_max from the options and the first step ds0. */
void path_step_bounds(csub_path *P, csub_real ds0);
void path_state_copy(const csub_path *P, path_state *dst, const path_state *src);
int path_deliver(csub_path *P, const path_state *s, csub_path_point_type type, csub_real arc,
                 csub_real ds);
/* Corrector + tangent for a step of size h (control units, > 0) from `from` along its
 * tangent, into s. Returns CSUB_OK, CSUB_ECONV (cut the step), CSUB_ESINGULAR (converged,
 * but the bordered matrix is singular there: no tangent), callback codes. */
int path_try(csub_path *P, const path_state *from, csub_real h, path_state *s);
/* Tangent at s->y with the border of the control (tprev NULL: the start, border e_λ),
 * oriented; sets s->t, det sign and log|det|. */
int path_tangent_at(csub_path *P, path_state *s, const csub_real *tprev);
/* Stop checks and checkpoint after a delivered current point. */
void path_after_point(csub_path *P, csub_path_stop *stop);

/* path_locate.c */
/* Locate the critical point inside the accepted step cur → trial of size h and deliver it. */
int path_locate(csub_path *P, csub_real h, int bifurcation);

#endif
