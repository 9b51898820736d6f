/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file study.h
 * @brief The user-facing studies behind the program's verbs: a model file's
 *        substructure built into a finite-element model, and the `check`,
 *        `modes` and `buckle` studies with their result files.
 *
 * Result folders hold CSV tables (header row, units in the column names),
 * `summary.json` with the key scalar results, and VTU files for ParaView.
 */
#ifndef COROSUB_STUDY_H
#define COROSUB_STUDY_H

#include <stdio.h>

#include "corosub/core.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What the static/eigen studies do with the system's joints. */
typedef enum csub_study_support {
  /** Joints hold their nodes still: clamp and prescribed-rotation joints fix all
   *  6 dofs (the hub at rest), spherical joints the translations, revolute
   *  joints everything except the rotation about their (global-axis) axis. */
  CSUB_SUPPORT_JOINTS_FIXED = 0,
  /** No joints: the substructure floats freely (six rigid-body modes). */
  CSUB_SUPPORT_FREE
} csub_study_support;

/** A substructure of a model built as a full finite-element model. */
typedef struct csub_study_fe {
  const csub_model *model;   /**< not owned */
  int substructure;          /**< index into model->substructures */
  csub_mesh *mesh;           /**< owned */
  csub_fe_model *fe;         /**< owned, finalized */
  csub_index *node_point;    /**< model node index -> fe point, -1 if not attached (owned) */
} csub_study_fe;

/**
 * Build substructure `isub` of `model`: generate or read its mesh, create the
 * finite-element model with its material and section, apply the boundary
 * conditions, the rigid interface cross-sections (each following its system
 * node), the joints (per `support`), the point masses on attached nodes, and
 * the items of load case `load_case` (NULL or "" for none), then finalize.
 * Semantic errors are reported against the model file (file:line:col).
 * @return CSUB_OK; CSUB_EINPUT (unknown node set, joint on an unattached node,
 *         a model this version cannot build: several substructures coupled by
 *         joints); the mesh and fe codes. On failure *out is NULL.
 */
CSUB_API int csub_study_fe_build(csub_context *ctx, const csub_model *model, int isub,
                                 const char *load_case, csub_study_support support,
                                 csub_study_fe **out);
/** Free a built substructure (accepts NULL; clears the pointer). */
CSUB_API void csub_study_fe_free(csub_study_fe **sub);

/**
 * `corosub check`: build every substructure and print the model's size to `out`
 * (elements, nodes, unknowns by kind) as `check: key = value` lines.
 */
CSUB_API int csub_study_check(csub_context *ctx, const csub_model *model, FILE *out);

/**
 * `corosub modes`: lowest natural frequencies of each substructure with the
 * joints fixed (for the tube: the cantilever on the hub at rest). Writes
 * `modes.csv` (mode, frequency_hz, classification), `mode_<k>.vtu` for the
 * first modes and `summary.json` (`frequencies_hz`, ascending) into dir.
 */
CSUB_API int csub_study_modes(csub_context *ctx, const csub_model *model, const char *dir);

/**
 * `corosub buckle`: linear buckling load factors of the static load case
 * (`solver.path.load_case`, default "path") about the linear prestress state.
 * Writes `buckling.csv`, `buckle_<k>.vtu` and `summary.json` (`load_factors`).
 */
CSUB_API int csub_study_buckle(csub_context *ctx, const csub_model *model, const char *dir);

#ifdef __cplusplus
}
#endif
#endif
