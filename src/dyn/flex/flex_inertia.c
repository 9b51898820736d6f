/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Equations of motion of a flexible body on its free frame: residual rows, Jacobian block, energy. */
#include <math.h>
#include <string.h>

#include "corosub/so3.h"
#include "dyn/flex/flex_impl.h"

/*
 * Lagrangian (seed Eqs. 17–19, 22–24): with ξ = (v_0, Ω), v_0 = Rᵀẋ (frame components),
 * u = q̇, the corotated total velocity w = Γξ + Pu + S(Ω)Pq gives T = ½ wᵀMw; the
 * momenta conjugate to v_0, Ω and u are
 *
 *   π = Γ_tᵀMw,   h = (Γ_r + [S_mPq])ᵀMw,   ρ = PᵀMw,
 *
 * and in the constant reduced operators (flex_body.c), a_m = PᵀS_mMw:
 *
 *   Γᵀ M w = RB ξ + Cᵀu − Σ_m Ω_m D_mᵀ q,   a_m = D_m ξ − G_mᵀ u + Σ_l Ω_l E_ml q,
 *   h_m = (ΓᵀMw)_{3+m} − q·a_m,             ρ = M̄u + Cξ + Σ_l Ω_l G_l q,
 *   ∂T/∂q = −Σ_m Ω_m a_m.
 *
 * Hamilton's principle with δR = Rϑ̃, δΩ = ϑ̇ + Ω×ϑ (seed A16) and δv_0 = Rᵀδẋ + v_0×ϑ
 * gives (forces global, moments in frame axes, constraint terms added by the joints)
 *
 *   d/dt(R π) = f,    ḣ + Ω×h + v_0×π = τ,    ρ̇ + Σ_m Ω_m a_m + f̄_int(q) = 0.
 *
 * The time derivatives come from the hyper-dual part ε₁ with the rates
 * (v̇_0 = Rᵀv' − Ω×v_0, Ω', q̇ = u, u'), the Jacobian columns from ε₂ along one state
 * direction (δy = e_d, δy' = c_j e_d together: one column of dF/dy + c_j dF/dy').
 */

/* y_c += s A x_c for the 4 components (A nr × nc column-major; x 4 × nc, y 4 × nr). */
static void hv_matvec(int nr, int nc, const csub_real *A, const csub_real *x, csub_real s,
                      csub_real *y)
{
  for (int c = 0; c < 4; c++) {
    const csub_real *xc = x + (size_t)c * nc;
    csub_real *yc = y + (size_t)c * nr;
    for (int j = 0; j < nc; j++) {
      csub_real xj = s * xc[j];
      if (xj == 0) continue;
      const csub_real *col = A + (size_t)nr * j;
      for (int i = 0; i < nr; i++) yc[i] += col[i] * xj;
    }
  }
}

/* y_c += s Aᵀ x_c (A nr × nc; x 4 × nr, y 4 × nc). */
static void hv_matvec_t(int nr, int nc, const csub_real *A, const csub_real *x, csub_real s,
                        csub_real *y)
{
  for (int c = 0; c < 4; c++) {
    const csub_real *xc = x + (size_t)c * nr;
    csub_real *yc = y + (size_t)c * nc;
    int any = 0;
    for (int i = 0; i < nr && !any; i++) any = xc[i] != 0;
    if (!any) continue;
    for (int j = 0; j < nc; j++) {
      const csub_real *col = A + (size_t)nr * j;
      csub_real t = 0;
      for (int i = 0; i < nr; i++) t += col[i] * xc[i];
      yc[j] += s * t;
    }
  }
}

