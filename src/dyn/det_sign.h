/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the sign of det of a kind's tangent relative to rest (the full kind's stability). */
#ifndef CSUB_DYN_DET_SIGN_H
#define CSUB_DYN_DET_SIGN_H

#include "dyn/substructure.h"

typedef struct csub_dyn_det csub_dyn_det;

/* The factorization of K_q (c_j = 0) in the pattern of `kind` on `self`: KLU on the
 * matrix with its element stress blocks condensed when there are such blocks (the mixed
 * tangent is a saddle-point matrix: det K = det A_σσ · det S, several times cheaper),
 * else one KLU; the condensed part split in two substructures per env. */
int csub_dyn_det_create(csub_context *ctx, const csub_dyn_sub_kind *kind, void *self,
                        const csub_dyn_tangent_env *env, csub_dyn_det **out);
/* sign ← sign of det K_q(q, v) in the frame state fr times its sign at rest (q = 0, no
 * motion; factored at the first call), 0 if singular. */
int csub_dyn_det_eval(csub_dyn_det *det, const csub_dyn_frame_state *fr, const csub_real *q,
                      const csub_real *v, int *sign);
/* Separator of the split factorization (0 without, or det NULL). */
long csub_dyn_det_separator(const csub_dyn_det *det);
void csub_dyn_det_free(csub_dyn_det **det);

#endif
