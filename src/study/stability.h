/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The stability monitor of a run: loss of stability of the instantaneous state, sustained
 * beyond a dwell (docs/dynamics.md §4g). Private to the study room. */
#ifndef CSUB_STUDY_STABILITY_H
#define CSUB_STUDY_STABILITY_H
#include "corosub/core.h"

enum { CSUB_STABILITY_MAXCROSS = 64 };

/** State of the monitor. The run feeds it the located zeros of λ_1 (reduced systems, IDA
 *  root function) and the tangent of every output row (λ_1, or the det sign of a full
 *  model); it says whether and since when the state has been unstable, and whether an
 *  unstable interval has lasted the dwell (the verdict "unstable"). Plain data: a run's
 *  checkpoint stores the fields and restores them with the state. */
typedef struct csub_stability {
  int reduced;              /**< 1: λ_1 known; 0: the det sign of a full model only */
  csub_real dwell;          /**< [s] ≥ 0: how long an unstable interval must last */
  csub_real lam;            /**< λ_1 at the last evaluation [1/s²] (NaN: full, or none) */
  int det_sign;             /**< det sign at the last evaluation (0: none) */
  csub_real t_since;        /**< start of the current unstable interval (NaN: stable now) */
  csub_real t_stable_check; /**< full: last time a det sign +1 was seen (NaN: none) */
  csub_real t_prev_row;     /**< time of the previous row */
  csub_real t_loss;         /**< start of the first unstable interval that lasted the
                                  dwell: the crossing time of the verdict (NaN: none) */
  csub_real longest;        /**< longest unstable interval seen [s] */
  csub_real lam0;           /**< λ_1 at the first row (NaN: none) */
  csub_real lam_min;        /**< lowest λ_1 at the rows (+inf: none) */
  int n_cross;              /**< located zeros of λ_1 recorded (at most MAXCROSS) */
  long n_cross_total;       /**< all located zeros, also those past the list's end */
  csub_real cross[CSUB_STABILITY_MAXCROSS];
} csub_stability;

/** A stable monitor (no crossings, no rows). */
void csub_stability_init(csub_stability *m, int reduced, csub_real dwell);
/** A located zero of λ_1 at time t (recorded; the list keeps the first MAXCROSS). */
void csub_stability_crossing(csub_stability *m, csub_real t);
/** An output row at time t with the tangent's λ_1 (NaN for full models) and det sign.
 *  An unstable row (λ_1 < 0; full: det sign −1) opens an interval at the located crossing
 *  after the previous row (else at the last time the det sign was seen +1, else at the
 *  previous row); a stable row closes it. Returns 1 when this row makes the verdict
 *  unstable (the open interval reached the dwell for the first time), else 0. */
int csub_stability_row(csub_stability *m, csub_real t, csub_real lam, int det_sign);
/** A det sign +1 seen at time t between rows (full models at step collapses). */
void csub_stability_stable_seen(csub_stability *m, csub_real t);
/** 1 when an unstable interval has lasted the dwell (the verdict is "unstable"). */
int csub_stability_lost(const csub_stability *m);
/** Instability indicator for a threshold search (< 1 stable, ≥ 1 unstable): reduced,
 *  1 − min λ_1 / |λ_1(0)| over the rows; full (a sign only), the longest unstable interval
 *  over the dwell when stable, 1 + (t_stop − t_loss − dwell) / t_end when unstable. */
csub_real csub_stability_indicator(const csub_stability *m, csub_real t_stop, csub_real t_end);
/** Wording of the tangent criterion for summary.json (the same in run, sweep, stiffness). */
extern const char csub_stability_wording[];
/* The tangent's evaluation schedule of a full model (a KLU factorization per det sign, so
 * at most 200 per run on a grid of t_end/200, the sign repeated in between) and its step-
 * collapse detector (docs/sweep.md, "Det sign at step collapses"). The grid is too coarse
 * once the structure has lost stability: the steps fall to ~1e-7 s and a
 * stop_on_instability run would spend minutes until the next grid row. While the last
 * step is below COLLAPSE x the median of the row steps, the loop advances the row
 * interval in chunks of CHUNK_STEPS steps (IDA interpolates at the chunk ends; its own
 * steps are unchanged) and evaluates the sign at every chunk end; a change of sign there
 * ends the interval early with an extra history row. The median is over ALL rows so far
 * (a log-spaced histogram, 20 bins per decade from 1e-12 s): a window of recent rows
 * would follow a gradual collapse down (measured on the 12 x 24 tube: the step falls from
 * 4e-4 to 2e-7 s over ~30 rows and a 31-row median never saw it). Reduced systems
 * evaluate λ_1 at every row (dense n x n) and never chunk. */
enum {
  CSUB_STABILITY_HBINS = 280,      /* histogram bins: 1e-12 s .. 1e2 s */
  CSUB_STABILITY_HMED_MIN = 8,     /* rows before the median counts */
  CSUB_STABILITY_CHUNK_STEPS = 100 /* steps per chunk while collapsed */
};
#define CSUB_STABILITY_COLLAPSE 1e-3 /* step / median below which the step has collapsed */

typedef struct csub_stability_schedule {
  int reduced;            /**< 1: λ_1 at every row, no collapse detection */
  csub_real t_end;        /**< [s] the run's end (grid spacing t_end/200) */
  csub_real det_next;     /**< next grid time of a det sign [s] (a checkpoint carries it) */
  long n_collapse_checks; /**< det signs evaluated at chunk ends (checkpointed) */
  long hbin[CSUB_STABILITY_HBINS]; /**< row steps by decade/20; not checkpointed: a
                                        resumed run finds its median afresh */
  long n_hrow;                     /**< rows in the histogram */
  csub_real hmed;                  /**< median row step [s] (0: fewer than HMED_MIN rows) */
} csub_stability_schedule;

/** Fresh schedule: the first det sign at t = 0. */
void csub_stability_schedule_init(csub_stability_schedule *s, int reduced, csub_real t_end);
/** 1: a full model whose step h is below COLLAPSE x the median row step. */
int csub_stability_collapsed(const csub_stability_schedule *s, csub_real h);
/** Where the loop's next advance ends: t, or a chunk of CHUNK_STEPS steps h from t_now
 *  when the step has collapsed (h > 0) and the chunk ends before t. */
csub_real csub_stability_chunk_end(const csub_stability_schedule *s, csub_real t_now, csub_real h,
                                   csub_real t);
/** 1: evaluate the tangent at the row at time t (reduced; a collapsed row; the grid). */
int csub_stability_det_due(const csub_stability_schedule *s, csub_real t, int collapsed_row);
/** The tangent was evaluated at the row at time t: the next grid time (not after a
 *  collapsed row, which is off the grid). */
void csub_stability_det_done(csub_stability_schedule *s, csub_real t, int collapsed_row);
/** A grid row's last step h into the median (full models, h > 0). */
void csub_stability_row_step(csub_stability_schedule *s, csub_real h);
#endif
