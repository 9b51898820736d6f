/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of the flexible (reduced-substructure) bodies of csub_rigid, their joints and laws. */
#ifndef CSUB_FLEX_IMPL_H
#define CSUB_FLEX_IMPL_H

#include "corosub/reduce.h"
#include "dyn/rigid/rigid_impl.h"

/* ------------------------------------------------------------ hyper-duals
 * A "hyper-dual vector" of length len is stored as 4 consecutive arrays of len
 * reals: component 0 the value, 1 the time derivative (ε₁), 2 the derivative along
 * one Jacobian direction (ε₂), 3 the mixed part (ε₁ε₂). The time derivative of a
 * momentum and its derivative along a state direction come out of one evaluation. */
typedef struct fhd {
  double c[4];
} fhd;

/* An interface of a flexible body: a fe point whose rows of P give its displacement
 * u_I = Φ_u q and small rotation θ_I = Φ_θ q in the frame (seed Eq. 1). */
typedef struct flex_iface {
  csub_index point;
  csub_real X[3]; /* reference position relative to the frame origin, frame axes [m] */
  csub_real *Phi; /* 6 × n, row-major: rows 0..2 Φ_u, 3..5 Φ_θ (zero rows: eliminated dof) */
} flex_iface;

/* A flexible body: a csub_rigid body (the frame, seed Eqs. 1–2) carrying the reduced
 * coordinates q of a csub_reduced (its non-frame columns P; q_frame clamped). */
typedef struct flex_body {
  csub_index body;         /* index of the carrying rigid body (its pose is the frame) */
  const csub_reduced *red; /* not owned */
  csub_fe_model *fe;       /* not owned */
  int n, ntot, nf;         /* coordinates, columns of Ψ, frame columns */
  csub_index N;
  const csub_real *P;                     /* N × n view into Ψ */
  csub_real origin[3];                    /* frame origin, model coordinates [m] */
  csub_real *Mr, *G[3], *E[9], *C, *D[3]; /* M̄, PᵀMS_mP, PᵀS_mMS_lP (n²), PᵀMΓ, PᵀS_mMΓ (n × 6) */
  csub_real RB[36];   /* ΓᵀMΓ + hub mass/inertia at the origin (6 × 6, column-major) */
  csub_real *Cd;      /* Rayleigh damping α M̄ + β Ā_lin (n²), NULL = none */
  csub_real *q0, *u0; /* initial coordinates and rates */
  csub_index off;     /* state offset of q (u follows at off + n) */
  flex_iface *ifc;
  int nifc, cap_ifc;
  /* workspaces (sized at creation) */
  csub_real *qf, *ff, *Kf, *work, *K, *fint; /* ntot, ntot, ntot², max(work, ntot²), n², n */
  csub_real *hq, *hu, *hrho, *hcq, *ha, *ht; /* 4n each; ha 3 × 4n; ht 4n */
} flex_body;

/* One side of a flexible joint: a body's frame (iface < 0), an interface of a flexible
 * body, or the ground (body < 0). */
typedef struct flex_side {
  csub_index body;
  int fb;    /* flexible body index or −1 */
  int iface; /* interface of fb or −1 */
} flex_side;

typedef struct flex_joint {
  int driver;     /* 0: joint rows of jt; 1: rheonomic angle driver (one row) */
  rigid_joint jt; /* rows and body-fixed data in the sides' (virtual) frames */
  flex_side a, b;
  int nrows;
  csub_index row0; /* first row among all constraint rows */
  /* driver: g = (R_a u)·exp(ψ(t) ã) w0 = sin(φ − ψ) about the global axis */
  csub_real axis[3], u[3], w0[3];
  csub_rigid_law_fn law;
  void *user;
} flex_joint;

typedef struct flex_torque {
  csub_index body;
  csub_real axis[3]; /* global */
  csub_rigid_law_fn law;
  void *user;
} flex_torque;

struct csub_flex {
  flex_body *fb;
  int nfb, cap_fb;
  flex_joint *fj;
  int nfj, cap_fj;
  flex_torque *tl;
  int ntl, cap_tl;
  int *of_body;           /* [nb] flexible body index or −1 (built at init) */
  csub_index nc_rigid;    /* rows of the rigid joints (the flexible ones follow) */
  csub_index n_flex_dofs; /* Σ 2 n */
  int nloc_max;           /* largest local block of a flexible joint */
  csub_real *L;           /* nloc_max² (and body blocks) */
  csub_index *dofs;       /* nloc_max */
  csub_real *col;         /* scratch: 3 nloc_max + 3 (6 + n_max) (ϑ columns, rows) */
  rdual *rbuf;            /* 6 + n_max generalized forces */
};

/* flex_body.c */
int csub_flex_layout(csub_rigid *s); /* offsets, rows, workspaces (at init) */
void csub_flex_free(struct csub_flex **f);
int csub_flex_is_flex(const csub_rigid *s, csub_index b); /* flexible body index or −1 */
/* Interface of flexible body k at fe point p, created on first use (index into ifc). */
int csub_flex_iface(csub_rigid *s, int k, csub_index p, int *out);
/* Write the initial q, q̇ of every flexible body into s->y (at init). */
void csub_flex_initial_state(csub_rigid *s);

/* flex_inertia.c: the flexible bodies' rows (seed Eqs. 17–19, 22–24, A16) */
int csub_flex_body_residual(csub_rigid *s, int k, csub_real t, const csub_real *y,
                            const csub_real *yp, csub_real *F);
int csub_flex_body_block(csub_rigid *s, int k, const csub_real *y, const csub_real *yp,
                         csub_real cj, csub_real *L, int ld);
/* ∂(dynamic rows)/∂(v', Ω', u'): the mass matrix in (v global, Ω body, u), (6+n)² col-major */
int csub_flex_mass_matrix(csub_rigid *s, int k, const csub_real *y, csub_real *Mt);
void csub_flex_energy(const csub_rigid *s, int k, const csub_real *y, csub_real *T, csub_real *W);
/* Gravity potential −gᵀ(m x + R ν(q)) of flexible body k [J]. */
csub_real csub_flex_gravity_potential(const csub_rigid *s, int k, const csub_real *y);
void csub_flex_momentum(const csub_rigid *s, int k, const csub_real *y, csub_real p[3],
                        csub_real L[3]);

/* flex_joint.c: interface joints, drivers, torque laws */
int csub_flex_constraints_residual(csub_rigid *s, csub_real t, const csub_real *y, csub_real *F);
int csub_flex_constraints_jacobian(csub_rigid *s, csub_real t, const csub_real *y, csub_real cj);
int csub_flex_constraints_pattern(csub_rigid *s, csub_sparse_pattern *p);
/* Rows of flexible joint j: g, G w (+ g_t) and, if ds != NULL, along the state rate
 * (positions moved by the velocities, explicit time) the derivative of G w + g_t. */
void csub_flex_joint_values(const csub_rigid *s, const flex_joint *fj, csub_real t,
                            const csub_real *y, csub_real *g, csub_real *gw, csub_real *gdot);
/* Velocity matrix of flexible joint j: rows nrows × (6 [+ n]) per side into Ga, Gb
 * (row-major, leading dimension = the side's velocity count). */
void csub_flex_joint_G(const csub_rigid *s, const flex_joint *fj, csub_real t, const csub_real *y,
                       csub_real *Ga, csub_real *Gb);
int csub_flex_side_nvel(const csub_rigid *s, const flex_side *sd);

/* flex_ic.c: consistent initial conditions of a system with flexible bodies (dense) */
int csub_flex_consistent_ic(csub_rigid *s, csub_real t0);

#endif
