/* SPDX-License-Identifier: GPL-3.0-or-later */
/* IDA's step history in a checkpoint: order, step sizes and the divided differences, so a
 * resumed run continues as the uninterrupted one would instead of restarting at order 1. */
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>
#include <ida/ida_impl.h>
#include <sundials/sundials_version.h>

#include "dyn/ida_history.h"

/* IDA's variable-order BDF keeps its past as the modified divided differences phi[0..k+1]
 * (phi[0] = y(t_n), phi[1] ~ h y', ...) with the step-size products psi, alpha, beta,
 * sigma, gamma (Brenan, Campbell & Petzold, ch. 5); IDAReInit discards them and restarts
 * at order 1 with a step that must first grow back, which on a shell model costs many
 * error-test failures (on the 20×40 tube, 12 times the cost of the rest). The API can set
 * neither, so this file reads and writes IDA's memory through ida_impl.h, which Debian
 * ships with the library: tied to SUNDIALS 6 (other versions restart as before). */
#if SUNDIALS_VERSION_MAJOR == 6
#define HAVE_HISTORY 1
int IDAInitialSetup(IDAMem IDA_mem); /* exported by libsundials_ida 6, not declared */
#else
#define HAVE_HISTORY 0
#endif

enum { NI = 6, NR = 18, NA = 5 * MXORDP1 };

struct csub_dyn_history {
  int64_t iv[NI]; /* kk, kused, knew, phase, ns, nphi */
  double rv[NR];  /* tn, hh, hused, eta, cj, cjlast, cjold, cjratio, ss, oldnrm,
                           epsNewt, toldel, h0u, tretlast, c_j of the first KLU
                           factorization, rest unused */
  double arr[NA]; /* psi, alpha, beta, sigma, gamma */
  csub_index ny;
  double *phi; /* [nphi * ny] */
};

int csub_dyn_history_write(void *ida, csub_index ny, double cj_pivots, FILE *f)
{
  int64_t iv[NI] = {0};
  double rv[NR] = {0}, arr[NA] = {0};
#if HAVE_HISTORY
  IDAMem m = (IDAMem)ida;
  int nphi = (m->ida_maxord_alloc > 3 ? m->ida_maxord_alloc : 3) + 1;
  if (m->ida_nst == 0) nphi = 0; /* nothing to continue: the reader restarts */
  int64_t iv0[NI] = {m->ida_kk, m->ida_kused, m->ida_knew, m->ida_phase, m->ida_ns, nphi};
  double rv0[NR] = {m->ida_tn,      m->ida_hh,     m->ida_hused,   m->ida_eta,     m->ida_cj,
                    m->ida_cjlast,  m->ida_cjold,  m->ida_cjratio, m->ida_ss,      m->ida_oldnrm,
                    m->ida_epsNewt, m->ida_toldel, m->ida_h0u,     m->ida_tretlast};
  memcpy(iv, iv0, sizeof iv);
  memcpy(rv, rv0, sizeof rv);
  rv[14] = cj_pivots;
  for (int j = 0; j < MXORDP1; j++) {
    arr[j] = m->ida_psi[j];
    arr[MXORDP1 + j] = m->ida_alpha[j];
    arr[2 * MXORDP1 + j] = m->ida_beta[j];
    arr[3 * MXORDP1 + j] = m->ida_sigma[j];
    arr[4 * MXORDP1 + j] = m->ida_gamma[j];
  }
#else
  (void)ida;
  rv[14] = cj_pivots;
#endif
  int ok = fwrite(iv, sizeof *iv, NI, f) == NI && fwrite(rv, sizeof *rv, NR, f) == NR &&
           fwrite(arr, sizeof *arr, NA, f) == NA;
#if HAVE_HISTORY
  for (int j = 0; ok && j < (int)iv[5]; j++)
    ok = fwrite(N_VGetArrayPointer(m->ida_phi[j]), sizeof(double), (size_t)ny, f) == (size_t)ny;
#else
  (void)ny;
#endif
  return ok ? 0 : -1;
}

void csub_dyn_history_define(void *ida)
{
#if HAVE_HISTORY
  IDAMem m = (IDAMem)ida;
  for (int j = 2; j < MXORDP1; j++)
    if (m->ida_phi[j] != NULL) N_VConst(0.0, m->ida_phi[j]);
#else
  (void)ida;
#endif
}

