/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file study_reduce.h
 * @brief The `reduce` study: a model file's substructure reduced by component mode synthesis
 *        (reduce.h) with its basis cache keyed by what the basis depends on.
 *        Implemented in src/study/reduce.c.
 */
#ifndef COROSUB_STUDY_REDUCE_H
#define COROSUB_STUDY_REDUCE_H

#include "corosub/core.h"
#include "corosub/model.h"
#include "corosub/reduce.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Key of the reduced basis of substructure `isub`: SHA-256 (64 hex digits) of exactly
 * what the basis depends on — the substructure's mesh spec (and the bytes of a gmsh
 * file), element family, mass lumping, material (E, ν, ρ), thickness or beam section,
 * boundary conditions, the mesh placement (origin and rotation, so a rotated copy is
 * never mistaken for the original), interfaces (node set and reference point), the point masses on
 * the interface nodes, the resolved reduction options (counts, d_factor, stress,
 * critical_modes; `full` as model 1) and the basis load case (sign, factor, the items
 * acting on this substructure). NOT motions, joints, solver settings, outputs, damping,
 * gravity or other substructures, so a sweep over accel_scale or t_end reuses one basis.
 * @param stress  −1: the model's formulation (`auto` counts as split); else a
 *                csub_reduce_stress value replacing it
 * @param key  receives 64 lower-case hex digits and a NUL
 * @return CSUB_OK; CSUB_EINVAL (NULL, isub or stress out of range); CSUB_EIO (gmsh file
 *         unreadable).
 */
CSUB_API int csub_study_reduce_key(csub_context *ctx, const struct csub_model *model, int isub,
                                   int stress, char key[65]);

/**
 * The reduced substructure `isub` of a model, cached by its basis key
 * (csub_study_reduce_key, stored in the file's hash field): if `file` holds that key it
 * is loaded, else if the shared copy <outputs.basis_cache>/<substructure>.basis-
 * <first 16 hex digits of the key>.csubred holds it, that one is loaded; otherwise the
 * basis is built (fe model with ALL interfaces free: the first interface becomes the
 * frame, its rigid fields the leading columns; counts, stress formulation and critical
 * modes from substructure.reduction, `full` taken as model 1; static states from its
 * load case) and written atomically to `file` and to the shared copy. A CONDENSED or
 * SPLIT basis with static modes is derived from the TIED basis of the same columns (built
 * and cached first if missing, or taken from its shared copy), so the costly static states
 * are computed once for all formulations. `stress: auto` (the model2 default) is SPLIT;
 * csub_study_reduce_as chooses explicitly.
 * @param file     cache file (NULL: csub_study_reduced_path)
 * @param rebuild  1: build even if the cache is valid
 * @param out      receives the object (NULL on failure)
 * @param stats    build statistics (zeros when loaded from the cache); may be NULL
 * @param cached   receives 1 if loaded from the cache; may be NULL
 * @return the codes of csub_study_fe_build, csub_reduce_build, csub_reduced_write.
 */
CSUB_API int csub_study_reduce(csub_context *ctx, const struct csub_model *model, int isub,
                               const char *file, int rebuild, csub_reduced **out,
                               csub_reduce_stats *stats, int *cached);
/**
 * csub_study_reduce with the stress formulation chosen by the caller: stress −1 keeps the
 * model's (`auto`: split, in every study), 0..2 (csub_reduce_stress) replace it
 * (docs/reduction.md, "Defaults").
 * @return as csub_study_reduce; CSUB_EINVAL for stress out of range.
 */
CSUB_API int csub_study_reduce_as(csub_context *ctx, const struct csub_model *model, int isub,
                                  int stress, const char *file, int rebuild, csub_reduced **out,
                                  csub_reduce_stats *stats, int *cached);
/** Default cache file of substructure isub: <outputs.basis_cache>/<substructure>.csubred
 * (outputs.basis_cache defaults to results/<model name>-reduce). */
CSUB_API int csub_study_reduced_path(const struct csub_model *model, int isub, char *buf,
                                     size_t size);
/**
 * `corosub reduce`: reduce every substructure into <dir>/<substructure>.csubred and write
 * <dir>/reduce.csv (substructure, column, kind, value, label) and <dir>/summary.json
 * (counts by kind, build times, static states, asymmetry). Prints `reduce: key = value`.
 */
CSUB_API int csub_study_reduce_run(csub_context *ctx, const struct csub_model *model,
                                   const char *dir);

/**
 * The reduced model of substructure isub (csub_study_reduce_as with the default cache
 * file; the model's formulation, `stress: auto` = SPLIT) as a static path problem with
 * its frame clamped (csub_reduced_path_create): what `corosub path --set
 * reduction=model2` traces (csub_study_path adds outputs from the expanded states). The
 * load is the one of the substructure's static-state load case
 * (reduction.static_states.load_case) when the model has it (also for model 1), else
 * none: then Ψᵀp is zero and csub_path_create refuses the problem.
 * @param red  receives the reduced model (caller frees after *rp)
 * @param rp   receives the path object (caller frees with csub_reduced_path_free)
 * @param pb   filled; valid while *rp and *red live
 * @return the codes of csub_study_reduce and csub_reduced_path_create; on failure
 *         *red and *rp are NULL.
 */
CSUB_API int csub_study_reduced_path_problem(csub_context *ctx, const struct csub_model *model,
                                             int isub, csub_reduced **red, csub_reduced_path **rp,
                                             csub_path_problem *pb);
/**
 * `corosub modes` on a reduced substructure: the lowest n_modes frequencies [Hz] of
 * the reduced model (csub_study_reduce, then csub_reduced_modes).
 */
CSUB_API int csub_study_reduced_modes(csub_context *ctx, const struct csub_model *model, int isub,
                                      int n_modes, csub_real *freq_hz);

#ifdef __cplusplus
}
#endif
#endif
