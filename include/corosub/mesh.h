/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file mesh.h
 * @brief Shell and beam meshes: structured generators, Gmsh 4.1 import, checks,
 *        geometry helpers and VTU/PVD output.
 *
 * A mesh holds nodes (coordinates, SI units), elements of ONE type (4-node
 * quadrilaterals or 2-node lines, 0-based connectivity) and named node and
 * element sets. It is an opaque handle: the arrays are read through accessor
 * functions that return const pointers into the mesh (valid until the mesh is
 * freed), so the layout of the sets can change without breaking callers while
 * element loops still run over plain arrays at no cost.
 *
 * Conventions of the generators (SI units). Every generator numbers its nodes
 * "ring by ring" (the circumferential / across index runs fastest) and orders
 * each quadrilateral's nodes counter-clockwise about the surface normal
 * n = (x1 - x0) x (x3 - x0), which points OUTWARD (away from the axis or the
 * centre) for the tube, the panel and the hemisphere, and along +z for plates.
 *
 * - tube: axis along +x from x = 0 (root) to x = length (tip); the point at
 *   circumferential angle a is (x, R cos a, R sin a). The half model keeps
 *   0 <= a <= pi (z >= 0, symmetry plane z = 0). n_circ elements around the
 *   modelled part of the circumference, n_axial along the length; `grading`
 *   is the ratio of the last (tip) to the first (root) element length
 *   (1 = uniform, > 1 refines towards the root; 0 is read as 1). Element
 *   lengths form a geometric series h_k = h_0 q^k, q = grading^(1/(n_axial-1)).
 *   Node k of ring j (x = x_j) is node j*n_ring + k with n_ring = n_circ (full:
 *   the circumference closes without a duplicate node) or n_circ + 1 (half);
 *   node k sits at a = k * (2 pi or pi) / n_circ. Element k of band j is
 *   element j*n_circ + k with nodes (j,k) (j,k+1) (j+1,k+1) (j+1,k), k+1 taken
 *   modulo n_circ for the full tube.
 *   Node sets: "root" (x = 0), "tip" (x = length), "symmetry" (z = 0 edges,
 *   half only: a = 0 then a = pi, ring by ring), "symmetry_a0" (a = 0, y > 0)
 *   and "symmetry_api" (a = pi, y < 0), half only. Element sets: "all".
 * - plate / strip: rectangle [0, length] x [0, width] in the x-y plane,
 *   n1 x n2 elements (n1 along x, n2 along y; a strip with n2 = 0 gets one
 *   element across). Node (i, j) at x = i*length/n1, y = j*width/n2 is node
 *   j*(n1+1) + i; normals +z. Node sets "x0", "x1", "y0", "y1" (the four
 *   edges) and the corners "x0y0", "x1y0", "x0y1", "x1y1". Element sets: "all".
 * - panel: cylindrical panel of radius R about the x axis, axial length
 *   `length` (x from 0 to length), opening angle `angle` (rad, 0 < angle < 2 pi)
 *   symmetric about +z: the point at angle p is (x, R sin p, R cos p) with
 *   -angle/2 <= p <= angle/2, so the crown (p = 0) is the line (x, 0, R).
 *   The Scordelis–Lo roof is R = 25, length = 50, angle = 80 deg (+-40 deg).
 *   n_circ elements across the modelled angle, n_axial along the modelled
 *   length. With `quarter` = 1 only 0 <= x <= length/2 and 0 <= p <= angle/2
 *   are meshed (the usual quarter model). Node (j, k) (axial j, angle k) is
 *   node j*(n_circ+1) + k, angle increasing with k.
 *   Node sets: "x0" (curved edge x = 0), "x1" (curved edge x = length, full
 *   only), "edge0" (straight edge p = -angle/2, full only), "edge1" (straight
 *   edge p = +angle/2), "crown" (p = 0: the symmetry line; present when a node
 *   line lies there, i.e. quarter or n_circ even), "midspan" (x = length/2:
 *   the other symmetry line; quarter or n_axial even), and the one-node sets
 *   "edge1_mid" (and "edge0_mid" full only) = straight edge at midspan and
 *   "crown_mid" = crown at midspan, when those nodes exist. Element sets: "all".
 * - hemisphere: quarter hemisphere of radius R centred at the origin, pole on
 *   +z, with a hole at the pole of polar angle `hole_angle` (rad, the pinched
 *   hemisphere benchmark: R = 10, hole_angle = 18 deg). The point at polar
 *   angle t (from +z) and azimuth f is R (sin t cos f, sin t sin f, cos t),
 *   hole_angle <= t <= pi/2, 0 <= f <= pi/2. n1 elements along the meridian
 *   (from the equator to the hole, ring 0 = equator), n2 around the azimuth:
 *   node (j, k) is node j*(n2+1) + k at f = k*(pi/2)/n2. Node sets: "equator"
 *   (t = pi/2), "hole" (t = hole_angle), "sym_xz" (f = 0, the plane y = 0),
 *   "sym_yz" (f = pi/2, the plane x = 0), and the load points "equator_x"
 *   (R, 0, 0) and "equator_y" (0, R, 0). Element sets: "all".
 * - line: 2-node beam elements along +x from x = 0 to x = length, n_axial
 *   elements (n1 is accepted when n_axial is 0), graded like the tube. Node i
 *   is at x_i. Node sets "x0" and "root" (x = 0), "x1" and "tip" (x = length). Element sets: "all".
 * - gmsh: a `.msh` 4.1 ASCII file; physical groups become named sets (see
 *   csub_mesh_read_gmsh).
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
  csub_real grading; /**< tube, line: tip/root element length ratio (1 uniform; 0 is read as 1) */
  int n_circ;        /**< tube, panel: elements around (tube: >= 3 full, >= 2 half) */
  int n_axial;       /**< tube, panel, line: elements along */
  int n1, n2;        /**< plate, strip: along x, along y; hemisphere: meridian, azimuth;
                             line: n1 is used when n_axial is 0 */
  int half;          /**< tube: 1 for the half model (symmetry about z = 0) */
  char path[1024];   /**< gmsh: path of the .msh file, already resolved */
  int quarter;       /**< panel: 1 for the quarter model (0 <= x <= length/2, p >= 0) */
  /** placement (model key `substructures.<name>.placement`): every generated (or read)
   *  node x is mapped to place_origin + place_rotation x by csub_mesh_generate, before
   *  anything else sees the mesh; 0 (a zeroed spec): no placement */
  int placed;
  csub_real place_origin[3];   /**< [m] */
  csub_real place_rotation[9]; /**< row-major, orthonormal with det +1 (checked: CSUB_EINPUT) */
} csub_mesh_spec;

