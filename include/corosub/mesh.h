/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file mesh.h
 * @brief Shell and beam meshes: structured generators, Gmsh 4.1 import, VTU output.
 *
 * Conventions of the generators (SI units):
 * - tube: axis along +x from x = 0 (root) to x = length (tip); the point at
 *   circumferential angle a is (x, R cos a, R sin a). The half model keeps
 *   0 <= a <= pi (z >= 0, symmetry plane z = 0). n_circ elements around the
 *   modelled part of the circumference, n_axial along the length; `grading`
 *   is the ratio of the last (tip) to the first (root) element length
 *   (1 = uniform, > 1 refines towards the root).
 *   Node sets: "root" (x = 0), "tip" (x = length), "symmetry" (z = 0 edges, half only).
 * - plate / strip: rectangle [0, length] x [0, width] in the x-y plane,
 *   n1 x n2 elements. Node sets "x0", "x1", "y0", "y1".
 * - panel: cylindrical panel of radius R about the x axis, axial length
 *   `length`, opening angle `angle` (rad) symmetric about the +z direction... see
 *   the generator's documentation in this header.
 * - hemisphere: quarter hemisphere with a hole (polar angle `hole_angle`, rad).
 * - line: 2-node beam elements along +x, n1 elements.
 * - gmsh: a `.msh` 4.1 ASCII file; physical groups become named sets.
 */
#ifndef COROSUB_MESH_H
#define COROSUB_MESH_H

#include "corosub/core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum csub_mesh_kind {
  CSUB_MESH_TUBE = 0,
  CSUB_MESH_PLATE,
  CSUB_MESH_STRIP,
  CSUB_MESH_PANEL,
  CSUB_MESH_HEMISPHERE,
  CSUB_MESH_LINE,
  CSUB_MESH_GMSH
} csub_mesh_kind;

/** What a model file says about a substructure's mesh (filled by the model parser). */
typedef struct csub_mesh_spec {
  csub_mesh_kind kind;
  csub_real radius;     /**< tube, panel, hemisphere [m] */
  csub_real length;     /**< tube, panel, plate, strip, line [m] */
  csub_real width;      /**< plate, strip [m] */
  csub_real angle;      /**< panel opening angle [rad] */
  csub_real hole_angle; /**< hemisphere: polar angle of the hole's edge from the pole [rad] */
  csub_real grading;    /**< tube: tip/root element length ratio (1 uniform) */
  int n_circ;           /**< tube, panel: elements around */
  int n_axial;          /**< tube, panel, line: elements along */
  int n1, n2;           /**< plate, strip, hemisphere: elements in each direction */
  int half;             /**< tube: 1 for the half model (symmetry about z = 0) */
  char path[1024];      /**< gmsh: path of the .msh file, already resolved */
} csub_mesh_spec;

#ifdef __cplusplus
}
#endif
#endif
