/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The basis build for a mesh placed by a rigid motion (used by the study room). */
#ifndef CSUB_REDUCE_PLACED_H
#define CSUB_REDUCE_PLACED_H

#include "corosub/reduce.h"

/**
 * csub_reduce_build for a mesh placed by x -> o + R x (model key
 * substructures.<name>.placement): the computed eigenvectors (natural and critical modes)
 * get their sign and, for a repeated eigenvalue, their eigenspace basis from their
 * components in the body axes, so the basis of a placed copy is the placed basis of the
 * unplaced mesh (frame and constraint coordinates are vectors in the global axes: q' = R q
 * on each triplet; internal coordinates equal) and the reduced energy, force and tangent
 * agree at the mapped coordinates. The translation o needs nothing: every column is
 * built about the interface points.
 * @param body  R, row-major (body → global), or NULL for the identity (csub_reduce_build)
 * @return as csub_reduce_build.
 */
int red_build_placed(csub_context *ctx, csub_fe_model *fe, int n_interfaces,
                     const csub_index *interfaces, const csub_reduce_options *opts,
                     const csub_real body[9], csub_reduced **out, csub_reduce_stats *stats);
#endif