/** Element type of a mesh; the value is the number of nodes per element. */
typedef enum csub_element_type {
  CSUB_ELEMENT_LINE2 = 2, /**< 2-node line (beam) */
  CSUB_ELEMENT_QUAD4 = 4  /**< 4-node quadrilateral (shell) */
} csub_element_type;

/** Opaque mesh (see the file comment for why it is opaque). */
typedef struct csub_mesh csub_mesh;

/* ---- construction -------------------------------------------------------- */

/**
 * Build a mesh from arrays (copied).
 * @param ctx        context for error messages (may be NULL)
 * @param type       element type
 * @param n_nodes    number of nodes (>= 1)
 * @param xyz        n_nodes x 3 coordinates [m], row per node
 * @param n_elements number of elements (>= 0)
 * @param conn       n_elements x type node indices, 0-based, row per element
 * @param out        receives the new mesh (no sets yet)
 * @return CSUB_OK; CSUB_EINVAL for NULL pointers or bad counts; CSUB_EINPUT
 *         for a node index out of range or a non-finite coordinate (the
 *         message names the element / node); CSUB_ENOMEM. On failure *out is NULL.
 */
CSUB_API int csub_mesh_create(csub_context *ctx, csub_element_type type, csub_index n_nodes,
                              const csub_real *xyz, csub_index n_elements, const csub_index *conn,
                              csub_mesh **out);

