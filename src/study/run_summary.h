/* SPDX-License-Identifier: GPL-3.0-or-later */
/* summary.json of `corosub run`: one schema for the prescribed-frame run (run.c) and the
 * multibody run (run_multibody.c), written by one function (docs/dynamics.md
 * "summary.json of a run"). Private to the study room. */
#ifndef CSUB_STUDY_RUN_SUMMARY_H
#define CSUB_STUDY_RUN_SUMMARY_H
#include <limits.h>

#include "corosub/core.h"
#include "corosub/reduce.h"

/** A counter this integrator does not keep: left out of "statistics". */
#define CSUB_RUN_NOT_COUNTED LONG_MIN

/** The integrator's counters, summary.json's "statistics" object (-1 as the integrator
 *  reports it, e.g. KLU counters of SUNDIALS' own KLU). */
typedef struct csub_run_counters {
  long steps, residual_evals, jacobian_evals;
  long factorizations, refactorizations; /**< of the Newton matrix, by its linear solver */
  long newton_iters, newton_fails, error_test_fails;
  long refused_states; /**< states the residual refused (prescribed frame; NOT_COUNTED multibody) */
  long rebases;        /**< chart re-basings (multibody; NOT_COUNTED prescribed frame) */
} csub_run_counters;

/** What only a prescribed-frame run has: the stability verdict, the tip bound, the
 *  tangent's bookkeeping and the system's size. */
typedef struct csub_run_summary_frame {
  csub_real tip_magnitude_max_m;
  int criterion;       /**< csub_run_stability */
  const char *meaning; /**< the criterion in words */
  csub_real dwell_s;   /**< the tangent criterion's dwell (written for TANGENT) */
  csub_real bound;     /**< the tip/energy criterion's bound (written otherwise) */
  csub_real instability_s, unstable_longest_s;
  long unstable_count, unstable_count_max; /**< negative tangent eigenvalues (−1: none) */
  csub_real post_beta_s, post_cutoff_hz, post_from_s; /**< full: post-critical damping */
  const char *post_error_norm; /**< reduced: the error norm once dynamic ("energy",
                                  "coordinate"), "none" if every coordinate stays in the test */
  csub_real tip_bound_m, strain_energy_max_J;
  int stopped_unstable;
  csub_real unstable_since_s;
  csub_real hub_torque_max_Nm;
  int n_participation;         /**< reduced: η columns named in participation_modes */
  const char (*eta_names)[16]; /**< [n_participation] history column names */
  const char (*eta_modes)[CSUB_MODE_LABEL_MAX]; /**< [n_participation] their modes */
  int n_crossings_listed;                       /**< the first crossings, in crossings */
  const csub_real *crossings;
  int reduced;
  long crossings_total; /**< reduced */
  long collapse_checks; /**< full */
  int quasi_static;     /**< reduced: coordinates left quasi-static */
  csub_real dynamic_switch_s;
  const char *reduction;
  int basis_cached; /**< reduced */
  long long unknowns;
  int internal_modes;
  long long stress_columns; /**< reduced */
  const char *stress_pairs; /**< reduced */
} csub_run_summary_frame;

/** What only a multibody run has. */
typedef struct csub_run_summary_multibody {
  csub_real energy_error_max_J, energy_initial_J;
  int flexible_bodies;
  long vtu_snapshots;
} csub_run_summary_multibody;

/** One run's summary.json. */
typedef struct csub_run_summary {
  csub_real tip_displacement_max_m;
  int stable, t_end_reached, stopped, resumed;
  csub_real t_reached_s;
  const char *solver;        /**< NULL: not written (the prescribed-frame run) */
  const char *linear_solver; /**< the Newton matrix's solver (csub_dyn_linsol_name); NULL none */
  double wall_time_s, setup_s, integration_wall_s;
  const csub_run_summary_frame *frame;         /**< NULL for a multibody run */
  const csub_run_summary_multibody *multibody; /**< NULL for a prescribed-frame run */
  csub_run_counters statistics;
  const char *error; /**< the failure's message (NULL or "": none) */
} csub_run_summary;

/** Write dir/summary.json (atomic). Returns CSUB_OK, CSUB_ENOMEM or CSUB_EIO. */
int csub_run_summary_write(csub_context *ctx, const char *dir, const csub_run_summary *s);
#endif
