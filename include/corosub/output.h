/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file output.h
 * @brief Result files: CSV tables and summary.json, written so that a crash
 *        never leaves a file that looks complete.
 *
 * Tables are written to `<path>.partial` while rows are added and renamed to
 * `<path>` by csub_table_close(); a run that dies leaves only the `.partial`
 * file (with every row written so far, flushed at each row). JSON summaries
 * are built in memory and written atomically (temporary file + rename).
 */
#ifndef COROSUB_OUTPUT_H
#define COROSUB_OUTPUT_H

#include <stdio.h>

#include "corosub/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- CSV tables ---------------------------------------------------------- */

typedef struct csub_table csub_table;

/**
 * Open a table with a header row of n_columns names (units in the names, e.g.
 * "time_s"). Returns CSUB_OK, CSUB_EIO (file cannot be created; message names
 * the path) or CSUB_ENOMEM. On failure *out is NULL and nothing is left on disk.
 */
CSUB_API int csub_table_open(csub_context *ctx, const char *path, int n_columns,
                             const char *const *column_names, csub_table **out);
/** Write one row of n_columns reals (CSUB_REAL_FMT precision). */
CSUB_API int csub_table_row(csub_table *table, const csub_real *values);
/** Cell-by-cell rows for mixed text/number tables: put exactly n_columns cells, then end. */
CSUB_API int csub_table_put_real(csub_table *table, csub_real value);
CSUB_API int csub_table_put_int(csub_table *table, long long value);
CSUB_API int csub_table_put_text(csub_table *table, const char *text);
CSUB_API int csub_table_end_row(csub_table *table);
/** Number of data rows written so far. */
CSUB_API long csub_table_rows(const csub_table *table);
/**
 * Close the table: flush and rename `<path>.partial` to `<path>` (complete = 1),
 * or leave the `.partial` file as it is (complete = 0, after a failure).
 * Frees the table and sets *table to NULL; accepts NULL.
 */
CSUB_API int csub_table_close(csub_table **table, int complete);

/* ---- JSON summaries ------------------------------------------------------ */

typedef struct csub_json csub_json;

/** Create an empty JSON object builder. */
CSUB_API int csub_json_create(csub_json **out);
/** Free the builder; accepts NULL and clears the pointer. */
CSUB_API void csub_json_free(csub_json **json);
/** Add "key": value to the current object (keys are written as given, escaped). */
CSUB_API int csub_json_real(csub_json *json, const char *key, csub_real value);
CSUB_API int csub_json_int(csub_json *json, const char *key, long long value);
CSUB_API int csub_json_bool(csub_json *json, const char *key, int value);
CSUB_API int csub_json_string(csub_json *json, const char *key, const char *value);
/** Add "key": [v0, v1, ...] of n reals. Non-finite reals are written as null. */
CSUB_API int csub_json_real_array(csub_json *json, const char *key, int n, const csub_real *values);
/** Open a nested object under key (NULL key inside an array); close with csub_json_end_object. */
CSUB_API int csub_json_begin_object(csub_json *json, const char *key);
CSUB_API int csub_json_end_object(csub_json *json);
/** Open an array of objects under key; elements with csub_json_begin_object(json, NULL). */
CSUB_API int csub_json_begin_array(csub_json *json, const char *key);
CSUB_API int csub_json_end_array(csub_json *json);
/** Write the document atomically to path (temporary file + rename). */
CSUB_API int csub_json_write(csub_context *ctx, const csub_json *json, const char *path);
/** The document text so far (closing braces not yet added for open objects). */
CSUB_API const char *csub_json_text(const csub_json *json);

/* ---- files and folders ---------------------------------------------------- */

/* ---------------------------------------------------------------- CSV reading */

/** A CSV table read whole (the tables the studies write: a header line of names, then
 *  rows of cells separated by commas, no quoting). A row may have fewer cells than the
 *  header (the last row of a .partial file cut by a crash); empty lines are skipped. */
typedef struct csub_csv csub_csv;
/** Read path. CSUB_EIO when it cannot be opened or read (message names the file; a
 *  missing file is reported as CSUB_ENOTFOUND with its name), CSUB_ENOMEM. */
CSUB_API int csub_csv_read(csub_context *ctx, const char *path, csub_csv **out);
/** Free the table and set *t to NULL; accepts NULL. */
CSUB_API void csub_csv_free(csub_csv **t);
/** Columns of the header; data rows. */
CSUB_API int csub_csv_n_cols(const csub_csv *t);
CSUB_API long csub_csv_n_rows(const csub_csv *t);
/** Header name of column c (NULL out of range); index of the column named name (−1). */
CSUB_API const char *csub_csv_name(const csub_csv *t, int c);
CSUB_API int csub_csv_column(const csub_csv *t, const char *name);
/** Cells of row r (≤ n_cols; fewer for a cut row). */
CSUB_API int csub_csv_row_cells(const csub_csv *t, long r);
/** Text of cell (r, c) ("" past the row's cells). */
CSUB_API const char *csub_csv_text(const csub_csv *t, long r, int c);
/** 1 when cell (r, c) is a number (strtod takes the whole cell but trailing blanks; "nan"
 *  and "inf" are numbers), its value in *x; else 0 and *x = NaN. */
CSUB_API int csub_csv_number(const csub_csv *t, long r, int c, csub_real *x);

/** Create a directory and its parents (like mkdir -p). CSUB_EIO on failure. */
CSUB_API int csub_mkdir_p(csub_context *ctx, const char *path);
/** A file written under a temporary name in its folder ("<path>.<pid>.tmp": two
 *  processes writing the same output do not clobber each other's) and renamed onto path
 *  when complete, so a crash never leaves half a file: the one atomic writer (VTU, PVD,
 *  JSON, checkpoints). Write to f between open and commit. */
typedef struct csub_atomic_file {
  FILE *f;    /**< write here */
  char *path; /**< final name */
  char *tmp;  /**< the temporary name */
} csub_atomic_file;
/** Open the temporary file for writing. CSUB_EIO (message names the file), CSUB_ENOMEM. */
CSUB_API int csub_atomic_file_open(csub_context *ctx, const char *path, csub_atomic_file *af);
/** Close and rename onto path; on any write error remove the temporary (CSUB_EIO). */
CSUB_API int csub_atomic_file_commit(csub_context *ctx, csub_atomic_file *af);
/** Close and remove the temporary file, leaving path untouched. */
CSUB_API void csub_atomic_file_abort(csub_atomic_file *af);
/** Write a whole buffer to path atomically (temporary file in the same folder + rename). */
CSUB_API int csub_write_file_atomic(csub_context *ctx, const char *path, const char *data,
                                    size_t size);

#ifdef __cplusplus
}
#endif
#endif