/* y += a x (hyper-dual scalar times hyper-dual vector). */
static void hv_axpy(int len, fhd a, const csub_real *x, csub_real *y)
{
  const csub_real *x0 = x, *x1 = x + len, *x2 = x + 2 * len, *x3 = x + 3 * len;
  csub_real *y0 = y, *y1 = y + len, *y2 = y + 2 * len, *y3 = y + 3 * len;
  for (int i = 0; i < len; i++) {
    y0[i] += a.c[0] * x0[i];
    y1[i] += a.c[0] * x1[i] + a.c[1] * x0[i];
    y2[i] += a.c[0] * x2[i] + a.c[2] * x0[i];
    y3[i] += a.c[0] * x3[i] + a.c[1] * x2[i] + a.c[2] * x1[i] + a.c[3] * x0[i];
  }
}

static fhd hv_dot(int len, const csub_real *x, const csub_real *y)
{
  fhd r = {{0, 0, 0, 0}};
  for (int i = 0; i < len; i++) {
    csub_real a0 = x[i], a1 = x[len + i], a2 = x[2 * len + i], a3 = x[3 * len + i];
    csub_real b0 = y[i], b1 = y[len + i], b2 = y[2 * len + i], b3 = y[3 * len + i];
    r.c[0] += a0 * b0;
    r.c[1] += a0 * b1 + a1 * b0;
    r.c[2] += a0 * b2 + a2 * b0;
    r.c[3] += a0 * b3 + a1 * b2 + a2 * b1 + a3 * b0;
  }
  return r;
}

static fhd hv_get(const csub_real *x, int len, int i)
{
  return (fhd){{x[i], x[len + i], x[2 * len + i], x[3 * len + i]}};
}

static void cross(const csub_real a[3], const csub_real b[3], csub_real o[3])
{
  csub_real t0 = a[1] * b[2] - a[2] * b[1], t1 = a[2] * b[0] - a[0] * b[2],
            t2 = a[0] * b[1] - a[1] * b[0];
  o[0] = t0, o[1] = t1, o[2] = t2;
}

/* Momenta of flexible body b from xi (4 × 6: v_0, Ω) and b->hq, b->hu (4 × n): gm = ΓᵀMw
 * (4 × 6), h (4 × 3), b->hrho = ρ, b->ha = a_m (3 × 4n), b->hcq = Σ Ω_m a_m. */
static void momenta(flex_body *b, const csub_real xi[24], csub_real gm[24], csub_real h[12])
{
  const int n = b->n;
  const size_t n4 = 4 * (size_t)n;
  fhd om[3];
  for (int l = 0; l < 3; l++) om[l] = hv_get(xi, 6, 3 + l);
  for (int m = 0; m < 3; m++) {
    csub_real *a = b->ha + n4 * m;
    memset(a, 0, n4 * sizeof *a);
    hv_matvec(n, 6, b->D[m], xi, 1, a);
    hv_matvec_t(n, n, b->G[m], b->hu, -1, a);
    for (int l = 0; l < 3; l++) {
      memset(b->ht, 0, n4 * sizeof *b->ht);
      hv_matvec(n, n, b->E[3 * m + l], b->hq, 1, b->ht);
      hv_axpy(n, om[l], b->ht, a);
    }
  }
  memset(gm, 0, 24 * sizeof *gm);
  hv_matvec(6, 6, b->RB, xi, 1, gm);
  hv_matvec_t(n, 6, b->C, b->hu, 1, gm);
  for (int m = 0; m < 3; m++) {
    csub_real t6[24] = {0};
    hv_matvec_t(n, 6, b->D[m], b->hq, 1, t6);
    fhd mo = {{-om[m].c[0], -om[m].c[1], -om[m].c[2], -om[m].c[3]}};
    hv_axpy(6, mo, t6, gm);
  }
  for (int m = 0; m < 3; m++) {
    fhd qa = hv_dot(n, b->hq, b->ha + n4 * m);
    for (int c = 0; c < 4; c++) h[3 * c + m] = gm[6 * c + 3 + m] - qa.c[c];
  }
  memset(b->hrho, 0, n4 * sizeof *b->hrho);
  hv_matvec(n, n, b->Mr, b->hu, 1, b->hrho);
  hv_matvec(n, 6, b->C, xi, 1, b->hrho);
  for (int l = 0; l < 3; l++) {
    memset(b->ht, 0, n4 * sizeof *b->ht);
    hv_matvec(n, n, b->G[l], b->hq, 1, b->ht);
    hv_axpy(n, om[l], b->ht, b->hrho);
  }
  memset(b->hcq, 0, n4 * sizeof *b->hcq);
  for (int m = 0; m < 3; m++) hv_axpy(n, om[m], b->ha + n4 * m, b->hcq);
}

