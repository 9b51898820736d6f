/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elapsed time and the estimate of the time left on a study's progress lines. */
#include <math.h>
#include <stdio.h>

#include "study/study_impl.h"

/* The time left is the elapsed time scaled by what is left of the measure the study
 * advances in (simulated time, deflection, bracket width in decades, stages), i.e. the
 * rate so far held constant: rough when the rate changes (a buckle slows IDA down), which
 * is why the line says "about". */
const char *csub_study_progress(char *buf, size_t size, double wall_start, double fraction)
{
  double el = csub_wall_seconds() - wall_start;
  if (!(fraction > 1e-6) || !isfinite(fraction) || fraction >= 1)
    snprintf(buf, size, ", elapsed_s = %.1f", el);
  else
    snprintf(buf, size, ", elapsed_s = %.1f, left_s = about %.0f", el,
             el * (1 - fraction) / fraction);
  return buf;
}
