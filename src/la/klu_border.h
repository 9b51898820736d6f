/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweeps of a bordered KLU factor (GIVEN order, last m rows and columns the border,
 * pivots not crossing it: see csub_klu_trailing_schur) for csub_klu_dd. Internal. */
#ifndef CSUB_LA_KLU_BORDER_H
#define CSUB_LA_KLU_BORDER_H

#include "corosub/sparse.h"

/* Forward sweep of A = [A_ll A_lt; A_tl A_tt] with b_t taken as 0: w (n, kept for the
 * backward sweep) gets L_ll⁻¹ P R⁻¹ b_l, and g (m) = A_tl A_ll⁻¹ b_l. CSUB_EINVAL when the
 * factor is not bordered. */
int csub_klu_border_forward(const csub_klu *k, csub_index m, const csub_real *b, csub_real *w,
                            csub_real *g);

/* Backward sweep with the border unknowns given: xl (n − m) = A_ll⁻¹ (b_l − A_lt x_t),
 * from the forward sweep's w (overwritten). */
int csub_klu_border_backward(const csub_klu *k, csub_index m, csub_real *w, const csub_real *xt,
                             csub_real *xl);

/* Sign and ln|det A_ll| of the leading block: the pivots of its columns stay in its rows,
 * so P R⁻¹ A_ll = L_ll U_ll on their own. CSUB_EINVAL when the factor is not bordered. */
int csub_klu_border_det_sign(const csub_klu *k, csub_index m, int *sign, double *log_abs_det);

#endif