/** Free a mesh and set *mesh to NULL; accepts NULL and *mesh == NULL. */
CSUB_API void csub_mesh_free(csub_mesh **mesh);

/**
 * Add a named node set (indices copied, order kept, duplicates removed).
 * @return CSUB_OK; CSUB_EINVAL for NULL/empty name or a name already used by a
 *         node set; CSUB_EINPUT for an index out of range; CSUB_ENOMEM.
 *         On failure the mesh is unchanged.
 */
CSUB_API int csub_mesh_add_node_set(csub_context *ctx, csub_mesh *mesh, const char *name,
                                    csub_index n, const csub_index *indices);
/** Add a named element set; same contract as csub_mesh_add_node_set. */
CSUB_API int csub_mesh_add_element_set(csub_context *ctx, csub_mesh *mesh, const char *name,
                                       csub_index n, const csub_index *indices);

/**
 * Generate a mesh from a model file's description (see the conventions above;
 * CSUB_MESH_GMSH reads spec->path with csub_mesh_read_gmsh), then placed when
 * spec->placed (x -> place_origin + place_rotation x, every node).
 * @return CSUB_OK; CSUB_EINPUT for an invalid spec (non-positive size or
 *         count, angle out of range, a placement rotation that is not a proper
 *         rotation or non-finite, ...; the message names the field and the
 *         kind); CSUB_EINVAL for NULL arguments; CSUB_ENOMEM; the reader's
 *         codes for gmsh. On failure *out is NULL.
 */
CSUB_API int csub_mesh_generate(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out);

/** Name of a mesh kind as written in model files ("tube", "plate", ...); "unknown" otherwise. */
CSUB_API const char *csub_mesh_kind_name(csub_mesh_kind kind);

/**
 * Read a Gmsh `.msh` file, format 4.1 ASCII.
 *
 * Sections used: $MeshFormat, $PhysicalNames, $Entities, $Nodes, $Elements;
 * other sections are skipped. Element types: 3 (4-node quadrangle), 1 (2-node
 * line), 15 (point). If the file has quadrangles they are the mesh's elements
 * and lines/points only define sets; otherwise lines are the elements. Each
 * physical group becomes a node set (all nodes of its elements, ascending)
 * named by $PhysicalNames (or "physical_<dim>_<tag>" when unnamed); a group of
 * the mesh's element dimension also becomes an element set of the same name.
 * Nodes keep the file's order (index = position in $Nodes); nodes not used by
 * any element are kept (csub_mesh_check reports them).
 *
 * @param ctx  context for error messages (may be NULL)
 * @param path file to read
 * @param out  receives the mesh
 * @return CSUB_OK; CSUB_EIO if the file cannot be opened or read; CSUB_EINPUT
 *         for any format error, with the message "path:line: what (expected
 *         ...)": truncated file, version other than 4.1 (2.2 and binary files
 *         are named as such), bad counts, unknown node tags, non-numeric
 *         fields, triangles or other unsupported element types, no elements;
 *         CSUB_ENOMEM. On failure *out is NULL.
 */
CSUB_API int csub_mesh_read_gmsh(csub_context *ctx, const char *path, csub_mesh **out);