int csub_dyn_history_read(FILE *f, csub_index ny, csub_dyn_history **out)
{
  *out = NULL;
  csub_dyn_history *h = calloc(1, sizeof *h);
  if (h == NULL) return -1;
  h->ny = ny;
  int ok = fread(h->iv, sizeof *h->iv, NI, f) == NI && fread(h->rv, sizeof *h->rv, NR, f) == NR &&
           fread(h->arr, sizeof *h->arr, NA, f) == NA && h->iv[5] >= 0 && h->iv[5] <= MXORDP1;
  if (ok && h->iv[5] > 0) {
    h->phi = malloc((size_t)h->iv[5] * (size_t)ny * sizeof *h->phi);
    ok = h->phi &&
         fread(h->phi, sizeof *h->phi, (size_t)(h->iv[5] * ny), f) == (size_t)(h->iv[5] * ny);
  }
  if (!ok) {
    csub_dyn_history_free(&h);
    return -1;
  }
  *out = h;
  return 0;
}

double csub_dyn_history_cj_pivots(const csub_dyn_history *h) { return h ? h->rv[14] : 0; }

double csub_dyn_history_cj_setup(const csub_dyn_history *h) { return h ? h->rv[6] : 0; }

void csub_dyn_history_free(csub_dyn_history **h)
{
  if (h == NULL || *h == NULL) return;
  free((*h)->phi);
  free(*h);
  *h = NULL;
}

int csub_dyn_history_restore(void *ida, const csub_dyn_history *h, const double *y,
                             const double *yp, int factored)
{
#if HAVE_HISTORY
  IDAMem m = (IDAMem)ida;
  int nphi = (int)h->iv[5];
  int need = (m->ida_maxord_alloc > 3 ? m->ida_maxord_alloc : 3) + 1;
  if (nphi == 0 || nphi != need || (int)h->iv[0] > m->ida_maxord) return 0;
  /* what IDASolve's first call would do (error weights, linear and nonlinear solver
   * initialization), then IDA's state as it was after the last step */
  if (!m->ida_SetupDone) {
    if (IDAInitialSetup(m) != IDA_SUCCESS) return -1;
    m->ida_SetupDone = SUNTRUE;
  }
  for (int j = 0; j < nphi; j++)
    memcpy(N_VGetArrayPointer(m->ida_phi[j]), h->phi + (size_t)j * (size_t)h->ny,
           (size_t)h->ny * sizeof *h->phi);
  for (int j = 0; j < MXORDP1; j++) {
    m->ida_psi[j] = h->arr[j];
    m->ida_alpha[j] = h->arr[MXORDP1 + j];
    m->ida_beta[j] = h->arr[2 * MXORDP1 + j];
    m->ida_sigma[j] = h->arr[3 * MXORDP1 + j];
    m->ida_gamma[j] = h->arr[4 * MXORDP1 + j];
  }
  m->ida_kk = (int)h->iv[0];
  m->ida_kused = (int)h->iv[1];
  m->ida_knew = (int)h->iv[2];
  m->ida_phase = (int)h->iv[3];
  m->ida_ns = (int)h->iv[4];
  const double *r = h->rv;
  m->ida_tn = r[0];
  m->ida_hh = r[1];
  m->ida_hused = r[2];
  m->ida_eta = r[3];
  m->ida_cj = r[4];
  m->ida_cjlast = r[5];
  /* the c_j of the last set-up, when the caller has rebuilt that iteration matrix; else the
   * new process has no factorization: a cj ratio far out of IDA's band makes its first
   * Newton iteration set the linear solver up (idaNls) */
  m->ida_cjold = factored ? r[6] : 1e-3 * r[4];
  m->ida_cjratio = r[7];
  m->ida_ss = r[8];
  m->ida_oldnrm = r[9];
  m->ida_epsNewt = r[10];
  m->ida_toldel = r[11];
  m->ida_h0u = r[12];
  m->ida_tretlast = r[13];
  /* IDASolve's first-call branch (step size, order 1) is skipped once nst > 0 */
  m->ida_nst = 1;
  if (m->ida_nrtfn > 0) {
    /* the root search continues from the last output time, as after its return there */
    m->ida_tlo = r[13];
    m->ida_irfnd = 0;
    N_Vector vy = N_VClone(m->ida_phi[0]), vyp = N_VClone(m->ida_phi[0]);
    int rc = vy && vyp ? 0 : -1;
    if (rc == 0) {
      memcpy(N_VGetArrayPointer(vy), y, (size_t)h->ny * sizeof *y);
      memcpy(N_VGetArrayPointer(vyp), yp, (size_t)h->ny * sizeof *yp);
      rc = m->ida_gfun(m->ida_tlo, vy, vyp, m->ida_glo, m->ida_user_data) == 0 ? 0 : -1;
      m->ida_nge++;
    }
    if (vy) N_VDestroy(vy);
    if (vyp) N_VDestroy(vyp);
    if (rc) return -1;
  }
  return 1;
#else
  (void)ida;
  (void)h;
  (void)y;
  (void)yp;
  (void)factored;
  return 0;
#endif
}
