/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of a reduced substructure and the helpers shared by the reduce room. */
#ifndef CSUB_REDUCE_INTERNAL_H
#define CSUB_REDUCE_INTERNAL_H

#include "corosub/reduce.h"
#include "corosub/sparse.h"

struct csub_reduced {
  csub_context *ctx;
  int n, n_frame;
  csub_index N;
  csub_index n_points, n_elements; /* mesh size of the fe model (provenance) */
  csub_mode_info *info;            /* n */
  csub_real *psi;                  /* N x n */
  csub_real *alin;                 /* n x n */
  csub_real *T;                    /* n^3, slab j = Psi^T A1(psi_j) Psi */
  csub_reduce_stress stress;       /* formulation */
  csub_real *T4;                   /* n^4 quartic tensor (CONDENSED only, else NULL) */
  csub_real *T4p;      /* P × P, P = n(n+1)/2: T4/3 on unordered pairs (red_quartic_pairs),
                           for forces and energies; NULL: use T4 */
  int n_sigma;         /* SPLIT: dimension m of the stress space Σ (else 0) */
  csub_real *R;        /* SPLIT: n x m x n, R[i + n a + n m j] = s_a^T Q(phi_i, phi_j) */
  csub_real *mass;     /* n x n */
  csub_real *load;     /* n */
  csub_real *coupling; /* n x 6 */
  csub_real rigid_mass[36];
  int rigid_mask[6];
  double tensor_asymmetry;
};

/** Empty object with arrays for n modes of N unknowns (values zero). */
int red_alloc(csub_context *ctx, csub_index N, int n, csub_reduced **out);

/** Rigid-body field k (0..2 translation, 3..5 rotation about X0) in z; returns 1 if
 *  representable (every eliminated dof would get 0), else 0 (field still written). */
int red_rigid_field(const csub_fe_model *fe, const csub_real X0[3], int k, csub_real *z);

/** Fill Ā_lin, T, M̄, Ψᵀp and the rigid couplings from red->psi (frame point X0). */
int red_operators(csub_reduced *red, csub_fe_model *fe, const csub_real X0[3]);

/** CONDENSED formulation: replace the stress parts of red->psi by the linear stresses
 *  H⁻¹Bφ_i (before red_operators). */
int red_condense_columns(csub_reduced *red, csub_fe_model *fe);
/** CONDENSED formulation: allocate and fill red->T4 from the displacement parts of
 *  red->psi (after red_condense_columns). */
int red_quartic(csub_reduced *red, csub_fe_model *fe);
/** The pair form red->T4p of red->T4 (after T4 is filled or read): b_(ij)(kl) =
 *  T4_ijkl / 3, so that W4 = ⅛ p̃ᵀ b p̃ and f4 = ½ Ŝ q with p̃_(ab) = w_ab q_a q_b (w = 1 on
 *  the diagonal, 2 off it) and Ŝ the symmetric matrix of s = b p̃: O(n⁴/4) instead of n⁴
 *  (docs/reduction.md). CSUB_OK also without T4. */
int red_quartic_pairs(csub_reduced *red);
struct red_sub;
/** SPLIT formulation: from red->psi with the columns' own stress parts, build the stress
 *  space Σ (H⁻¹Bφ_i of every column plus the own stress parts of static, critical,
 *  derivative and custom columns, H-orthonormal), set the stress parts of red->psi to
 *  the linear stresses and fill red->R, red->n_sigma (before red_operators). */
int red_split(csub_reduced *red, csub_fe_model *fe, csub_stress_pairs pairs, int natural);
/** Number of pairs whose second-order stresses red_pair_stresses makes (csub_reduce_options
 *  stress_pairs, stress_pair_natural): p(p+1)/2 for p = constraint columns + natural ones,
 *  0 for NONE and for AUTO with static columns. */
int red_pair_count(const csub_reduced *red, csub_stress_pairs pairs, int natural);
/** The SPLIT enrichment (src/reduce/pairs.c): the stress parts σ(θ_ab) of the static
 *  derivatives A_II θ_ab = −[A1(ψ_a)ψ_b]_I (interfaces held) of the pairs a ≤ b of the
 *  constraint columns and the first `natural` natural columns of red->psi (which carry
 *  their linear stresses), weighted to common units, into Y (ssub->n × red_pair_count,
 *  stress rows in the order of ssub); *count made. A: A_lin of fe, ssub: its factored stress
 *  block (red_stress_block). */