/* One state direction of a Jacobian column: (δy, δy') = (sy e_d, syp e_d). */
enum { FD_NONE = 0, FD_TH, FD_V, FD_OM, FD_Q, FD_U };
typedef struct fdir {
  int kind, k;
  csub_real th[3]; /* FD_TH: the body increment ϑ = T(θ) e_k */
  csub_real sy, syp;
} fdir;

/* Hyper-dual inputs xi, b->hq, b->hu at (y, y') along direction d. */
static void inputs(const csub_rigid *s, flex_body *b, const csub_real *y, const csub_real *yp,
                   const fdir *d, const csub_real R[9], csub_real xi[24])
{
  const int n = b->n;
  const csub_real *yb = y + RB_N * b->body, *ypb = yp + RB_N * b->body;
  const csub_real *v = yb + RB_V, *om = yb + RB_OM, *vp = ypb + RB_V, *omp = ypb + RB_OM;
  const csub_real *q = y + b->off, *u = q + n, *up = yp + b->off + n;
  (void)s;
  csub_real v0[3], rvp[3], wv[3];
  csub_so3_rotate_t(R, v, v0);
  csub_so3_rotate_t(R, vp, rvp);
  cross(om, v0, wv);
  memset(xi, 0, 24 * sizeof *xi);
  for (int i = 0; i < 3; i++) {
    xi[i] = v0[i];
    xi[3 + i] = om[i];
    xi[6 + i] = rvp[i] - wv[i];
    xi[9 + i] = omp[i];
  }
  memset(b->hq, 0, 4 * (size_t)n * sizeof *b->hq);
  memset(b->hu, 0, 4 * (size_t)n * sizeof *b->hu);
  memcpy(b->hq, q, (size_t)n * sizeof *q);
  memcpy(b->hq + n, u, (size_t)n * sizeof *u);
  memcpy(b->hu, u, (size_t)n * sizeof *u);
  memcpy(b->hu + n, up, (size_t)n * sizeof *up);
  if (!d || d->kind == FD_NONE) return;
  csub_real e[3] = {0, 0, 0}, t1[3], t2[3];
  switch (d->kind) {
  case FD_TH:
    cross(v0, d->th, t1);  /* δv_0 = v_0 × ϑ */
    cross(rvp, d->th, t2); /* δ(Rᵀv') = (Rᵀv') × ϑ */
    cross(om, t1, wv);
    for (int i = 0; i < 3; i++) {
      xi[12 + i] = t1[i];
      xi[18 + i] = t2[i] - wv[i];
    }
    break;
  case FD_V:
    for (int i = 0; i < 3; i++) e[i] = R[3 * d->k + i]; /* Rᵀ e_k */
    cross(om, e, wv);
    for (int i = 0; i < 3; i++) {
      xi[12 + i] = d->sy * e[i];
      xi[18 + i] = d->syp * e[i] - d->sy * wv[i];
    }
    break;
  case FD_OM:
    e[d->k] = d->sy;
    cross(e, v0, t1);
    xi[15 + d->k] = d->sy;
    xi[21 + d->k] = d->syp;
    for (int i = 0; i < 3; i++) xi[18 + i] -= t1[i];
    break;
  case FD_Q:
    b->hq[2 * n + d->k] = d->sy;
    break;
  case FD_U:
    b->hu[2 * n + d->k] = d->sy;
    b->hu[3 * n + d->k] = d->syp;
    b->hq[3 * n + d->k] = d->sy;
    break;
  }
}