/**
 * Read an Abaqus / CalculiX input deck (`.inp`): the mesh, its sets and shell sections.
 *
 * Keywords read (case-insensitive, `**` comments): *NODE [NSET=], *ELEMENT TYPE=S4 |
 * S4R (4-node shells) or B31 (2-node beams) [ELSET=], *NSET NSET= and *ELSET ELSET=
 * (numbers or names of earlier sets; GENERATE: first, last[, increment]), *SHELL
 * SECTION ELSET= MATERIAL= (thickness on the next line). Every other keyword
 * (*MATERIAL, *STEP, *BOUNDARY, ...) is skipped with one notice per keyword: the
 * model file gives materials, supports and loads. Nodes and elements keep the deck's
 * order; their numbers are kept for messages (csub_mesh_node_tag). Each element set
 * also gives a node set of its nodes unless a node set has its name.
 *
 * @return CSUB_OK; CSUB_EIO if the file cannot be read; CSUB_EINPUT with
 *         "path:line: what (expected ...)" for everything refused: triangles (S3:
 *         the shell element is a quadrilateral) and other element types, a number
 *         defined twice, an unknown node or set, a bad GENERATE, a missing TYPE=,
 *         ELSET= or MATERIAL=, a non-positive thickness, *INCLUDE, non-numeric
 *         fields, no elements; CSUB_ENOMEM. On failure *out is NULL.
 */
CSUB_API int csub_mesh_read_inp(csub_context *ctx, const char *path, csub_mesh **out);

/* ---- access (a NULL mesh gives 0 counts and NULL arrays) ------------------ */

CSUB_API csub_element_type csub_mesh_element_type(const csub_mesh *mesh);
/** Nodes per element (4 or 2). */
CSUB_API int csub_mesh_nodes_per_element(const csub_mesh *mesh);
CSUB_API csub_index csub_mesh_n_nodes(const csub_mesh *mesh);
CSUB_API csub_index csub_mesh_n_elements(const csub_mesh *mesh);
/** Coordinates, n_nodes x 3 [m], row per node (read only, owned by the mesh). */
CSUB_API const csub_real *csub_mesh_coordinates(const csub_mesh *mesh);
/** Connectivity, n_elements x nodes_per_element, 0-based (read only, owned by the mesh). */
CSUB_API const csub_index *csub_mesh_connectivity(const csub_mesh *mesh);

/**
 * Look up a node set by name.
 * @param n        receives the number of nodes (0 if not found)
 * @param indices  receives a pointer to the node indices (owned by the mesh; NULL if not found)
 * @return CSUB_OK or CSUB_ENOTFOUND (nothing recorded: no context here).
 */
CSUB_API int csub_mesh_node_set(const csub_mesh *mesh, const char *name, csub_index *n,
                                const csub_index **indices);
/** Look up an element set by name; same contract as csub_mesh_node_set. */
CSUB_API int csub_mesh_element_set(const csub_mesh *mesh, const char *name, csub_index *n,
                                   const csub_index **indices);
/** Number of node sets; their names by position 0..count-1 (NULL when out of range). */
CSUB_API int csub_mesh_n_node_sets(const csub_mesh *mesh);
CSUB_API const char *csub_mesh_node_set_name(const csub_mesh *mesh, int i);
CSUB_API int csub_mesh_n_element_sets(const csub_mesh *mesh);
CSUB_API const char *csub_mesh_element_set_name(const csub_mesh *mesh, int i);

/**
 * The number a mesh file gives node i / element e (Gmsh's tag, the .inp deck's
 * number), which messages quote; i (e) for a generated mesh; -1 out of range.
 */
CSUB_API long long csub_mesh_node_tag(const csub_mesh *mesh, csub_index i);
CSUB_API long long csub_mesh_element_tag(const csub_mesh *mesh, csub_index e);
/** Path of the file the mesh was read from; NULL for a generated mesh. */
CSUB_API const char *csub_mesh_source(const csub_mesh *mesh);
/** Shell sections of an .inp deck (*SHELL SECTION): how many (0 for other meshes). */
CSUB_API int csub_mesh_n_shell_sections(const csub_mesh *mesh);
/**
 * Section i: its element set, material name and thickness [m], and the line of the
 * deck that gave it (any output pointer may be NULL).
 * @return CSUB_OK or CSUB_ENOTFOUND (i out of range).
 */
CSUB_API int csub_mesh_shell_section(const csub_mesh *mesh, int i, const char **elset,
                                     const char **material, csub_real *thickness, long *line);

/* ---- geometry ------------------------------------------------------------ */

