/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the parameters block, --set overrides and $-substitution. */
#ifndef CSUB_IO_PARAMS_H
#define CSUB_IO_PARAMS_H
#include "io/ytree.h"

/*
 * Apply the overrides ("name=value") to root's `parameters:` map, evaluate the
 * parameters in order into m->parameters, then substitute `$name`, `${expr}`
 * and embedded `${expr}` in every other scalar of the tree and infer numbers.
 * Returns CSUB_OK, CSUB_EINPUT (recorded in ctx) or CSUB_ENOMEM.
 */
int params_apply(csub_context *ctx, ynode *root, int n_over, const char *const *over, yfiles *files,
                 csub_model *m);
#endif
