/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The component-mode basis of seed Eq. (20): frame rigid-body fields, constraint
 * modes by static condensation, fixed-interface natural modes, static equilibrium
 * modes and modal derivatives, the internal ones M-orthonormalized; the stress
 * formulation (condensed, tied, split) decides what the columns' stress parts mean
 * (split: src/reduce/split.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/eigen.h"
#include "reduce/placed.h"
#include "reduce/reduce_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *const dof_name[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

typedef struct iface_dof {
  csub_index point, index;
  int dof, itf;
} iface_dof;

/* Mass inner product on the displacement part (M is zero on stress unknowns). */
static csub_real m_dot(const csub_sparse *M, const csub_real *a, const csub_real *b,
                       csub_real *work, csub_index N)
{
  csub_sparse_matvec(M, b, work);
  csub_real s = 0;
  for (csub_index i = 0; i < N; i++) s += a[i] * work[i];
  return s;
}

/* Modified Gram–Schmidt (two passes) of candidate c against the accepted columns
 * U[0..m-1] in the M inner product; returns 1 if kept (c normalized), 0 if dependent. */
static int m_orthonormalize(const csub_sparse *M, csub_real *U, int m, csub_real *c,
                            csub_real *work, csub_index N)
{
  csub_real n0 = sqrt(fabs(m_dot(M, c, c, work, N)));
  if (!(n0 > 0) || !isfinite(n0)) return 0;
  for (int pass = 0; pass < 2; pass++)
    for (int k = 0; k < m; k++) {
      csub_real *u = U + (size_t)N * k, s = m_dot(M, u, c, work, N);
      for (csub_index i = 0; i < N; i++) c[i] -= s * u[i];
    }
  csub_real n1 = sqrt(fabs(m_dot(M, c, c, work, N)));
  if (!(n1 > 1e-8 * n0)) return 0;
  for (csub_index i = 0; i < N; i++) c[i] /= n1;
  return 1;
}

/* One progress line per finished stage of the build (quiet at verbosity 0): the time
 * left is the elapsed time scaled by the stages left, the rate so far held constant
 * (rough: the static states, a path trace, usually cost the most, hence "about"). */
typedef struct stages {
  csub_context *ctx;
  double t0;
  int done, total;
} stages;

static void stage_done(stages *sg, const char *name)
{
  sg->done++;
  double el = csub_wall_seconds() - sg->t0;
  if (sg->done < sg->total)
    csub_log(sg->ctx, 1, "reduce: stage %d/%d = %s, elapsed_s = %.1f, left_s = about %.0f",
             sg->done, sg->total, name, el, el * (sg->total - sg->done) / sg->done);
  else
    csub_log(sg->ctx, 1, "reduce: stage %d/%d = %s, elapsed_s = %.1f", sg->done, sg->total, name,
             el);
}

int csub_reduce_build(csub_context *ctx, csub_fe_model *fe, int n_interfaces,
                      const csub_index *interfaces, const csub_reduce_options *opts,
                      csub_reduced **out, csub_reduce_stats *stats)
{
  return red_build_placed(ctx, fe, n_interfaces, interfaces, opts, NULL, out, stats);
}

int red_build_placed(csub_context *ctx, csub_fe_model *fe, int n_interfaces,
                     const csub_index *interfaces, const csub_reduce_options *opts,
                     const csub_real body[9], csub_reduced **out, csub_reduce_stats *stats)
{
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (!fe || !interfaces || n_interfaces < 1)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument or no interface");
  const csub_index N = csub_fe_n_unknowns(fe), np = csub_fe_n_points(fe);
  if (N < 1) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: fe model not finalized");
  csub_reduce_options o = {0};
  if (opts) o = *opts;
  if (o.d_factor == 0) o.d_factor = 1.5;
  if ((unsigned)o.stress > CSUB_STRESS_SPLIT)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: unknown stress formulation %d", (int)o.stress);
  if (o.natural_modes < 0 || o.modal_derivatives < 0 ||
      (o.static_modes != 0 && o.static_modes != 2 && o.static_modes != 4) || o.d_factor <= 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "reduce: bad counts (natural %d, static %d: expected 0, 2 or 4, "
                      "derivatives %d, d_factor %g: expected > 1)",
                      o.natural_modes, o.static_modes, o.modal_derivatives, o.d_factor);
  if (o.critical_modes < 0 || o.critical_modes > 8 || (o.critical_modes > 0 && o.static_modes < 2))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "reduce: critical_modes %d: expected 0..8, and static "
                      "modes (states C) to take them from",
                      o.critical_modes);
  if (o.modal_derivatives > 0 && o.natural_modes < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: modal derivatives need natural modes");
  for (int i = 0; i < n_interfaces; i++)
    if (interfaces[i] < 0 || interfaces[i] >= np)
      return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: interface %d: point %lld out of range", i,
                        (long long)interfaces[i]);
  csub_reduce_stats st;
  memset(&st, 0, sizeof st);
  double t0 = csub_wall_seconds();

  int rc = CSUB_ENOMEM;
  csub_sparse *A = NULL, *M = NULL, *A1 = NULL;
  red_sub *sub = NULL;
  csub_reduced *red = NULL;
  iface_dof *idof = malloc((size_t)6 * n_interfaces * sizeof *idof);
  csub_index *keep = malloc((size_t)N * sizeof *keep);
  csub_index *fixed = calloc((size_t)N, sizeof *fixed);
  /* natural modes: NM_EXTRA more are computed, so a repeated eigenvalue at the cutoff is
   * kept whole (nm grows by up to NM_EXTRA): one vector of a 2-D eigenspace (a beam with
   * iy = iz and an odd count) is an arbitrary mix of the two planes, out of plane in a
   * planar problem and different for a placed copy */
  enum { NM_EXTRA = 2 };
  int nm = o.natural_modes;
  const int ns = o.static_modes, nd = o.modal_derivatives;
  stages sg = {ctx, t0, 0, 2 + (nm > 0) + (ns > 0) + (nd > 0)};
  const int ncr = o.critical_modes, ncand_max = nm + NM_EXTRA + ns + nd + 2 * ncr;
  csub_real *cand = malloc((size_t)N * (ncand_max > 0 ? ncand_max : 1) * sizeof *cand);
  csub_real *eval = malloc((size_t)(nm + NM_EXTRA) * sizeof *eval);
  csub_real *work = malloc((size_t)N * 2 * sizeof *work);
  csub_real *cons = NULL, *rhs = NULL;
  csub_mode_info *cinfo = calloc((size_t)(ncand_max > 0 ? ncand_max : 1), sizeof *cinfo);
  if (!idof || !keep || !fixed || !cand || !eval || !work || !cinfo) goto fail;
  if ((rc = csub_fe_matrix_create(fe, &A)) || (rc = csub_fe_matrix_create(fe, &M))) goto fail;
  if ((rc = csub_fe_linear_matrix(fe, A)) || (rc = csub_fe_mass(fe, M))) goto fail;

  /* interface unknowns */
  int nf = 0, nc = 0, ni = 0;
  for (csub_index i = 0; i < N; i++) keep[i] = 1;
  for (int t = 0; t < n_interfaces; t++)
    for (int d = 0; d < 6; d++) {
      csub_index k = csub_fe_dof_index(fe, interfaces[t], d);
      if (k < 0) continue;
      if (!keep[k]) {
        rc = CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: interface %d repeats a point", t);
        goto fail;
      }
      keep[k] = 0;
      if (t == 0) fixed[k] = 1;
      idof[ni++] = (iface_dof){interfaces[t], k, d, t};
      if (t == 0)
        nf++;
      else
        nc++;
    }
  if (ni == 0 && nm + ns + nd == 0) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: no interface unknowns and no modes requested");
    goto fail;
  }

  /* constraint modes: A_II x_I = −A_Ib e_b, interfaces held (static condensation) */
  rc = red_sub_create(ctx, A, keep, csub_fe_factorization(fe), &sub);
  if (rc) goto fail;
  rc = red_sub_factor(sub, A);
  if (rc) {
    CSUB_ERROR(ctx, rc,
               "reduce: the substructure with its interfaces held is a mechanism or "
               "singular (%s)",
               csub_strerror(rc));
    goto fail;
  }
  rc = CSUB_ENOMEM;
  cons = calloc((size_t)N * (nc > 0 ? nc : 1), sizeof *cons);
  rhs = malloc((size_t)sub->n * (nc > 0 ? nc : 1) * sizeof *rhs);
  if (!cons || !rhs) goto fail;
  for (int c = 0; c < nc; c++) {
    csub_index b = idof[nf + c].index;
    csub_real *r = rhs + (size_t)sub->n * c;
    memset(r, 0, (size_t)sub->n * sizeof *r);
    for (csub_index k = A->colptr[b]; k < A->colptr[b + 1]; k++) {
      csub_index i = sub->to_sub[A->rowind[k]];
      if (i >= 0) r[i] = -A->values[k];
    }
  }
  if (nc > 0 && (rc = csub_factor_solve(sub->fac, rhs, nc))) goto fail;
  for (int c = 0; c < nc; c++) {
    csub_real *col = cons + (size_t)N * c;
    for (csub_index i = 0; i < sub->n; i++) col[sub->from_sub[i]] = rhs[(size_t)sub->n * c + i];
    col[idof[nf + c].index] = 1;
  }
  st.time_constraint = csub_wall_seconds() - t0;
  stage_done(&sg, "constraint modes");

  /* fixed-interface natural modes (ARPACK shift-invert about 0, interfaces clamped) */
  double t1 = csub_wall_seconds();
  int ncand = 0;
  if (nm > 0) {
    csub_eigen_stats es;
    const int nask = nm + NM_EXTRA < sub->n - 1 ? nm + NM_EXTRA : nm;
    rc = csub_eigen_shift_invert(ctx, A, M, 0.0, nask, keep, eval, cand, &es);
    if (rc) goto fail;
    int nkeep = nm; /* the cluster of eval[nm-1] extended (same tolerance as canon.c) */
    while (nkeep < nask && fabs(eval[nkeep] - eval[nkeep - 1]) <=
                               1e-6 * fmax(fabs(eval[nkeep]), fabs(eval[nkeep - 1])))
      nkeep++;
    if (nkeep > nm)
      csub_log(ctx, 1,
               "reduce: natural modes = %d (%d requested: the eigenvalue of mode %d "
               "is repeated, the eigenspace kept whole)",
               nkeep, nm, nm);
    nm = nkeep;
    rc = red_canonical_modes(ctx, fe, body, nm, eval, cand);
    if (rc) goto fail;
    for (int k = 0; k < nm; k++) {
      csub_real f = eval[k] >= 0 ? sqrt(eval[k]) / (2 * M_PI) : -sqrt(-eval[k]) / (2 * M_PI);
      cinfo[k] = (csub_mode_info){CSUB_MODE_NATURAL, -1, -1, f, ""};
      snprintf(cinfo[k].label, sizeof cinfo[k].label, "natural %d f=%.6gHz", k + 1, f);
    }
    ncand = nm;
  }
  st.time_natural = csub_wall_seconds() - t1;
  if (nm > 0) stage_done(&sg, "natural modes");

  /* static equilibrium modes, minus their weighted constraint-mode part */
  double t2 = csub_wall_seconds();
  if (ns > 0) {
    int got = 0;
    csub_real lam[4] = {0};
    rc = red_static_states(ctx, fe, fixed, ns, o.d_factor, o.static_source, o.path_corrector,
                           cand + (size_t)N * ncand, &got, lam, &st);
    if (rc) goto fail;
    static const char *const names[4] = {"+C", "-C", "+D", "-D"};
    /* critical modes at C± (before the states lose their interface part): they follow
     * the static states; the constraint part is removed from all of them below */
    int ncrit = 0;
    for (int sg = 0; sg < 2 && ncr > 0; sg++) {
      csub_real mu[8];
      csub_real *zc = cand + (size_t)N * (ncand + sg);
      csub_real *dst = cand + (size_t)N * (ncand + got + ncrit);
      if ((rc = red_critical_modes(ctx, fe, fixed, zc, ncr, dst, mu)) ||
          (rc = red_canonical_modes(ctx, fe, body, ncr, mu, dst)))
        goto fail;
      st.critical_mu[sg] = mu[0];
      for (int a = 0; a < ncr; a++) {
        csub_mode_info *ci = &cinfo[ncand + got + ncrit + a];
        *ci = (csub_mode_info){CSUB_MODE_CRITICAL, -1, -1, lam[sg], ""};
        snprintf(ci->label, sizeof ci->label, "critical %d at %s mu=%.4g", a + 1, names[sg], mu[a]);
      }
      ncrit += ncr;
    }
    for (int s = 0; s < got + ncrit; s++) {
      csub_real *z = cand + (size_t)N * (ncand + s);
      for (int c = 0; c < nc; c++) {
        csub_real w = z[idof[nf + c].index];
        const csub_real *col = cons + (size_t)N * c;
        for (csub_index i = 0; i < N; i++) z[i] -= w * col[i];
      }
      for (int f = 0; f < nf; f++) z[idof[f].index] = 0;
      if (s >= got) continue; /* critical modes: labelled above */
      cinfo[ncand + s] = (csub_mode_info){CSUB_MODE_STATIC, -1, -1, lam[s], ""};
      snprintf(cinfo[ncand + s].label, sizeof cinfo[ncand + s].label, "static %s lambda=%.6g%s",
               names[s], lam[s], st.static_provisional ? " provisional" : "");
    }
    ncand += got + ncrit;
  }
  st.time_static = csub_wall_seconds() - t2;
  if (ns > 0) stage_done(&sg, "static modes");

  /* modal derivatives (Idelsohn–Cardona): A_II x = −A1(φ_b) φ_a, interfaces fixed;
   * symmetric in (a, b) since A1(φ_b)φ_a = A1(φ_a)φ_b for a cubic potential */
  if (nd > 0) {
    rc = csub_fe_matrix_create(fe, &A1);
    if (rc) goto fail;
    /* ℓ √m: bounding-box diagonal of the points times the square root of the mass */
    csub_real lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (csub_index p = 0; p < np; p++) {
      csub_real X[3];
      csub_fe_point_coords(fe, p, X);
      for (int c = 0; c < 3; c++) lo[c] = fmin(lo[c], X[c]), hi[c] = fmax(hi[c], X[c]);
    }
    csub_real X0[3] = {0, 0, 0}, ell = 0, mass = 0;
    for (int c = 0; c < 3; c++) ell += (hi[c] - lo[c]) * (hi[c] - lo[c]);
    for (int c = 0; c < 3; c++) { /* rigid translation mass, largest over the directions */
      red_rigid_field(fe, X0, c, work);
      memcpy(work + N, work, (size_t)N * sizeof *work);
      mass = fmax(mass, m_dot(M, work + N, work + N, work, N));
    }
    const csub_real dscale = sqrt(ell) * sqrt(fabs(mass));
    int made = 0;
    for (int b = 0; b < nm && made < nd; b++) {
      rc = csub_fe_cubic_matrix(fe, cand + (size_t)N * b, A1);
      if (rc) goto fail;
      for (int a = 0; a <= b && made < nd; a++) {
        const csub_real *pa = cand + (size_t)N * a;
        csub_sparse_matvec(A1, pa, work);
        csub_real *r = rhs;
        for (csub_index i = 0; i < sub->n; i++) r[i] = -work[sub->from_sub[i]];
        if ((rc = csub_factor_solve(sub->fac, r, 1))) goto fail;
        csub_real *z = cand + (size_t)N * (ncand + made);
        memset(z, 0, (size_t)N * sizeof *z);
        for (csub_index i = 0; i < sub->n; i++) z[sub->from_sub[i]] = r[i];
        /* a response that is round-off has no direction (the cross pair of a repeated
         * eigenvalue: A1(φ_2)φ_1 = 0 for the two bending planes of a beam, measured
         * 1e-10 of a real one): normalized, it would be an arbitrary, build-dependent
         * column. Dimensionless size: ‖x‖_M ℓ √m / (‖φ_a‖_M ‖φ_b‖_M), ℓ the size of the
         * structure, m its mass (x ~ φ²/ℓ); O(1) for a real derivative */
        csub_real xm = sqrt(fabs(m_dot(M, z, z, work + N, N)));
        csub_real size =
            xm * dscale /
            sqrt(fabs(m_dot(M, pa, pa, work + N, N)) *
                 fabs(m_dot(M, cand + (size_t)N * b, cand + (size_t)N * b, work + N, N)));
        if (!(size > 1e-6)) {
          st.n_dropped++;
          csub_log(ctx, 2,
                   "reduce: derivative d(phi%d)/d(eta%d) vanishes (size %.3g): "
                   "skipped",
                   a + 1, b + 1, size);
          continue;
        }
        cinfo[ncand + made] = (csub_mode_info){CSUB_MODE_DERIVATIVE, -1, -1, 0, ""};
        snprintf(cinfo[ncand + made].label, sizeof cinfo[ncand + made].label,
                 "derivative d(phi%d)/d(eta%d)", a + 1, b + 1);
        made++;
      }
    }
    ncand += made;
  }

  /* M-orthonormal internal modes (in place, candidates compacted) */
  int nint = 0;
  for (int c = 0; c < ncand; c++) {
    csub_real *z = cand + (size_t)N * c;
    int kept = o.no_orthonormalize ? 1 : m_orthonormalize(M, cand, nint, z, work, N);
    if (!kept) {
      st.n_dropped++;
      continue;
    }
    if (nint != c) {
      memcpy(cand + (size_t)N * nint, z, (size_t)N * sizeof *z);
      cinfo[nint] = cinfo[c];
    }
    if (cinfo[nint].kind == CSUB_MODE_NATURAL)
      st.n_natural++;
    else if (cinfo[nint].kind == CSUB_MODE_STATIC)
      st.n_static++;
    else if (cinfo[nint].kind == CSUB_MODE_CRITICAL)
      st.n_critical++;
    else
      st.n_derivative++;
    nint++;
  }

  if (nd > 0) stage_done(&sg, "modal derivatives");
  /* assemble Ψ = [frame | constraint | internal] and the operators */
  double t3 = csub_wall_seconds();
  const int n = nf + nc + nint;
  if ((rc = red_alloc(ctx, N, n, &red))) goto fail;
  red->n_frame = nf;
  csub_real X0[3];
  csub_fe_point_coords(fe, interfaces[0], X0);
  for (int f = 0; f < nf; f++) {
    red_rigid_field(fe, X0, idof[f].dof, red->psi + (size_t)N * f);
    red->info[f] = (csub_mode_info){CSUB_MODE_FRAME, idof[f].point, idof[f].dof, 0, ""};
    snprintf(red->info[f].label, sizeof red->info[f].label, "frame %s", dof_name[idof[f].dof]);
  }
  for (int c = 0; c < nc; c++) {
    memcpy(red->psi + (size_t)N * (nf + c), cons + (size_t)N * c, (size_t)N * sizeof *cons);
    const iface_dof *d = &idof[nf + c];
    red->info[nf + c] = (csub_mode_info){CSUB_MODE_CONSTRAINT, d->point, d->dof, 0, ""};
    snprintf(red->info[nf + c].label, sizeof red->info[nf + c].label, "constraint interface %d %s",
             d->itf, dof_name[d->dof]);
  }
  if (nint > 0) {
    memcpy(red->psi + (size_t)N * (nf + nc), cand, (size_t)N * nint * sizeof *cand);
    memcpy(red->info + nf + nc, cinfo, (size_t)nint * sizeof *cinfo);
  }
  /* how rigid the frame fields are: ‖A_lin Γ‖∞ relative to max |A_lin| */
  csub_real amax = 0;
  for (csub_index k = 0; k < A->nnz; k++) amax = fmax(amax, fabs(A->values[k]));
  for (int f = 0; f < nf; f++) {
    csub_sparse_matvec(A, red->psi + (size_t)N * f, work);
    for (csub_index i = 0; i < N; i++)
      st.frame_residual = fmax(st.frame_residual, fabs(work[i]) / amax);
  }
  red->stress = o.stress;
  if (o.stress == CSUB_STRESS_CONDENSED && (rc = red_condense_columns(red, fe))) goto fail;
  if (o.stress == CSUB_STRESS_SPLIT &&
      (rc = red_split(red, fe, o.stress_pairs, o.stress_pair_natural)))
    goto fail;
  if ((rc = red_operators(red, fe, X0))) goto fail;
  if (o.stress == CSUB_STRESS_CONDENSED && (rc = red_quartic(red, fe))) goto fail;
  st.time_operators = csub_wall_seconds() - t3;
  stage_done(&sg, "operators");
  st.n_frame = nf;
  st.n_constraint = nc;
  st.tensor_asymmetry = red->tensor_asymmetry;
  csub_log(ctx, 2,
           "reduce: modes = %d (frame %d, constraint %d, natural %d, static %d, "
           "derivative %d, critical %d, dropped %d)",
           n, nf, nc, st.n_natural, st.n_static, st.n_derivative, st.n_critical, st.n_dropped);
  *out = red;
  red = NULL;
  rc = CSUB_OK;
fail:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: basis workspace");
  if (stats) *stats = st;
  csub_reduced_free(&red);
  csub_sparse_free(&A);
  csub_sparse_free(&M);
  csub_sparse_free(&A1);
  red_sub_free(&sub);
  free(idof);
  free(keep);
  free(fixed);
  free(cand);
  free(eval);
  free(work);
  free(cons);
  free(rhs);
  free(cinfo);
  return rc;
}
