/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the sweep's tangent criterion judged from what one run returned. */
#ifndef CSUB_STUDY_SWEEP_TANGENT_H
#define CSUB_STUDY_SWEEP_TANGENT_H
#include "corosub/study.h"
#include "corosub/study_run.h"

/**
 * The verdict of one sweep point under the tangent criterion from what its run returned
 * (docs/sweep.md "Verdict rule with failures"): UNSTABLE when the run's monitor found the
 * tangent unstable for the dwell (res->t_instability_s is that interval's start;
 * out->t_instability_s = start + dwell), also when the run failed later (then
 * failure_after_s = the failure time − t_instability_s and the message says so); FAILED
 * when the run failed before (message = fail_msg, with how long the tangent was
 * negative); STABLE otherwise. The indicator is the run's.
 * @param res        the run's result (csub_study_run_result)
 * @param dwell      the criterion's dwell [s] (≥ 0)
 * @param run_failed 1 if the run ended with an integration failure (CSUB_ECONV/ESOLVER)
 * @param fail_msg   that failure's message (NULL or "": "integration failure")
 * @param out        verdict, indicator, t_instability_s, tip_max_m, failure_after_s and
 *                   message set; the other fields untouched
 */
void csub_sweep_point_from_run(const csub_run_result *res, csub_real dwell, int run_failed,
                               const char *fail_msg, csub_sweep_point *out);

#endif
