/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: typed, checked access to the located tree, and the section readers. */
#ifndef CSUB_IO_READER_H
#define CSUB_IO_READER_H
#include "io/sha256.h"
#include "io/ytree.h"

typedef struct mreader {
  csub_context *ctx;
  csub_model *m;
  yfiles *files;    /* interned file names (owned by the caller until moved into m) */
  sha256_ctx *hash; /* external files read (meshes, tables) are added to the hash */
} mreader;

#define SCH_N(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* "path.key" into buf. */
const char *sch_field(char *buf, size_t size, const char *path, const char *key);
/* n must be a mapping whose keys are all in allowed[0..n) (else unknown key + did-you-mean). */
int sch_keys(mreader *r, const ynode *n, const char *path, const char *const *allowed, int count);
/* Require `n` to be a mapping (what = description for the message). */
int sch_is_map(mreader *r, const ynode *n, const char *path);
/* Optional/required sub-node of a map (no type check); *out NULL if absent. */
int sch_node(mreader *r, const ynode *map, const char *path, const char *key, int required,
             const char *expected, const ynode **out);
int sch_real(mreader *r, const ynode *map, const char *path, const char *key, int required,
             double def, double *out);
int sch_int(mreader *r, const ynode *map, const char *path, const char *key, int required, long def,
            long *out);
int sch_bool(mreader *r, const ynode *map, const char *path, const char *key, int def, int *out);
int sch_str(mreader *r, const ynode *map, const char *path, const char *key, int required,
            const char *def, char *out, size_t cap);
int sch_vec3(mreader *r, const ynode *map, const char *path, const char *key, int required,
             const double def[3], double out[3]);
/* Enumerated string: *out = index into names. */
int sch_enum(mreader *r, const ynode *map, const char *path, const char *key, int required, int def,
             const char *const *names, int count, int *out);
/* Read a list of numbers (at least min_n). *out malloc'ed. */
int sch_reals(mreader *r, const ynode *map, const char *path, const char *key, int min_n,
              double **out, int *n_out);
/* Fail at the value of key (or at the map if the key is absent) unless ok. */
int sch_require(mreader *r, const ynode *map, const char *path, const char *key, int ok,
                const char *fmt, ...) __attribute__((format(printf, 6, 7)));
/* Location of key's value, or the map's own key location if absent. */
csub_model_location sch_loc(const ynode *map, const char *key);
/* Resolve `rel` against the directory of the file `from` into out. */
int sch_resolve_path(const char *from, const char *rel, char *out, size_t cap);
/* Name of an entity (a key of a named map): checks the length. */
int sch_name(mreader *r, const yentry *e, const char *path, char *out);
/* Index of name among count entries of stride `stride` bytes starting with the name; -1 if none. */
int sch_find(const void *array, int count, size_t stride, const char *name);
/* Refer to a defined name: error "undefined <what> 'x' (did you mean...)" at key. */
int sch_ref(mreader *r, const ynode *map, const char *path, const char *key, const char *what,
            const void *array, int count, size_t stride, const char *name, int *index);
/* Normalize a 3-vector to unit length (error if zero). */
int sch_unit(mreader *r, const ynode *map, const char *path, const char *key, double v[3]);

/* A node-set name of substructure s must exist in its built-in generator's mesh. */
int read_check_set(mreader *r, const ynode *map, const char *path, const char *key,
                   const csub_model_substructure *s);

int read_materials(mreader *r, const ynode *root);
int read_nodes(mreader *r, const ynode *root);
int read_motions(mreader *r, const ynode *root);
int read_substructures(mreader *r, const ynode *root);
int read_joints(mreader *r, const ynode *root);
int read_point_masses(mreader *r, const ynode *root);
int read_loads(mreader *r, const ynode *root);
int read_reduction_refs(mreader *r, const ynode *root);
int read_environment(mreader *r, const ynode *root);
int read_solver(mreader *r, const ynode *root);
int read_outputs(mreader *r, const ynode *root);
/* Add a file's bytes to the hash. */
int read_hash_file(mreader *r, const char *path);
#endif
