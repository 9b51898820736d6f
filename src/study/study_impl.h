/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers shared by the studies (not installed). */
#ifndef CSUB_STUDY_IMPL_H
#define CSUB_STUDY_IMPL_H
#include "corosub/dyn.h"
#include "corosub/mesh.h"
#include "corosub/study.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/** csub_dyn_options_default with what the model's `solver` section and gravity set (rtol,
 *  atol, atol_velocity, max_step, initial_step, max_steps, gravity); the callers add their
 *  own fields (threads, share, tip, ...). */
void csub_study_dyn_options(const csub_model *m, csub_dyn_options *o);

/** Unknown-vector shape -> mesh-node displacements (n_nodes x 3); work6 holds n_points x 6. */
int csub_study_shape_to_nodes(const csub_study_fe *s, const csub_real *shape, csub_real *work6,
                              csub_real *u3);
/** Write n shapes (columns of n_unknowns) as <dir>/<prefix>_<k>.vtu and <prefix>.pvd
 *  (the mode number as its time), each scaled so its largest nodal displacement is 10 %
 *  of the structure's smallest (nonzero) bounding-box dimension; FieldData: mode,
 *  value_name = values[k] (frequency_hz, load_factor), shape_scale, max_displacement_m. */
int csub_study_write_shapes(csub_context *ctx, const csub_study_fe *s, const char *dir,
                            const char *prefix, int n, const csub_real *shapes,
                            const char *value_name, const csub_real *values);
/** DIR/pvd_name listing DIR/<prefix>_<number>.vtu by number (the number as the time). */
int csub_study_vtu_series(csub_context *ctx, const char *dir, const char *prefix,
                          const char *pvd_name);

/** ", elapsed_s = E, left_s = about L" for a progress line: E since wall_start, L the
 *  time left if the rest (1 - fraction of the study's measure: simulated time,
 *  deflection, decades of bracket width, stages) goes at the rate so far; no estimate
 *  before any progress. Writes into buf (64 bytes suffice) and returns it. */
const char *csub_study_progress(char *buf, size_t size, double wall_start, double fraction);

/** VTU fields of a state's stress resultants (element_fields.c): cells and the
 *  node-averaged points, pointing into data (owned). */
enum { CSUB_STUDY_CELLS_MAX = 16, CSUB_STUDY_POINTS_MAX = 8 };
typedef struct csub_study_cells {
  int n_cell, n_point;
  csub_vtu_field cell[CSUB_STUDY_CELLS_MAX], point[CSUB_STUDY_POINTS_MAX];
  csub_real *data;
} csub_study_cells;
/** Shells: N_N_per_m (N11 N22 N12), M_N (M11 M22 M12), sigma_top/mid/bottom_Pa (s11 s22
 *  s12), von_mises_top/mid/bottom_Pa in the element axes axis_e1, axis_e2, axis_e3 (cell
 *  fields); the same five tensors in the mesh's x, y, z axes (N_xyz_N_per_m, M_xyz_N,
 *  sigma_top/mid/bottom_xyz_Pa: XX YY ZZ XY YZ XZ) and von_mises_top/bottom_Pa averaged
 *  at the nodes (point fields); beams their outputs (N, torque, end moments, shear
 *  forces). Nothing for a family without outputs.
 *  @return CSUB_OK, CSUB_ENOMEM or the fe status (c is then empty). */
int csub_study_cells_fill(csub_context *ctx, const csub_study_fe *s, const csub_real *z,
                          csub_study_cells *c);
void csub_study_cells_free(csub_study_cells *c);

struct csub_table;
/* The cut-off of a full model's post-critical damping [Hz] (run_postcritical.c):
 * solver.quasi_static_above_hz when > 0, else 0.9 × the lowest fixed-interface natural
 * frequency (a one-mode basis build), 0 when the model asks for none (< 0). */
int csub_study_run_cutoff_hz(csub_context *ctx, const csub_model *model, csub_real *f_cut_hz);
/* β of a full model's post-critical damping (docs/dynamics.md §4h): ζ = β ω / 2 = zeta at
 * the cut-off f_cut_hz, never below the model's own beta_model; beta_model without a
 * cut-off (f_cut_hz ≤ 0). */
csub_real csub_study_post_critical_beta(csub_real beta_model, csub_real zeta, csub_real f_cut_hz);
/* The Rayleigh damping of a dynamic run: solver.damping when given, else the top-level
 * damping key (docs/model-format.md "Damping"). */
void csub_study_rayleigh(const csub_model *m, csub_real *alpha, csub_real *beta);
/** On resume: move DIR/history.csv.partial (else history.csv) to `moved` (removed first);
 *  nothing to move is not an error. Returns CSUB_OK or CSUB_EIO (rename failed). */
int csub_study_history_move_aside(csub_context *ctx, const char *dir, const char *moved);
/** Copy the rows of the earlier history `old` with time ≤ t_stop into `table` (ncol
 *  columns, `row` workspace); stops at the first row that does not parse; a missing file
 *  only logs a warning. Returns CSUB_OK, CSUB_ENOMEM or the table's write status. */
int csub_study_history_copy(csub_context *ctx, const char *old, int ncol, csub_real t_stop,
                            struct csub_table *table, csub_real *row);
#endif