int red_pair_stresses(csub_reduced *red, csub_fe_model *fe, const csub_sparse *A,
                      const struct red_sub *ssub, csub_stress_pairs pairs, int natural,
                      csub_real *Y, int *count);
/** The directions the np pair stresses Y add to the H-orthonormal Σ₀ = S (m0 columns): the
 *  principal directions of their parts outside Σ₀ above a relative rank threshold,
 *  H-orthonormal and H-orthogonal to Σ₀, into out (*added columns); Y is overwritten.
 *  CSUB_OK, CSUB_ENOMEM, CSUB_ESOLVER. */
int red_pair_space(const struct red_sub *ssub, const csub_real *S, int m0, csub_real *Y, int np,
                   csub_real *out, int *added);
/** The stress block A_σσ = −H of A_lin of fe restricted to the stress unknowns and
 *  factored (*sub), the full matrix (*A) and the stress flags (*mask); caller frees. */
int red_stress_block(csub_context *ctx, csub_fe_model *fe, csub_sparse **A, struct red_sub **sub,
                     csub_index **mask);
/** Index of the pair (i, j), i ≤ j, in the packed upper triangle by columns. */
size_t red_pair(int i, int j);
/** E (sub->n × n(n+1)/2): the quadratic element strains E_ij = Q(φ_i, φ_j) (stress rows
 *  of A1(ψ_i)(φ_j, 0)) of the displacement parts of red->psi, pairs i ≤ j. */
int red_pair_strains(const csub_reduced *red, csub_fe_model *fe, const csub_index *mask,
                     const struct red_sub *sub, csub_real *E);
/** 1-flags of the stress unknowns of fe (N entries, caller frees). NULL on ENOMEM. */
csub_index *red_stress_mask(const csub_fe_model *fe);

/** Canonical orientation of k computed eigenvectors (modes, N × k, eigenvalues eval
 *  ascending): the sign of each and the basis of each cluster of repeated eigenvalues
 *  fixed from their components in the body axes (body: row-major rotation body → global,
 *  NULL identity), so a rigidly placed copy of the mesh gets the placed vectors
 *  (src/reduce/canon.c). CSUB_OK or CSUB_ENOMEM. */
int red_canonical_modes(csub_context *ctx, const csub_fe_model *fe, const csub_real body[9], int k,
                        const csub_real *eval, csub_real *modes);

/** A_lin restricted to the unknowns with keep[i] != 0, with the positions of its
 *  entries in the full pattern so the values can be refreshed from any full matrix. */
typedef struct red_sub {
  csub_index N, n;      /* full and restricted sizes */
  csub_index *keep;     /* N flags */
  csub_index *to_sub;   /* N: restricted index or -1 */
  csub_index *from_sub; /* n: full index */
  csub_sparse *A;       /* restricted matrix */
  csub_index *pos;      /* A->nnz: position in the full pattern */
  csub_factor *fac;     /* symmetric-indefinite: the restricted A_lin, tangents, −H */
} red_sub;

/** backend: csub_factor's (the fe model's csub_fe_factorization); analysis once. */
int red_sub_create(csub_context *ctx, const csub_sparse *full, const csub_index *keep,
                   csub_factor_backend backend, red_sub **out);
void red_sub_free(red_sub **s);
/** Copy the restricted values of a full matrix (same pattern as at creation) and factor. */
int red_sub_factor(red_sub *s, const csub_sparse *full);

/** Static equilibrium states for ±P on the fe model with the unknowns fixed[i] != 0 held
 *  at zero: writes up to 4 states (N each) C+, C−, D+, D− into states; n_states out.
 *  corrector: the paths' csub_path_corrector. */
int red_static_states(csub_context *ctx, csub_fe_model *fe, const csub_index *fixed, int want,
                      csub_real d_factor, csub_static_source source, int corrector,
                      csub_real *states, int *n_states, csub_real *lambda,
                      csub_reduce_stats *stats);

/** Critical modes of the state zc: the k eigenvectors of smallest |μ| of
 *  K(zc) x = μ M x with the unknowns fixed[i] != 0 held (subspace inverse iteration,
 *  KLU), M-orthonormal, into modes (N × k, stress parts consistent: K x = μ M x);
 *  mu (k) their Rayleigh quotients. */
int red_critical_modes(csub_context *ctx, csub_fe_model *fe, const csub_index *fixed,
                       const csub_real *zc, int k, csub_real *modes, csub_real *mu);
#endif