/* f̄_int(q) (and K̄ if K != NULL) with q_frame = 0 (the frame columns clamped). */
static int internal(flex_body *b, const csub_real *q, csub_real *f, csub_real *K)
{
  memset(b->qf, 0, (size_t)b->nf * sizeof *b->qf);
  memcpy(b->qf + b->nf, q, (size_t)b->n * sizeof *q);
  int rc = csub_reduced_force_tangent(b->red, b->qf, f ? b->ff : NULL, K ? b->Kf : NULL, b->work);
  if (rc) return rc == CSUB_ERECOVERABLE ? rc : CSUB_ERECOVERABLE;
  if (f) memcpy(f, b->ff + b->nf, (size_t)b->n * sizeof *f);
  if (K)
    for (int j = 0; j < b->n; j++)
      memcpy(K + (size_t)b->n * j, b->Kf + (size_t)b->ntot * (b->nf + j) + b->nf,
             (size_t)b->n * sizeof *K);
  return CSUB_OK;
}

/* First mass moment about the frame origin, frame axes: ν(q) = s + C_tᵀ q, with the static
 * moment s of the reference geometry from RB_tr = Γ_tᵀMΓ_r = −s̃. */
static void mass_moment(const flex_body *b, const csub_real *q, csub_real nu[3])
{
  const csub_real *RB = b->RB;
  nu[0] = -RB[2 + 6 * 4]; /* −RB_tr[2,1] */
  nu[1] = -RB[0 + 6 * 5]; /* −RB_tr[0,2] */
  nu[2] = -RB[1 + 6 * 3]; /* −RB_tr[1,0] */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < b->n; j++) nu[i] += b->C[j + (size_t)b->n * i] * q[j];
}

/* Gravity (uniform g, global): V = −gᵀ(m x + R ν(q)), so the rows get +m g... with the
 * residual's sign: v rows −m g, Ω rows −ν × g_0, u rows −C_t g_0 (g_0 = Rᵀg); derivatives
 * δg_0 = g_0 × ϑ, δν = C_tᵀ δq. */
static void gravity_rows(const csub_rigid *s, const flex_body *b, const csub_real *y,
                         const csub_real R[9], const fdir *d, csub_real *val, csub_real *der)
{
  const csub_real *g = s->opts.gravity;
  if (g[0] == 0 && g[1] == 0 && g[2] == 0) return;
  const int n = b->n;
  csub_real g0[3], nu[3], t[3], dg[3] = {0, 0, 0}, dnu[3] = {0, 0, 0};
  csub_so3_rotate_t(R, g, g0);
  mass_moment(b, y + b->off, nu);
  if (d && d->kind == FD_TH) cross(g0, d->th, dg);
  if (d && d->kind == FD_Q)
    for (int i = 0; i < 3; i++) dnu[i] = d->sy * b->C[d->k + (size_t)n * i];
  for (int i = 0; i < 3; i++) val[i] -= b->RB[0] * g[i];
  cross(nu, g0, t);
  for (int i = 0; i < 3; i++) val[3 + i] -= t[i];
  csub_real t1[3], t2[3];
  cross(dnu, g0, t1);
  cross(nu, dg, t2);
  for (int i = 0; i < 3; i++) der[3 + i] -= t1[i] + t2[i];
  for (int j = 0; j < n; j++) {
    csub_real c = 0, cd = 0;
    for (int i = 0; i < 3; i++) {
      c += b->C[j + (size_t)n * i] * g0[i];
      cd += b->C[j + (size_t)n * i] * dg[i];
    }
    val[6 + j] -= c;
    der[6 + j] -= cd;
  }
}