/**
 * Area of element e [m^2] (quad4), or its length [m] (line2). For a quad it is
 * half the norm of the cross product of the diagonals: the exact area of a
 * planar quadrilateral, the mean-plane projected area of a warped one.
 * Returns 0 for e out of range.
 */
CSUB_API csub_real csub_mesh_element_area(const csub_mesh *mesh, csub_index e);
/** Sum of csub_mesh_element_area over all elements [m^2] (or total length [m]). */
CSUB_API csub_real csub_mesh_total_area(const csub_mesh *mesh);
/**
 * Unit normal of quad e, (x2 - x0) x (x3 - x1) normalised (the counter-clockwise
 * side). Returns CSUB_OK, CSUB_EINVAL for a line mesh or e out of range,
 * CSUB_ESINGULAR for a zero-area element (normal set to 0).
 */
CSUB_API int csub_mesh_element_normal(const csub_mesh *mesh, csub_index e, csub_real normal[3]);
/** Centroid (mean of the element's nodes) [m]; zeros for e out of range. */
CSUB_API void csub_mesh_element_centroid(const csub_mesh *mesh, csub_index e, csub_real c[3]);
/** Axis-aligned bounding box of all nodes [m]. */
CSUB_API void csub_mesh_bounding_box(const csub_mesh *mesh, csub_real lo[3], csub_real hi[3]);

/* ---- checks -------------------------------------------------------------- */

/** Limits of csub_mesh_check; get the defaults from csub_mesh_check_options_default. */
typedef struct csub_mesh_check_options {
  /** Degenerate if area < min_area_ratio * (longest edge)^2 (quad) or
   *  length < min_area_ratio * bounding-box diagonal (line). Default 1e-10. */
  csub_real min_area_ratio;
  /** Badly warped if the angle between the normals of the two triangles of a
   *  quad split along either diagonal exceeds this [rad]. Default 30 deg. */
  csub_real max_warp_angle;
  /** 1: nodes used by no element are allowed; 0 (default): an error. */
  int allow_unused_nodes;
} csub_mesh_check_options;

/** What csub_mesh_check measured (all elements are examined even after a failure). */
typedef struct csub_mesh_check_report {
  csub_index n_degenerate;   /**< repeated node or (near) zero area/length */
  csub_index n_inverted;     /**< quads with a corner turning the wrong way (bow tie, re-entrant) */
  csub_index n_warped;       /**< quads warped beyond max_warp_angle */
  csub_index n_flipped;      /**< quads whose normal is opposite to a neighbour's */
  csub_index n_unused_nodes; /**< nodes used by no element */
  csub_index first_bad_element; /**< -1 if none */
  csub_real min_area, max_area; /**< element areas [m^2] (lengths for lines) */
  csub_real max_warp_angle;     /**< largest warp angle found [rad] */
} csub_mesh_check_report;

/** Fill *opts with the defaults documented in csub_mesh_check_options. */
CSUB_API void csub_mesh_check_options_default(csub_mesh_check_options *opts);

/**
 * Check a mesh for degenerate elements (repeated node, zero area), inverted
 * (bow-tie or re-entrant) and badly warped quads, quads whose orientation
 * (normal) disagrees with a neighbour's (they run along their shared edge in
 * the same direction), and unused nodes.
 * @param opts   limits (NULL = defaults)
 * @param report receives the counts (may be NULL)
 * @return CSUB_OK if the mesh passes; CSUB_EINPUT otherwise, with a message
 *         naming the first bad element (0-based) and its nodes, e.g.
 *         "element 7 (nodes 3 4 4 9): repeated node 4", or the first unused
 *         node; CSUB_EINVAL for a NULL mesh.
 */
CSUB_API int csub_mesh_check(csub_context *ctx, const csub_mesh *mesh,
                             const csub_mesh_check_options *opts, csub_mesh_check_report *report);

/* ---- VTU / PVD output ---------------------------------------------------- */

