/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tiny dense assembly and LAPACK helpers for the beam_mixed tests (not the real assembly). */
#ifndef CSUB_TEST_BEAM_UTIL_H
#define CSUB_TEST_BEAM_UTIL_H

#include "fe/beam/beam.h"

#define BT_MAX_NODES 64

/** A straight line of n_elem beam elements from P0 to P1 (nodes 0..n_elem). */
typedef struct bt_model {
  int n_nodes, n_elem, ndof; /* ndof = 6 n_nodes + n_elem (one N per element) */
  double X[3 * BT_MAX_NODES];
  csub_element_section sec;
  double work[CSUB_BEAM_WORK_SIZE];
} bt_model;

/** Fill a straight mesh; returns 0. */
int bt_line(bt_model *m, const double P0[3], const double P1[3], int n_elem,
            const csub_element_section *sec);
/** Global index of element e's local unknown i (0..12). */
int bt_dof(const bt_model *m, int e, int i);
/** Dense assembly (ndof x ndof column-major, zeroed first). Return kernel status. */
int bt_assemble_linear(bt_model *m, double *K);
int bt_assemble_cubic(bt_model *m, const double *z, double *A1, double *f3);
int bt_assemble_mass(bt_model *m, int lumped, double *M);

/** B = A[idx, idx] (n_idx x n_idx) from A (n x n). */
void bt_extract(const double *A, int n, const int *idx, int n_idx, double *B);
/** Keep-list of unknowns: all dofs except those with fixed[i] != 0; returns count. */
int bt_free_list(const int *fixed, int n, int *idx);

/** Solve A x = b (n x n, A and b overwritten; x in b). Returns LAPACK info. */
int bt_solve(double *A, double *b, int n);
/** Schur complement: A (n x n), unknowns flagged in is_stress eliminated;
 *  S (n_keep x n_keep) on the others, keep[] gets their indices. Returns n_keep or -1. */
int bt_condense(const double *A, int n, const int *is_stress, double *S, int *keep);
/** Generalized symmetric eigenvalues A x = λ B x, B positive definite; ascending
 *  into w; vectors (B-orthonormal) in A if want_vectors. Returns LAPACK info. */
int bt_sygv(double *A, double *B, int n, double *w, int want_vectors);
/** Eigenvalues of symmetric A (destroyed) ascending into w. */
int bt_syev(double *A, int n, double *w);

/** Euler–Bernoulli section of a solid rectangle b (along local y) x h (along z). */
csub_element_section bt_rect_section(double E, double nu, double rho, double b, double h);

#endif
