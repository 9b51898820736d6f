/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file model.h
 * @brief The model file: loading a YAML model (includes, parameters, --set
 *        overrides) into plain read-only structs, with source locations.
 *
 * The format is specified in docs/model-format.md. All values are SI units.
 *
 * Design: `csub_model` is a *transparent* struct owned by the library. The
 * model is plain, read-only data consumed by many later stages (mesh,
 * reduction, system assembly, studies); accessor functions for each of some
 * hundred fields would only add noise. Callers read the fields directly and
 * must not modify or free anything inside: only csub_model_load() creates a
 * model and only csub_model_free() releases it. Cross references (a joint's
 * node, a substructure's material) are resolved at load time and stored both
 * by name and by index into the corresponding array, so later stages never
 * search by name.
 *
 * Every entity records where it was written (file, line, column; 1-based),
 * so that later stages can report semantic errors against the model file in
 * the same `file:line:col: field.path: message` form as the parser, with
 * csub_model_report().
 */
#ifndef COROSUB_MODEL_H
#define COROSUB_MODEL_H

#include "corosub/core.h"
#include "corosub/factor.h"
#include "corosub/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Capacity of the name fields below (names are at most 63 characters). */
#define CSUB_MODEL_NAME_MAX 64
/** Capacity of path fields (output directory, table files). */
#define CSUB_MODEL_PATH_MAX 1024

/**
 * Where something was written. `file` points into storage owned by the model
 * (valid until csub_model_free); `line` and `col` count from 1. Values that
 * came from a `--set name=value` override have file "--set", line = index of
 * the override + 1 and col = the column of the value inside "name=value".
 */
typedef struct csub_model_location {
  const char *file;
  int line;
  int col;
} csub_model_location;

/** A parameter of the `parameters:` block, after overrides and evaluation. */
typedef struct csub_model_param {
  char name[CSUB_MODEL_NAME_MAX];
  int is_string;           /**< 1: `string` holds the value; 0: `number` does */
  csub_real number;        /**< numeric value (units as used in the file) */
  char *string;            /**< string value, NULL for numbers */
  csub_model_location loc; /**< where the final value was written */
} csub_model_param;

/** Isotropic linear elastic material. */
typedef struct csub_model_material {
  char name[CSUB_MODEL_NAME_MAX];
  csub_real young;   /**< Young's modulus E > 0 [Pa] */
  csub_real poisson; /**< Poisson's ratio, -1 < nu < 0.5 [-] */
  csub_real density; /**< mass density >= 0 [kg/m^3] */
  csub_model_location loc;
} csub_model_material;

/** Element family of a substructure. */
typedef enum csub_element_family {
  CSUB_ELEMENT_SHELL_MIXED = 0, /**< mixed Hellinger-Reissner shell (seed Eqs. 12-15) */
  CSUB_ELEMENT_BEAM_MIXED       /**< mixed beam */
} csub_element_family;

/** Beam cross-section (beam_mixed only). */
typedef struct csub_model_beam_section {
  csub_real area;         /**< A > 0 [m^2] */
  csub_real iy, iz;       /**< second moments about the section axes y, z > 0 [m^4] */
  csub_real torsion_j;    /**< torsion constant J > 0 [m^4] */
  csub_real shear_area_y; /**< shear areas [m^2]; default = area (no shear correction) */
  csub_real shear_area_z;
  csub_real orientation[3]; /**< vector fixing the section's local y axis (global frame) */
} csub_model_beam_section;

/** Degree-of-freedom bits for boundary conditions. */
enum {
  CSUB_DOF_UX = 1 << 0,
  CSUB_DOF_UY = 1 << 1,
  CSUB_DOF_UZ = 1 << 2,
  CSUB_DOF_RX = 1 << 3,
  CSUB_DOF_RY = 1 << 4,
  CSUB_DOF_RZ = 1 << 5,
  CSUB_DOF_ALL = 63
};

typedef enum csub_bc_kind {
  CSUB_BC_CLAMP = 0, /**< the dofs in `dofs` are fixed to zero */
  CSUB_BC_SYMMETRY   /**< symmetry plane with normal axis `normal_axis` */
} csub_bc_kind;

/** A boundary condition on a node set of a substructure's mesh. */
typedef struct csub_model_bc {
  csub_bc_kind kind;
  char set[CSUB_MODEL_NAME_MAX]; /**< node set of the mesh */
  unsigned dofs;                 /**< CSUB_DOF_* mask; for a symmetry plane, the dofs it fixes */
  int normal_axis;               /**< symmetry: 0 = x, 1 = y, 2 = z; -1 for clamps */
  int implied;                   /**< 1 if added by `symmetry: half` of the tube generator */
  csub_model_location loc;
} csub_model_bc;

/** A rigid interface cross-section: node set `set` follows system node `node` (6 DOF). */
typedef struct csub_model_interface {
  char name[CSUB_MODEL_NAME_MAX];
  char set[CSUB_MODEL_NAME_MAX];
  char node[CSUB_MODEL_NAME_MAX];
  int node_index; /**< index into csub_model.nodes */
  csub_model_location loc;
} csub_model_interface;

typedef enum csub_reduction_kind {
  CSUB_REDUCTION_FULL = 0, /**< no reduction: all finite-element unknowns */
  CSUB_REDUCTION_MODEL1,   /**< constraint modes + natural modes (seed "model 1") */
  CSUB_REDUCTION_MODEL2,   /**< constraint + natural + static equilibrium modes ("model 2") */
  CSUB_REDUCTION_CUSTOM    /**< counts given explicitly */
} csub_reduction_kind;

/** The model file's name of a csub_reduction_kind ("full", "model1", "model2", "custom";
 *  the one table the reader parses `reduction.strategy` with); NULL for another value. */
CSUB_API const char *csub_reduction_kind_name(int kind);

/**
 * Reduction strategy of a substructure. Constraint modes are implied by the
 * interfaces (6 per interface). Static equilibrium modes are taken from the
 * lowest equilibrium path of load case `load_case`: state C at its limit
 * point and state D at `d_factor` times C's tip deflection, each with both
 * signs of the load (seed Fig. 6), so static_modes is normally 4.
 */
typedef struct csub_model_reduction {
  csub_reduction_kind kind;
  int natural_modes;     /**< fixed-interface natural modes (model1 default 14, model2 10) */
  int static_modes;      /**< static equilibrium modes (model2 default 4) */
  int modal_derivatives; /**< modal derivatives (default 0) */
  char load_case[CSUB_MODEL_NAME_MAX]; /**< load case of the static states (default "path") */
  int load_case_index; /**< index into csub_model.load_cases, -1 if no static modes */
  csub_real d_factor;  /**< state D at d_factor x tip deflection of C (default 1.5) [-] */
  csub_model_location loc;
  /** `stress`: how the element stresses enter the reduced model, the values of
   *  csub_reduce_stress (reduce.h): 0 condensed, 1 tied, 2 split, or -1 `auto` (the
   *  model2 default: tied in static path studies, condensed in the other studies; else
   *  default condensed; docs/reduction.md) */
  int stress;
  /** `critical_modes`: critical modes per state C, 0..8 (model2 default 1, else 0) */
  int critical_modes;
  /** `stress_pairs`: the pair stresses of a split stress space, the values of
   *  csub_stress_pairs (reduce.h): 0 `auto` (default: the constraint columns' pairs without
   *  static modes, none with them), 1 `none`, 2 `constraint` */
  int stress_pairs;
} csub_model_reduction;

/** A substructure: mesh, element family, material, section, BCs, interfaces, reduction. */
typedef struct csub_model_substructure {
  char name[CSUB_MODEL_NAME_MAX];
  csub_mesh_spec mesh;
  csub_element_family element;
  char material[CSUB_MODEL_NAME_MAX];
  int material_index;              /**< index into csub_model.materials */
  csub_real thickness;             /**< shells: wall thickness > 0 [m]; 0 for beams */
  csub_model_beam_section section; /**< beams only (zeros for shells) */
  int n_bcs;
  csub_model_bc *bcs;
  int n_interfaces;
  csub_model_interface *interfaces;
  csub_model_reduction reduction;
  csub_model_location loc;
  csub_model_location mesh_loc; /**< where the `mesh:` block is (for mesh-stage errors) */
  int mass_lumped;              /**< `mass: lumped` (1) or `consistent` (0, default) */
} csub_model_substructure;

/** A system node (a pose on SE(3)); interfaces and joints refer to it. */
typedef struct csub_model_node {
  char name[CSUB_MODEL_NAME_MAX];
  csub_real position[3]; /**< reference position [m] */
  csub_model_location loc;
} csub_model_node;

typedef enum csub_joint_kind {
  CSUB_JOINT_CLAMP = 0,          /**< node fixed (6 DOF) */
  CSUB_JOINT_REVOLUTE,           /**< rotation about `axis` free */
  CSUB_JOINT_SPHERICAL,          /**< rotations free, position fixed */
  CSUB_JOINT_PRESCRIBED_ROTATION /**< rotation about the motion's axis driven by `motion` */
} csub_joint_kind;

/** A joint between system node `node` and `other` (-1 = ground). */
typedef struct csub_model_joint {
  char name[CSUB_MODEL_NAME_MAX];
  csub_joint_kind kind;
  char node[CSUB_MODEL_NAME_MAX];
  int node_index;
  char other[CSUB_MODEL_NAME_MAX];  /**< "" for ground */
  int other_index;                  /**< -1 for ground */
  csub_real axis[3];                /**< unit axis (revolute, prescribed rotation) [-] */
  char motion[CSUB_MODEL_NAME_MAX]; /**< prescribed rotation only */
  int motion_index;                 /**< index into csub_model.motions, -1 if none */
  csub_model_location loc;
} csub_model_joint;

typedef enum csub_motion_law {
  CSUB_MOTION_HUB_EQ25 = 0, /**< seed Eq. (25) hub angular acceleration, times `scale` */
  CSUB_MOTION_SPINUP,       /**< Simo & Vu-Quoc spin-up: omega_s, t_s */
  CSUB_MOTION_TABLE         /**< tabulated angle or acceleration, linear interpolation */
} csub_motion_law;

typedef enum csub_table_quantity {
  CSUB_TABLE_ANGLE = 0,   /**< values are the angle [rad] */
  CSUB_TABLE_ACCELERATION /**< values are the angular acceleration [rad/s^2] */
} csub_table_quantity;

/** A prescribed rotation law psi(t) about `axis`. */
typedef struct csub_model_motion {
  char name[CSUB_MODEL_NAME_MAX];
  csub_motion_law law;
  csub_real axis[3];            /**< unit rotation axis (default +z) [-] */
  csub_real scale;              /**< hub_eq25: factor s on Eq. (25) (default 1) [-] */
  csub_real omega_s;            /**< spinup: final angular rate [rad/s] */
  csub_real t_s;                /**< spinup: spin-up time > 0 [s] */
  csub_table_quantity quantity; /**< table only */
  int n_table;                  /**< table: number of points (>= 2, strictly increasing time) */
  csub_real *time;              /**< table: times [s] */
  csub_real *value;             /**< table: angle [rad] or acceleration [rad/s^2] */
  csub_model_location loc;
} csub_model_motion;

/** A point mass (with optional rotary inertia) attached to a system node. */
typedef struct csub_model_point_mass {
  char name[CSUB_MODEL_NAME_MAX];
  char node[CSUB_MODEL_NAME_MAX];
  int node_index;
  csub_real mass;       /**< >= 0 [kg] */
  csub_real inertia[3]; /**< principal rotary inertia about the global axes >= 0 [kg m^2] */
  csub_model_location loc;
} csub_model_point_mass;

typedef enum csub_load_kind {
  CSUB_LOAD_NODAL = 0, /**< force/moment at a system node */
  CSUB_LOAD_SET_FORCE, /**< total force on a node set of a substructure */
  CSUB_LOAD_PRESSURE   /**< pressure on a whole substructure (shells) */
} csub_load_kind;

/** One item of a load case. */
typedef struct csub_model_load_item {
  csub_load_kind kind;
  char node[CSUB_MODEL_NAME_MAX];         /**< nodal */
  int node_index;                         /**< nodal, else -1 */
  char substructure[CSUB_MODEL_NAME_MAX]; /**< set force, pressure */
  int substructure_index;                 /**< else -1 */
  char set[CSUB_MODEL_NAME_MAX];          /**< set force */
  csub_real force[3];  /**< nodal: force [N]; set force: total force shared by the set [N] */
  csub_real moment[3]; /**< nodal: moment [N m] */
  csub_real pressure;  /**< pressure along the shell normal [Pa] */
  int follower;        /**< 1 if the load follows the deformation */
  csub_model_location loc;
} csub_model_load_item;

/**
 * A named load case. The applied load is lambda * sign * factor * (items),
 * where lambda is the load factor of a static path (1 for a fixed load).
 */
typedef struct csub_model_load_case {
  char name[CSUB_MODEL_NAME_MAX];
  csub_real sign;   /**< +1 or -1 (default +1) */
  csub_real factor; /**< scale of the reference load (default 1) [-] */
  int n_items;
  csub_model_load_item *items;
  csub_model_location loc;
} csub_model_load_case;

/** Solver settings (see docs/model-format.md for the defaults). */
typedef struct csub_model_solver {
  csub_real t_end;         /**< end time of dynamics [s] (default 1) */
  csub_real rtol;          /**< relative tolerance in (0, 1) (default 1e-6) */
  csub_real atol;          /**< absolute tolerance > 0 (default 1e-8) */
  csub_real atol_velocity; /**< absolute tolerance of the velocities, 0 = atol (default) */
  csub_real max_step;      /**< largest time step [s], 0 = unlimited (default) */
  csub_real initial_step;  /**< first step [s], 0 = chosen by IDA (default) */
  long max_steps;          /**< steps per run (default 100000) */
  int threads;             /**< threads of a full model's linear solver, 1–64 (default 2;
                               csub_dyn_options.threads, docs/dynamics.md) */
  /** solver.factorization: backend of the static studies' sparse factorizations (path,
   *  buckle, modes, reduce, stiffness, the run's full-model stability rows) [AUTO:
   *  csub_factor_choose, docs/la.md] */
  csub_factor_backend factorization;
  /** solver.dynamic_linear_solver, dynamic_ordering, dynamic_condense: the dynamic
   *  iteration matrix's solver (csub_dyn_options.linear_solver, ordering, condense, by
   *  name in the file) [klu, auto, none] */
  int dyn_linear_solver; /**< csub_dyn_linsol: 0 klu, 1 sundials-klu */
  csub_factor_ordering dyn_ordering;
  csub_factor_condense dyn_condense;
  struct {
    char load_case[CSUB_MODEL_NAME_MAX]; /**< default "path" */
    int load_case_index;                 /**< -1 if no such load case */
    csub_real max_load;                  /**< stop at |lambda * factor| >= max_load [N], 0 = none */
    csub_real max_deflection;            /**< stop at this tip deflection [m], 0 = none */
    csub_real arc_initial;               /**< arc-length steps in the solver's scaled norm [-] */
    csub_real arc_min;
    csub_real arc_max;
    int max_points; /**< default 200 */
    /** solver.path.corrector: csub_path_corrector by name (auto, full, modified) [auto:
     *  modified Newton on MUMPS' LDLᵀ, full Newton otherwise] */
    int corrector;
  } path;
  struct {
    int n_modes;     /**< default 20 */
    csub_real shift; /**< shift-invert shift [rad^2/s^2] (default 0) */
  } eigen;
  /** solver.damping: Rayleigh C = alpha M + beta K_lin on the elastic coordinates
   *  (docs/dynamics.md); given = 1 if the key is present (then it overrides the
   *  top-level `damping`) */
  struct {
    csub_real alpha; /**< [1/s] >= 0 (default 0) */
    csub_real beta;  /**< [s] >= 0 (default 0) */
    int given;
  } damping;
  /** reduced models in `run`: modal coordinates above this frequency are quasi-static
   *  [Hz]; 0 = automatic (docs/dynamics.md), < 0 = none (default 0) */
  csub_real quasi_static_above_hz;
} csub_model_solver;

typedef enum csub_output_kind {
  CSUB_OUTPUT_DISPLACEMENT = 0,      /**< displacement of a system node [m] */
  CSUB_OUTPUT_RELATIVE_DISPLACEMENT, /**< displacement of `node` in the frame of `frame`,
                                          relative to the undeformed rotating axis [m] */
  CSUB_OUTPUT_ROTATION,              /**< rotation vector of a system node [rad] */
  CSUB_OUTPUT_JOINT_REACTION,        /**< force and moment of a joint [N, N m] */
  CSUB_OUTPUT_ENERGY                 /**< kinetic, strain and total energy [J] */
} csub_output_kind;

/** A named output quantity (a column group of the history table). */
typedef struct csub_model_output {
  char name[CSUB_MODEL_NAME_MAX];
  csub_output_kind kind;
  char node[CSUB_MODEL_NAME_MAX];
  int node_index; /**< displacement, rotation */
  char frame[CSUB_MODEL_NAME_MAX];
  int frame_index; /**< relative displacement */
  char joint[CSUB_MODEL_NAME_MAX];
  int joint_index; /**< joint reaction */
  int component;   /**< 0, 1, 2 for x, y, z; -1 = all (default) */
  csub_model_location loc;
} csub_model_output;

/** Whether the path study measures the tube's cross-section ovalization. */
typedef enum csub_model_ovalization {
  CSUB_OVALIZATION_AUTO = 0, /**< on generated tube meshes (mesh.kind tube), else none */
  CSUB_OVALIZATION_OFF       /**< never (the path.csv columns are NaN) */
} csub_model_ovalization;

/** Output settings. */
typedef struct csub_model_outputs {
  char directory[CSUB_MODEL_PATH_MAX]; /**< default "results/<model name>" */
  /** Folder of the reduced-basis cache (csub_study_reduce): default
   *  "results/<model name>-reduce"; relative paths are taken from the working folder. */
  char basis_cache[CSUB_MODEL_PATH_MAX];
  csub_model_ovalization ovalization; /**< path.csv's ovalization columns (default auto) */
  csub_real history_interval; /**< sample interval of the history table [s], 0 = every step */
  csub_real vtu_interval;     /**< VTU snapshot interval [s], 0 = none */
  int n_quantities;
  csub_model_output *quantities;
} csub_model_outputs;

/** A loaded model (see the file comment for the ownership rules). */
typedef struct csub_model {
  char name[CSUB_MODEL_NAME_MAX]; /**< key `name`, default the file's stem */
  char *path;                     /**< the model file as given to csub_model_load */
  int n_parameters;
  csub_model_param *parameters;
  int n_materials;
  csub_model_material *materials;
  int n_substructures;
  csub_model_substructure *substructures;
  int n_nodes;
  csub_model_node *nodes;
  int n_joints;
  csub_model_joint *joints;
  int n_motions;
  csub_model_motion *motions;
  int n_point_masses;
  csub_model_point_mass *point_masses;
  int n_load_cases;
  csub_model_load_case *load_cases;
  int has_gravity;
  csub_real gravity[3];    /**< [m/s^2] */
  csub_real damping_alpha; /**< Rayleigh mass-proportional coefficient [1/s] (default 0) */
  csub_real damping_beta;  /**< Rayleigh stiffness-proportional coefficient [s] (default 0) */
  csub_model_solver solver;
  csub_model_outputs outputs;
  char hash[65]; /**< SHA-256 of the resolved content, see csub_model_hash */
  /* storage of file names referred to by the locations (private) */
  int n_files_;
  char **files_;
} csub_model;

/**
 * Load a model file.
 *
 * @param ctx         context; every refusal is recorded with
 *                    CSUB_ERROR(ctx, CSUB_EINPUT, "file:line:col: field.path: message")
 * @param path        the model file (YAML); includes and mesh/table files are
 *                    resolved relative to the file that names them
 * @param n_overrides number of entries in `overrides` (>= 0)
 * @param overrides   "name=value" strings (the CLI's --set), each overriding a
 *                    parameter of the `parameters:` block before evaluation;
 *                    value is read like a YAML scalar (a number, a string, `$p`
 *                    or `${expr}`); may be NULL if n_overrides == 0
 * @param out         receives the new model
 * @return CSUB_OK; CSUB_EINVAL for NULL arguments; CSUB_EINPUT for any
 *         problem in the files or overrides; CSUB_ENOMEM. On failure *out is
 *         set to NULL and nothing else is left allocated.
 */
CSUB_API int csub_model_load(csub_context *ctx, const char *path, int n_overrides,
                             const char *const *overrides, csub_model **out);

/** Free a model and set *model to NULL; accepts NULL and *model == NULL. */
CSUB_API void csub_model_free(csub_model **model);

/**
 * Final value of a parameter (after overrides and evaluation).
 * @param out receives a pointer into the model (valid until csub_model_free)
 * @return CSUB_OK, CSUB_ENOTFOUND if there is no such parameter (*out = NULL),
 *         CSUB_EINVAL for NULL arguments.
 */
CSUB_API int csub_model_parameter(const csub_model *model, const char *name,
                                  const csub_model_param **out);

/**
 * Hash of the resolved model: SHA-256 over a canonical form of the model tree
 * after includes, overrides and parameter substitution (map keys sorted,
 * numbers printed round-trip exact, so comments, formatting and key order do
 * not matter) followed by the bytes of every mesh and table file it reads.
 * Used to tell whether a cached reduced basis is stale.
 * @param out receives 64 lower-case hex digits and a terminating NUL.
 */
CSUB_API void csub_model_hash(const csub_model *model, char out[65]);

/**
 * Format a location as "file:line:col" into buf (always NUL-terminated when
 * size > 0). Returns the number of characters that would have been written
 * (as snprintf).
 */
CSUB_API int csub_model_location_format(const csub_model_location *loc, char *buf, size_t size);

/**
 * Report a semantic error found by a later stage against the model file, in
 * the parser's format "file:line:col: field: message". Records it with
 * CSUB_ERROR(ctx, status, ...) and returns `status`.
 * @param field dotted field path (e.g. "substructures.tube.boundary[0].set"), may be NULL
 */
CSUB_API int csub_model_report(csub_context *ctx, int status, const csub_model_location *loc,
                               const char *field, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/**
 * Evaluate a prescribed rotation law at time t [s]: angle psi [rad], rate
 * psi' [rad/s] and acceleration psi'' [rad/s^2] (any output may be NULL).
 * hub_eq25 integrates seed Eq. (25) exactly (psi(0) = psi'(0) = 0); spinup is
 * psi = (omega_s/t_s)[t^2/2 + (t_s/2pi)^2 (cos(2 pi t/t_s) - 1)] for
 * t <= t_s, then omega_s (t - t_s/2); a table interpolates linearly (angle
 * tables: rate from the slope, acceleration 0; acceleration tables are
 * integrated exactly piecewise; constant extrapolation of the value after the
 * last point, with psi(0) = psi'(0) = 0 at the first time).
 * @return CSUB_OK or CSUB_EINVAL (NULL motion).
 */
CSUB_API int csub_model_motion_eval(const csub_model_motion *motion, csub_real t, csub_real *psi,
                                    csub_real *rate, csub_real *accel);

#ifdef __cplusplus
}
#endif
#endif