/* Dynamic rows (v: 3 global, Ω: 3 frame, u: n) without f̄_int, value and derivative along d. */
static void dyn_rows(const csub_rigid *s, flex_body *b, const csub_real *y, const csub_real *yp,
                     const fdir *d, csub_real *val, csub_real *der)
{
  const rigid_body *B = &s->body[b->body];
  const int n = b->n;
  csub_real R[9], xi[24], gm[24], h[12];
  csub_rigid_rotation(s, b->body, y, R);
  inputs(s, b, y, yp, d, R, xi);
  momenta(b, xi, gm, h);
  csub_real pv[3], pd[3], pr[3], prd[3], ov[3], od[3], vv[3], vd[3], hv[3], hd[3], hr[3], hrd[3];
  for (int i = 0; i < 3; i++) {
    pv[i] = gm[i], pr[i] = gm[6 + i], pd[i] = gm[12 + i], prd[i] = gm[18 + i];
    vv[i] = xi[i], vd[i] = xi[12 + i];
    ov[i] = xi[3 + i], od[i] = xi[15 + i];
    hv[i] = h[i], hr[i] = h[3 + i], hd[i] = h[6 + i], hrd[i] = h[9 + i];
  }
  /* X = π̇ + Ω × π, translation row R X − f */
  csub_real X[3], Xd[3], t1[3], t2[3], tg[3];
  cross(ov, pv, t1);
  for (int i = 0; i < 3; i++) X[i] = pr[i] + t1[i];
  cross(od, pv, t1);
  cross(ov, pd, t2);
  for (int i = 0; i < 3; i++) Xd[i] = prd[i] + t1[i] + t2[i];
  if (d && d->kind == FD_TH) {
    cross(d->th, X, t1);
    for (int i = 0; i < 3; i++) Xd[i] += t1[i];
  }
  csub_so3_rotate(R, X, val);
  csub_so3_rotate(R, Xd, der);
  for (int i = 0; i < 3; i++) val[i] -= B->f[i];
  /* rotation row ḣ + Ω×h + v_0×π − τ_b − Rᵀτ_g */
  csub_so3_rotate_t(R, B->tg, tg);
  csub_real a1[3], a2[3];
  cross(ov, hv, a1);
  cross(vv, pv, a2);
  for (int i = 0; i < 3; i++) val[3 + i] = hr[i] + a1[i] + a2[i] - B->tb[i] - tg[i];
  cross(od, hv, a1);
  cross(ov, hd, a2);
  cross(vd, pv, t1);
  cross(vv, pd, t2);
  for (int i = 0; i < 3; i++) der[3 + i] = hrd[i] + a1[i] + a2[i] + t1[i] + t2[i];
  if (d && d->kind == FD_TH) {
    cross(tg, d->th, t1);
    for (int i = 0; i < 3; i++) der[3 + i] -= t1[i];
  }
  /* elastic rows ρ̇ + Σ Ω_m a_m (f̄_int added by the caller) */
  for (int i = 0; i < n; i++) {
    val[6 + i] = b->hrho[n + i] + b->hcq[i];
    der[6 + i] = b->hrho[3 * n + i] + b->hcq[2 * n + i];
  }
  gravity_rows(s, b, y, R, d, val, der);
  if (b->Cd) { /* Rayleigh damping of the elastic coordinates: + C_d u */
    const csub_real *u = y + b->off + n;
    for (int j = 0; j < n; j++) {
      const csub_real *col = b->Cd + (size_t)n * j;
      for (int i = 0; i < n; i++) val[6 + i] += col[i] * u[j];
    }
    if (d && d->kind == FD_U)
      for (int i = 0; i < n; i++) der[6 + i] += d->sy * b->Cd[i + (size_t)n * d->k];
  }
}

