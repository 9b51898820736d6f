/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tiny dense assembly and solves for shell element tests (not the real sparse assembly). */
#ifndef CSUB_TEST_SHELL_UTIL_H
#define CSUB_TEST_SHELL_UTIL_H

#include "fe/shell/shell_mixed.h"

/* Small mesh: nodes (x y z per node), 4 node ids per element. Unknowns:
 * 6 per node, then 5 stress unknowns per element (element e at 6 nn + 5 e). */
typedef struct tmesh {
  int nn, ne;
  csub_real *X;
  int *conn;
} tmesh;

int tmesh_ndof(const tmesh *m);
/** nx x ny rectangular grid on [0,a]x[0,b] in the z = 0 plane. */
int tmesh_grid(tmesh *m, int nx, int ny, csub_real a, csub_real b);
/** The 5-element distorted patch of MacNeal & Harder on [0,0.24]x[0,0.12]. */
int tmesh_patch5(tmesh *m);
void tmesh_free(tmesh *m);

/** Dense global A_lin (ndof^2, column-major), or A1(z) if z != NULL, or mass if which == 2. */
int tmesh_assemble(const tmesh *m, const csub_element_section *sec, int which, const csub_real *z,
                   csub_real *A);
/** Solve A x = f with x[d] prescribed where fixed[d] != 0 (x holds the
 *  prescribed values on entry, the solution on exit). A, f unchanged. */
int dense_solve_constrained(int n, const csub_real *A, const csub_real *f, const int *fixed,
                            csub_real *x);
/** Eigenvalues (ascending) of the Schur complement of the node block of a
 *  global A: K = A_uu - A_us A_ss^-1 A_su, nu = 6 nn. */
int schur_eigen(int n, int nu, const csub_real *A, csub_real *eig);

#endif