/** One data field written to a VTU file. */
typedef struct csub_vtu_field {
  const char *name;      /**< field name (XML-escaped on output), e.g. "velocity_m_per_s" */
  int n_components;      /**< values per node or cell (1 scalar, 3 vector, ...; 1..9) */
  const csub_real *data; /**< n_nodes (or n_elements) x n_components, row per node/cell */
} csub_vtu_field;

/** One value of a VTU file's FieldData (the whole dataset's: time, load factor, ...). */
typedef struct csub_vtu_value {
  const char *name; /**< e.g. "TimeValue" (ParaView's time), "load_factor" */
  csub_real value;
} csub_vtu_value;

/**
 * Write the mesh as a ParaView XML UnstructuredGrid (.vtu, ASCII), atomically
 * (a temporary file in the same folder, renamed onto path when complete).
 * The points are the undeformed mesh (ParaView's Warp By Vector on
 * "displacement" shows the deformed one).
 * @param displacement  NULL, or n_nodes x 3 displacements [m], written as the
 *                      point field "displacement"
 * @param n_point_fields, point_fields  per-node fields
 * @param n_cell_fields, cell_fields    per-element fields
 * A node set or element set is not written (use fields).
 * @return CSUB_OK; CSUB_EINVAL for NULL mesh/path, a NULL field name or data,
 *         or n_components out of 1..9; CSUB_EINPUT for a non-finite value (the
 *         message names the field and the node/cell); CSUB_EIO if the file
 *         cannot be written (nothing is left on disk, an existing file at path
 *         is untouched).
 */
CSUB_API int csub_vtu_write(csub_context *ctx, const char *path, const csub_mesh *mesh,
                            const csub_real *displacement, int n_point_fields,
                            const csub_vtu_field *point_fields, int n_cell_fields,
                            const csub_vtu_field *cell_fields);
/**
 * csub_vtu_write with n_values FieldData values (one number each, for the whole
 * dataset: e.g. TimeValue, load_factor, frequency_hz, mode). Same returns; a
 * NULL or empty name or a non-finite value is CSUB_EINVAL / CSUB_EINPUT.
 */
CSUB_API int csub_vtu_write_ex(csub_context *ctx, const char *path, const csub_mesh *mesh,
                               const csub_real *displacement, int n_point_fields,
                               const csub_vtu_field *point_fields, int n_cell_fields,
                               const csub_vtu_field *cell_fields, int n_values,
                               const csub_vtu_value *values);

/**
 * A ParaView time series (.pvd). Every csub_pvd_add rewrites the whole small
 * file atomically (temporary file + rename), so an interrupted run still
 * leaves a valid .pvd listing the steps written so far.
 */
typedef struct csub_pvd csub_pvd;

/**
 * Start a series at path and write it at once (an empty, valid collection).
 * @return CSUB_OK, CSUB_EINVAL (NULL arguments), CSUB_EIO, CSUB_ENOMEM; on
 *         failure *out is NULL.
 */
CSUB_API int csub_pvd_open(csub_context *ctx, const char *path, csub_pvd **out);
/**
 * Add a dataset at time [s]; `file` is written as given (make it relative to
 * the .pvd's folder so the series can be moved). Rewrites the .pvd.
 * @return CSUB_OK; CSUB_EINVAL (NULL arguments, non-finite time); CSUB_EIO
 *         (the previous .pvd stays on disk; the entry is kept in memory and
 *         written by the next successful add); CSUB_ENOMEM (series unchanged).
 */
CSUB_API int csub_pvd_add(csub_context *ctx, csub_pvd *pvd, csub_real time, const char *file);
/** Number of datasets added so far. */
CSUB_API int csub_pvd_count(const csub_pvd *pvd);
/**
 * Write the .pvd a last time and free the series; sets *pvd to NULL; accepts
 * NULL. Returns CSUB_OK or CSUB_EIO (the series is freed in either case).
 */
CSUB_API int csub_pvd_close(csub_context *ctx, csub_pvd **pvd);

#ifdef __cplusplus
}
#endif
#endif
