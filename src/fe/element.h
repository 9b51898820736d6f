/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file element.h
 * @brief Private interface of the element families (shell_mixed, beam_mixed, ...).
 *
 * An element family is a `static const csub_element_kind` table of functions
 * (GSL style); the assembly loops over elements through this table only, and
 * the conformance test loops over every registered kind.
 *
 * Unknown ordering inside an element (ne = n_nodes*6 + n_stress):
 *   [node 0: ux uy uz rx ry rz | node 1: ... | stress unknowns 0..n_stress-1]
 * Node unknowns are in GLOBAL axes (the kernel rotates to its own element
 * frame and back). Stress unknowns are element-local resultants (membrane
 * forces for the shell, axial force for the beam) and belong to this element
 * only. All dense matrices are ne x ne, column-major, fully filled (both triangles).
 *
 * Mixed Hellinger–Reissner form (seed Eqs. 7, 12–15): the element strain
 * energy is W_e(z) = ½ zᵀ A_lin z + ⅙ zᵀ A1(z) z, with A1 linear in z, so
 * internal force f = A_lin z + ½ A1(z) z and tangent K = A_lin + A1(z).
 */
#ifndef CSUB_FE_ELEMENT_H
#define CSUB_FE_ELEMENT_H

#include "corosub/core.h"

/** Material and section data an element needs (SI units). */
typedef struct csub_element_section {
  /* isotropic material */
  csub_real young;   /**< E [Pa] */
  csub_real poisson; /**< nu [-] */
  csub_real density; /**< rho [kg/m^3] */
  /* shell */
  csub_real thickness;    /**< t [m] */
  csub_real drill_factor; /**< drilling stabilisation factor (dimensionless, e.g. 1e-3..1) */
  /* beam (2-node elements); local axes: x along the element, y from `orientation` */
  csub_real area;                       /**< A [m^2] */
  csub_real iy, iz;                     /**< second moments about local y and z [m^4] */
  csub_real torsion_j;                  /**< torsion constant J [m^4] */
  csub_real shear_area_y, shear_area_z; /**< 0 = Euler–Bernoulli (no shear flexibility) */
  csub_real orientation[3];             /**< a vector in the local x-y plane (beam), global axes */
} csub_element_section;

typedef struct csub_element_kind {
  const char *name; /**< model-file name, e.g. "shell_mixed" */
  int n_nodes;      /**< nodes per element (4 shell, 2 beam) */
  int n_stress;     /**< stress-resultant unknowns per element */
  int work_size;    /**< doubles of scratch each kernel call may use */

  /** Constant part A_lin (ne x ne) at reference coordinates X (n_nodes x 3, row per node).
   *  Returns CSUB_OK, or CSUB_ERECOVERABLE/CSUB_EINPUT for a degenerate element. */
  int (*linear)(const csub_real *X, const csub_element_section *sec, csub_real *A_lin,
                csub_real *work);

  /** A1(z_e) (ne x ne, linear in z_e) and, if f3 != NULL, the cubic force ½ A1(z_e) z_e.
   *  A1 may be NULL when f3 is not: the force alone (residual evaluations skip the
   *  element matrix and its transformation, about a third of a residual on shells). */
  int (*cubic)(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
               csub_real *A1, csub_real *f3, csub_real *work);

  /** Mass matrix (ne x ne; zero rows/columns for stress unknowns); lumped if `lumped`. */
  int (*mass)(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
              csub_real *work);

  /** Optional (may be NULL): element output fields from z_e, e.g. membrane forces,
   *  moments; writes n_output values into out. */
  int n_output;
  int (*output)(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                csub_real *out, csub_real *work);
  const char *const *output_names; /**< n_output names with units, e.g. "Nxx_N_per_m" */
  /** Optional: the axes the outputs refer to at reference coordinates X, rows e1, e2, e3
   *  (global components; shells: e3 the normal). */
  int (*axes)(const csub_real *X, csub_real R[9]);
} csub_element_kind;

/** Registered element kinds, NULL-terminated (defined in element_registry.c). */
extern const csub_element_kind *const csub_element_kinds[];

/** Look up a kind by name; NULL if unknown. */
const csub_element_kind *csub_element_kind_find(const char *name);

#endif
