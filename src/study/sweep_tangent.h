/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the sweep's tangent criterion judged from the files of one `corosub run`. */
#ifndef CSUB_STUDY_SWEEP_TANGENT_H
#define CSUB_STUDY_SWEEP_TANGENT_H
#include "corosub/study.h"

/**
 * The tangent verdict of one sweep point from its run folder (docs/sweep.md, criterion
 * `tangent`): the history columns `tangent_lowest_eig_per_s2` (λ_1 [1/s²] of a reduced
 * model, NaN for a full one) and `tangent_det_sign` (full: sign of det of the tangent
 * relative to rest, at output rows), and summary.json `tangent_crossings` (the located
 * roots of λ_1) and `error`. Reads dir/history.csv, else dir/history.csv.partial.
 * Negative intervals of λ_1 (full: det sign −1) start at the located crossing (else the
 * linear interpolation between rows; full: the first row with sign −1) and end at the
 * next crossing, or at the end of the run: the failure time ("failed at t = ..." in the
 * error message) of a failed run, else its last row.
 * The criterion is met at t* = start + dwell of the first negative interval at least
 * `dwell` long. Verdict: UNSTABLE when met, also when the run failed later (then the
 * message says "run failed D s after the instability (at t = T s): <error>", the
 * column failure_after_s of sweep.csv); FAILED when the run failed before meeting it
 * (message = the error); STABLE otherwise.
 * @param dir         the point's folder (run already done)
 * @param run_failed  1 if the run ended with an integration failure (CSUB_ECONV/ESOLVER)
 * @param fail_msg    that failure's message (may be NULL; the summary's error is used)
 * @param dwell       how long [s] λ_1 must stay negative (≥ 0)
 * @param t_end       the model's end time [s] (scales the full model's indicator)
 * @param out         verdict, indicator, t_instability_s, message set; others untouched
 * @return CSUB_OK; CSUB_EIO (no readable history with the tangent columns); CSUB_ENOMEM.
 */
int csub_sweep_tangent_from_run(csub_context *ctx, const char *dir, int run_failed,
                                const char *fail_msg, csub_real dwell, csub_real t_end,
                                csub_sweep_point *out);

/** Seconds from the instability to the failure of an UNSTABLE point whose run failed
 *  afterwards (parsed from its message), NaN otherwise. */
csub_real csub_sweep_failure_after(const csub_sweep_point *p);

#endif