static int finite_n(const csub_real *a, csub_index n)
{
  for (csub_index i = 0; i < n; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

int csub_flex_body_residual(csub_rigid *s, int k, csub_real t, const csub_real *y,
                            const csub_real *yp, csub_real *F)
{
  (void)t;
  flex_body *b = &s->flex->fb[k];
  const int n = b->n;
  const csub_real *yb = y + RB_N * b->body, *ypb = yp + RB_N * b->body;
  csub_real *Fb = F + RB_N * b->body, *Fq = F + b->off, Tt[3];
  if (!finite_n(y + b->off, 2 * n) || !finite_n(yb, RB_N)) return CSUB_ERECOVERABLE;
  csub_so3_tangent_apply(yb + RB_TH, ypb + RB_TH, Tt);
  for (int i = 0; i < 3; i++) {
    Fb[RB_X + i] = ypb[RB_X + i] - yb[RB_V + i];
    Fb[RB_TH + i] = Tt[i] - yb[RB_OM + i];
  }
  for (int i = 0; i < n; i++) Fq[i] = yp[b->off + i] - y[b->off + n + i];
  int rc = internal(b, y + b->off, b->fint, NULL);
  if (rc) return rc;
  /* dynamic rows into a scratch of 6 + n: the body's v, Ω rows and the u rows */
  csub_real *val = s->flex->col, *der = s->flex->col + 6 + n;
  dyn_rows(s, b, y, yp, NULL, val, der);
  for (int i = 0; i < 3; i++) {
    Fb[RB_V + i] = val[i];
    Fb[RB_OM + i] = val[3 + i];
  }
  for (int i = 0; i < n; i++) Fq[n + i] = val[6 + i] + b->fint[i];
  return CSUB_OK;
}

/* Local block of flexible body k: dofs [body 12 | q (n) | u (n)], ld = 12 + 2n, col-major. */
int csub_flex_body_block(csub_rigid *s, int k, const csub_real *y, const csub_real *yp,
                         csub_real cj, csub_real *L, int ld)
{
  flex_body *b = &s->flex->fb[k];
  const int n = b->n, iq = RB_N, iu = RB_N + n;
  const csub_real *yb = y + RB_N * b->body, *ypb = yp + RB_N * b->body;
  memset(L, 0, sizeof(csub_real) * (size_t)ld * ld);
#define AT(i, j) L[(i) + (size_t)ld * (j)]
  csub_real T[9], D[9];
  csub_so3_tangent(yb + RB_TH, T);
  csub_so3_tangent_apply_deriv(yb + RB_TH, ypb + RB_TH, D);
  for (int i = 0; i < 3; i++) {
    AT(RB_X + i, RB_X + i) = cj;
    AT(RB_X + i, RB_V + i) = -1;
    AT(RB_TH + i, RB_OM + i) = -1;
    for (int j = 0; j < 3; j++) AT(RB_TH + i, RB_TH + j) = D[3 * i + j] + cj * T[3 * i + j];
  }
  for (int i = 0; i < n; i++) {
    AT(iq + i, iq + i) = cj;
    AT(iq + i, iu + i) = -1;
  }
  int rc = internal(b, y + b->off, NULL, b->K);
  if (rc) return rc;
  csub_real *val = s->flex->col, *der = s->flex->col + 6 + n;
  /* dynamic rows: local row of entry r of dyn_rows */
  for (int c = 0; c < 6 + 2 * n + 3; c++) {
    fdir d = {.sy = 1, .syp = cj};
    int lc;
    if (c < 3) { /* θ_c: ϑ = T e_c */
      d.kind = FD_TH;
      for (int i = 0; i < 3; i++) d.th[i] = T[3 * i + c];
      lc = RB_TH + c;
    } else if (c < 6) {
      d.kind = FD_V, d.k = c - 3, lc = RB_V + c - 3;
    } else if (c < 9) {
      d.kind = FD_OM, d.k = c - 6, lc = RB_OM + c - 6;
    } else if (c < 9 + n) {
      d.kind = FD_Q, d.k = c - 9, lc = iq + c - 9;
    } else {
      d.kind = FD_U, d.k = c - 9 - n, lc = iu + c - 9 - n;
    }
    dyn_rows(s, b, y, yp, &d, val, der);
    for (int i = 0; i < 3; i++) {
      AT(RB_V + i, lc) = der[i];
      AT(RB_OM + i, lc) = der[3 + i];
    }
    for (int i = 0; i < n; i++) AT(iu + i, lc) = der[6 + i];
    if (d.kind == FD_Q)
      for (int i = 0; i < n; i++) AT(iu + i, lc) += b->K[i + (size_t)n * d.k];
  }
#undef AT
  return finite_n(L, (csub_index)ld * ld) ? CSUB_OK : CSUB_ERECOVERABLE;
}

int csub_flex_mass_matrix(csub_rigid *s, int k, const csub_real *y, csub_real *Mt)
{
  flex_body *b = &s->flex->fb[k];
  const int n = b->n, m = 6 + n;
  csub_real *val = s->flex->col, *der = s->flex->col + 6 + n;
  for (int c = 0; c < m; c++) {
    fdir d = {.sy = 0, .syp = 1};
    if (c < 3)
      d.kind = FD_V, d.k = c;
    else if (c < 6)
      d.kind = FD_OM, d.k = c - 3;
    else
      d.kind = FD_U, d.k = c - 6;
    dyn_rows(s, b, y, y, &d, val, der); /* y' does not enter the derivative */
    memcpy(Mt + (size_t)m * c, der, (size_t)m * sizeof *Mt);
  }
  return CSUB_OK;
}

/* Momenta at the state only (no rates): gm, h in comp 0. */
static void state_momenta(const csub_rigid *s, flex_body *b, const csub_real *y, csub_real R[9],
                          csub_real xi[24], csub_real gm[24], csub_real h[12])
{
  csub_rigid_rotation(s, b->body, y, R);
  inputs(s, b, y, y, NULL, R, xi);
  momenta(b, xi, gm, h);
}

void csub_flex_energy(const csub_rigid *s, int k, const csub_real *y, csub_real *T, csub_real *W)
{
  flex_body *b = &s->flex->fb[k]; /* workspaces are scratch */
  const int n = b->n;
  csub_real R[9], xi[24], gm[24], h[12];
  state_momenta(s, b, y, R, xi, gm, h);
  const csub_real *q = y + b->off, *u = q + n;
  csub_real t2 = 0;
  for (int i = 0; i < 6; i++) t2 += xi[i] * gm[i];
  for (int i = 0; i < n; i++) t2 += u[i] * b->hrho[i];
  for (int m = 0; m < 3; m++) {
    const csub_real *a = b->ha + 4 * (size_t)n * m;
    csub_real qa = 0;
    for (int i = 0; i < n; i++) qa += q[i] * a[i];
    t2 -= xi[3 + m] * qa;
  }
  if (T) *T = 0.5 * t2;
  if (W) {
    memset(b->qf, 0, (size_t)b->ntot * sizeof *b->qf);
    memcpy(b->qf + b->nf, q, (size_t)n * sizeof *q);
    if (csub_reduced_energy(b->red, b->qf, W, b->work)) *W = NAN;
  }
}

csub_real csub_flex_gravity_potential(const csub_rigid *s, int k, const csub_real *y)
{
  const flex_body *b = &s->flex->fb[k];
  const csub_real *g = s->opts.gravity, *x = y + RB_N * b->body + RB_X;
  csub_real R[9], nu[3], Rnu[3], V = 0;
  csub_rigid_rotation(s, b->body, y, R);
  mass_moment(b, y + b->off, nu);
  csub_so3_rotate(R, nu, Rnu);
  for (int i = 0; i < 3; i++) V -= g[i] * (b->RB[0] * x[i] + Rnu[i]);
  return V;
}

void csub_flex_momentum(const csub_rigid *s, int k, const csub_real *y, csub_real p[3],
                        csub_real L[3])
{
  flex_body *b = &s->flex->fb[k];
  csub_real R[9], xi[24], gm[24], h[12], Rh[3], xp[3];
  state_momenta(s, b, y, R, xi, gm, h);
  csub_so3_rotate(R, gm, p);
  csub_so3_rotate(R, h, Rh);
  cross(y + RB_N * b->body + RB_X, p, xp);
  for (int i = 0; i < 3; i++) L[i] = xp[i] + Rh[i];
}
