/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of csub_rigid and the forward-mode dual numbers its joints and springs use. */
#ifndef CSUB_RIGID_IMPL_H
#define CSUB_RIGID_IMPL_H

#include <math.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "corosub/rigid.h"

/* Per-body block of the state: x (0..2), θ (3..5), v (6..8), Ω (9..11). */
enum { RB_X = 0, RB_TH = 3, RB_V = 6, RB_OM = 9, RB_N = 12 };
/* Most rows a joint adds (clamp). */
enum { RIGID_MAX_ROWS = 6 };

typedef struct rigid_body {
  csub_real m, J[9];
  csub_real Rref[9];                    /* chart base */
  csub_real x0[3], R0[9], v0[3], w0[3]; /* state at add / init */
  csub_real f[3], tg[3], tb[3];
} rigid_body;

typedef struct rigid_joint {
  csub_rigid_joint_kind kind;
  csub_index a, b; /* b < 0: ground */
  int nrows;
  csub_index row0;        /* first constraint row */
  csub_real sa[3], sb[3]; /* joint point in body a / body b frames (b: global if ground) */
  csub_real ua[3][3];     /* body-a vectors of the dot rows / planar directions */
  csub_real wb[3][3];     /* body-b vectors of the dot rows (global if ground) */
} rigid_joint;

typedef struct rigid_spring {
  csub_index a, b;
  csub_real sa[3], sb[3];
  csub_real k, L0, c;
} rigid_spring;

struct csub_rigid {
  csub_context *ctx;
  csub_rigid_options opts;
  rigid_body *body;
  rigid_joint *joint;
  rigid_spring *spring;
  csub_index nb, nj, ns, cap_b, cap_j, cap_s;
  /* layout */
  csub_index nc;              /* constraint rows */
  csub_index ny;              /* 12 nb + 2 nc */
  csub_index off_lam, off_mu; /* 12 nb, 12 nb + nc */
  csub_sparse *J;             /* the one Jacobian pattern */
  csub_real *y, *yp;          /* current state (arrays of the N_Vectors) */
  csub_real t;
  int initialized;
  /* IDA */
  SUNContext sun;
  void *ida;
  N_Vector ny_y, ny_yp, ny_id;
  SUNMatrix A;
  SUNLinearSolver LS;
  csub_klu *klu;
  long rebases, ic_iters;
  long acc[6]; /* IDA counters before the last re-initialisation */
  int status;
  char ida_message[256];
  struct csub_flex *flex; /* flexible bodies, interface joints, laws (flex_*.c); NULL if none */
};

/* ------------------------------------------------------------ dual numbers */
/* Forward-mode derivative in one direction: value v, directional derivative d. */
typedef struct rdual {
  double v, d;
} rdual;

static inline rdual rd_c(double v) { return (rdual){v, 0}; }
static inline rdual rd_add(rdual a, rdual b) { return (rdual){a.v + b.v, a.d + b.d}; }
static inline rdual rd_sub(rdual a, rdual b) { return (rdual){a.v - b.v, a.d - b.d}; }
static inline rdual rd_mul(rdual a, rdual b) { return (rdual){a.v * b.v, a.d * b.v + a.v * b.d}; }
static inline rdual rd_scale(double s, rdual a) { return (rdual){s * a.v, s * a.d}; }
static inline rdual rd_div(rdual a, rdual b)
{
  return (rdual){a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
static inline rdual rd_sqrt(rdual a)
{
  double s = sqrt(a.v);
  return (rdual){s, a.d / (2 * s)};
}
static inline rdual rd_dot(const rdual a[3], const rdual b[3])
{
  return rd_add(rd_add(rd_mul(a[0], b[0]), rd_mul(a[1], b[1])), rd_mul(a[2], b[2]));
}
static inline void rd_cross(const rdual a[3], const rdual b[3], rdual o[3])
{
  rdual t0 = rd_sub(rd_mul(a[1], b[2]), rd_mul(a[2], b[1]));
  rdual t1 = rd_sub(rd_mul(a[2], b[0]), rd_mul(a[0], b[2]));
  rdual t2 = rd_sub(rd_mul(a[0], b[1]), rd_mul(a[1], b[0]));
  o[0] = t0, o[1] = t1, o[2] = t2;
}
/* o = R s (R dual row-major, s constant) */
static inline void rd_rot(const rdual R[9], const csub_real s[3], rdual o[3])
{
  for (int i = 0; i < 3; i++)
    o[i] = (rdual){R[3 * i].v * s[0] + R[3 * i + 1].v * s[1] + R[3 * i + 2].v * s[2],
                   R[3 * i].d * s[0] + R[3 * i + 1].d * s[1] + R[3 * i + 2].d * s[2]};
}
/* o = Rᵀ u (u dual) */
static inline void rd_rot_t(const rdual R[9], const rdual u[3], rdual o[3])
{
  rdual t[3];
  for (int j = 0; j < 3; j++)
    t[j] = rd_add(rd_add(rd_mul(R[j], u[0]), rd_mul(R[3 + j], u[1])), rd_mul(R[6 + j], u[2]));
  o[0] = t[0], o[1] = t[1], o[2] = t[2];
}

/* A pose (and velocity) of one body seen as duals along one direction. */
typedef struct rigid_pose {
  rdual x[3], R[9], v[3], w[3];
} rigid_pose;

/* Pose of body b of y with derivative direction (dx, dth (body increment ϑ),
 * dv, dw); any direction pointer may be NULL (zero). Ground: b < 0 gives x = 0, R = I. */
void csub_rigid_pose(const csub_rigid *s, csub_index b, const csub_real *y, const csub_real *dx,
                     const csub_real *dth, const csub_real *dv, const csub_real *dw, rigid_pose *p);

/* Rows of joint j: g (nrows) and G (nrows × 12, row-major: [v_a Ω_a v_b Ω_b]) as duals. */
void csub_rigid_joint_rows(const rigid_joint *jt, const rigid_pose *pa, const rigid_pose *pb,
                           rdual *g, rdual *G);

/* Generalized force of spring s: Q[12] = [F_a (global), τ_a (body), F_b, τ_b].
 * Returns CSUB_ERECOVERABLE for a degenerate (zero-length) spring. */
int csub_rigid_spring_force(const rigid_spring *sp, const rigid_pose *pa, const rigid_pose *pb,
                            rdual Q[12]);

/* Joint set-up from the global description (rigid_joint.c). */
int csub_rigid_joint_setup(csub_rigid *s, const csub_rigid_joint_desc *d, rigid_joint *jt);

/* Current orientation of body b in state y. */
void csub_rigid_rotation(const csub_rigid *s, csub_index b, const csub_real *y, csub_real R[9]);

/* Consistent initial conditions into s->y, s->yp (rigid_ic.c). */
int csub_rigid_consistent_ic(csub_rigid *s, csub_real t0);

/* IDA set-up and stepping (rigid_integrator.c). */
int csub_rigid_ida_setup(csub_rigid *s, csub_real t0); /* vectors, matrix, linear solver */
int csub_rigid_ida_start(csub_rigid *s, csub_real t0); /* IDA on the consistent state */
void csub_rigid_ida_free(csub_rigid *s);

/* Build the Jacobian pattern (rigid_residual.c). */
int csub_rigid_build_pattern(csub_rigid *s);

#endif
