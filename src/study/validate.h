/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: semantic checks of a built substructure against its model file. */
#ifndef CSUB_STUDY_VALIDATE_H
#define CSUB_STUDY_VALIDATE_H
#include "corosub/study.h"

/*
 * Semantic validation of a built (finalized) substructure, run at the end of
 * csub_study_fe_build (which has run csub_study_validate_mesh on the mesh
 * before creating the finite-element model). All checks are graph reasoning
 * or 6x6 algebra (no factorization), in this order:
 *  1. joints and point masses on system nodes that no substructure's interface
 *     attaches (their effect would be silently lost), two joints to ground on
 *     one node that fix the same dofs, and a clamp on the cross-section of a
 *     node that a revolute or prescribed-rotation joint moves (over-constrained);
 *  2. parts of the mesh (connected components through elements and rigid
 *     interface sections) attached to no interface and no boundary condition,
 *     when the mesh has more than one part;
 *  3. with `support` = CSUB_SUPPORT_JOINTS_FIXED (the static and eigen
 *     studies): every part must be held against all six rigid-body motions by
 *     its eliminated dofs (clamps, symmetry planes, joints to ground), i.e. the
 *     6 x 6 Gram matrix of the constraint rows applied to the rigid motions
 *     u = t + w x X, theta = w has full rank; otherwise the stiffness would be
 *     singular and the message names a free rigid-body motion.
 * Errors go through csub_model_report in the file:line:col: field: message
 * (expected ...) form.
 * @return CSUB_OK; CSUB_EINPUT for a refused model; CSUB_ENOMEM; CSUB_EINVAL
 *         (NULL s). Nothing is changed in s either way.
 */
int csub_study_validate_fe(csub_context *ctx, const csub_study_fe *s, csub_study_support support);

/*
 * Mesh quality of substructure `sub` (csub_mesh_check: degenerate, inverted,
 * badly warped or flipped elements, unused nodes), run on the freshly
 * generated mesh before the finite-element model is created (whose set-up
 * would otherwise refuse a degenerate element without saying where the mesh
 * was defined). The message names the element (0-based, file order) and the
 * mesh file.
 * @return CSUB_OK or CSUB_EINPUT, reported at sub->mesh_loc.
 */
int csub_study_validate_mesh(csub_context *ctx, const csub_model_substructure *sub,
                             const csub_mesh *mesh);
#endif
