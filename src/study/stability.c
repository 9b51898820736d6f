/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The stability monitor of a run: unstable intervals of the tangent and the dwell rule. */
#include <math.h>
#include <string.h>

#include "study/stability.h"

const char csub_stability_wording[] =
    "the instantaneous state did not lose stability (lowest eigenvalue of the tangent in "
    "the spinning frame; full models: the number of its negative eigenvalues) for longer "
    "than the dwell";

void csub_stability_init(csub_stability *m, int reduced, csub_real dwell)
{
  memset(m, 0, sizeof *m);
  m->reduced = reduced;
  m->dwell = dwell > 0 ? dwell : 0;
  m->lam = NAN;
  m->t_since = m->t_stable_check = m->t_loss = NAN;
  m->lam0 = NAN;
  m->lam_min = INFINITY;
}

void csub_stability_crossing(csub_stability *m, csub_real t)
{
  if (m->n_cross < CSUB_STABILITY_MAXCROSS) m->cross[m->n_cross++] = t;
  m->n_cross_total++;
}

void csub_stability_stable_seen(csub_stability *m, csub_real t) { m->t_stable_check = t; }

int csub_stability_row(csub_stability *m, csub_real t, csub_real lam, int det_sign)
{
  m->lam = lam;
  m->det_sign = det_sign;
  if (isfinite(lam)) {
    if (isnan(m->lam0)) m->lam0 = lam;
    m->lam_min = fmin(m->lam_min, lam);
  }
  int unstable = m->reduced ? (isfinite(lam) && lam < 0) : det_sign < 0;
  if (!m->reduced && det_sign > 0) m->t_stable_check = t;
  if (!unstable) {
    if (isfinite(m->t_since)) m->longest = fmax(m->longest, t - m->t_since);
    m->t_since = NAN;
  } else if (!isfinite(m->t_since)) {
    /* since the located crossing after the last stable row (the list may be full), else
     * the last time the det sign was +1, else that row */
    csub_real tc = m->n_cross > 0 ? m->cross[m->n_cross - 1] : NAN;
    m->t_since = m->reduced && isfinite(tc) && tc > m->t_prev_row ? tc
                 : !m->reduced && isfinite(m->t_stable_check)
                     ? fmax(m->t_prev_row, m->t_stable_check)
                     : m->t_prev_row;
  }
  m->t_prev_row = t;
  if (!isfinite(m->t_since)) return 0;
  m->longest = fmax(m->longest, t - m->t_since);
  if (isfinite(m->t_loss) || t - m->t_since < m->dwell) return 0;
  m->t_loss = m->t_since;
  return 1;
}

int csub_stability_lost(const csub_stability *m) { return isfinite(m->t_loss); }

csub_real csub_stability_indicator(const csub_stability *m, csub_real t_stop, csub_real t_end)
{
  int lost = csub_stability_lost(m);
  csub_real ind;
  if (m->reduced && isfinite(m->lam0) && m->lam0 != 0 && isfinite(m->lam_min))
    ind = 1 - m->lam_min / fabs(m->lam0);
  else if (lost)
    ind = 1 + (t_stop - m->t_loss - m->dwell) / (t_end > 0 ? t_end : 1);
  else
    ind = m->dwell > 0 ? m->longest / m->dwell : 0;
  return lost ? fmax(ind, 1) : fmin(ind, 1 - 1e-12);
}

void csub_stability_schedule_init(csub_stability_schedule *s, int reduced, csub_real t_end)
{
  memset(s, 0, sizeof *s);
  s->reduced = reduced;
  s->t_end = t_end;
}

int csub_stability_collapsed(const csub_stability_schedule *s, csub_real h)
{
  return !s->reduced && s->hmed > 0 && h < CSUB_STABILITY_COLLAPSE * s->hmed;
}

csub_real csub_stability_chunk_end(const csub_stability_schedule *s, csub_real t_now, csub_real h,
                                   csub_real t)
{
  if (h > 0 && csub_stability_collapsed(s, h) && t_now + CSUB_STABILITY_CHUNK_STEPS * h < t)
    return t_now + CSUB_STABILITY_CHUNK_STEPS * h;
  return t;
}

int csub_stability_det_due(const csub_stability_schedule *s, csub_real t, int collapsed_row)
{
  return s->reduced || collapsed_row || t >= s->det_next - 1e-12 * s->t_end;
}

void csub_stability_det_done(csub_stability_schedule *s, csub_real t, int collapsed_row)
{
  if (!collapsed_row) s->det_next = t + s->t_end / 200;
}

void csub_stability_row_step(csub_stability_schedule *s, csub_real h)
{
  if (s->reduced || !(h > 0)) return;
  int b = (int)floor(20 * (log10(h) + 12));
  s->hbin[b < 0 ? 0 : b >= CSUB_STABILITY_HBINS ? CSUB_STABILITY_HBINS - 1 : b]++;
  if (++s->n_hrow >= CSUB_STABILITY_HMED_MIN) {
    long c = 0;
    int m = 0;
    while (m < CSUB_STABILITY_HBINS - 1 && (c += s->hbin[m]) * 2 < s->n_hrow) m++;
    s->hmed = pow(10, (m + 0.5) / 20 - 12); /* the bin's centre: ±6 % */
  }
}
