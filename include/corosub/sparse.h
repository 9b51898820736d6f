/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file sparse.h
 * @brief Sparse matrices in compressed sparse column (CSC) form with a fixed
 *        pattern, assembled from element blocks; KLU factorization; inertia.
 *
 * Workflow: collect the coupling pattern once (csub_sparse_pattern_*), finalize
 * it into a csub_sparse whose values are then zeroed and re-assembled as often
 * as needed (csub_sparse_zero + csub_sparse_add_block*), without allocation.
 *
 * Layout (csub_sparse): exactly SUNDIALS' SUNSparseMatrix CSC_MAT layout with
 * 64-bit sunindextype: `colptr[ncols+1]`, `rowind[nnz]`, `values[nnz]`; the
 * entries of column j are positions colptr[j] .. colptr[j+1]-1, with row
 * indices strictly ascending (no duplicates). A Jacobian can therefore be
 * copied straight into SM_INDEXPTRS_S / SM_INDEXVALS_S / SM_DATA_S of a
 * SUNSparseMatrix with the same nnz (memcpy), and handed to KLU unchanged.
 *
 * Index convention of blocks: global indices are 0-based; a NEGATIVE index
 * means "eliminated dof": its row and column of the block are skipped.
 * Dense blocks are column-major (entry (i,j) of an n×n block at dense[i + n*j]).
 *
 * Lookup choice for re-assembly: csub_sparse_add_block() finds each entry by a
 * binary search within the column (a few comparisons for the ~50 entries per
 * column of shell meshes) and needs no memory per element. For the hot loop
 * of a Jacobian assembled at every Newton iteration, csub_sparse_block_map()
 * precomputes the n² positions of a block once (8 bytes per entry, owned by
 * the caller) and csub_sparse_add_block_mapped() then does no search at all;
 * bench_la measures both.
 *
 * Thread safety: distinct objects may be used from distinct threads.
 */
#ifndef COROSUB_SPARSE_H
#define COROSUB_SPARSE_H

#include "corosub/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * A CSC matrix. Fields are read-only for users except `values`, which may be
 * written freely (the pattern must not be changed). Create with
 * csub_sparse_pattern_finalize(), csub_sparse_create_csc(),
 * csub_sparse_create_like() or csub_sparse_create_sum(); free with csub_sparse_free().
 */
typedef struct csub_sparse {
  csub_index nrows;   /**< number of rows */
  csub_index ncols;   /**< number of columns */
  csub_index nnz;     /**< number of stored entries (= colptr[ncols]) */
  csub_index *colptr; /**< [ncols+1] start of each column in rowind/values */
  csub_index *rowind; /**< [nnz] row of each entry, ascending within a column */
  csub_real *values;  /**< [nnz] values */
} csub_sparse;

/** Opaque pattern builder. */
typedef struct csub_sparse_pattern csub_sparse_pattern;

/* ------------------------------------------------------------------ pattern */

/**
 * Create an empty pattern for an nrows × ncols matrix.
 * @param ctx   context for error messages (may be NULL); must outlive the pattern
 * @param out   receives the pattern (NULL on failure)
 * @return CSUB_OK, CSUB_EINVAL (negative sizes, out == NULL), CSUB_ENOMEM
 */
CSUB_API int csub_sparse_pattern_create(csub_context *ctx, csub_index nrows, csub_index ncols,
                                        csub_sparse_pattern **out);

/** Free a pattern and set *p to NULL; accepts NULL and *p == NULL. */
CSUB_API void csub_sparse_pattern_free(csub_sparse_pattern **p);

/**
 * Add the dense n×n block coupling the global indices dofs[0..n-1] with each
 * other (rows and columns both `dofs`; the pattern must be square enough for
 * every index to be a valid row and column). Negative indices are skipped;
 * repeated indices are allowed (merged at finalization).
 * @return CSUB_OK; CSUB_EINPUT if an index is ≥ nrows or ≥ ncols (nothing added);
 *         CSUB_EINVAL (n < 0 or dofs == NULL with n > 0); CSUB_ENOMEM (pattern unchanged)
 */
CSUB_API int csub_sparse_pattern_add_block(csub_sparse_pattern *p, int n, const csub_index *dofs);

/**
 * Add a rectangular block: entries (rows[i], cols[j]) for all i < nr, j < nc
 * (e.g. a constraint coupling). Negative indices are skipped.
 * @return as csub_sparse_pattern_add_block
 */
CSUB_API int csub_sparse_pattern_add_block_rect(csub_sparse_pattern *p, int nr,
                                                const csub_index *rows, int nc,
                                                const csub_index *cols);

/** Add one entry (row, col); skipped if either is negative. Returns as add_block. */
CSUB_API int csub_sparse_pattern_add_entry(csub_sparse_pattern *p, csub_index row, csub_index col);

/** Make the finalized pattern contain the whole main diagonal (i, i), i < min(nrows, ncols). */
CSUB_API void csub_sparse_pattern_add_diagonal(csub_sparse_pattern *p);

/**
 * Build the CSC matrix of the pattern (duplicates merged, rows sorted), with
 * all values 0. The pattern stays valid (more blocks may be added and it may be
 * finalized again). Cost O(nnz log(nnz per column)) time, O(nnz + ncols) memory.
 * @param out receives the new matrix (NULL on failure)
 * @return CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_sparse_pattern_finalize(const csub_sparse_pattern *p, csub_sparse **out);

/* ------------------------------------------------------------------ matrix */

/**
 * Create a matrix from CSC arrays (copied). Rows must be strictly ascending
 * within each column. values may be NULL (zeros).
 * @return CSUB_OK, CSUB_EINPUT (invalid arrays, with a message), CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_sparse_create_csc(csub_context *ctx, csub_index nrows, csub_index ncols,
                                    const csub_index *colptr, const csub_index *rowind,
                                    const csub_real *values, csub_sparse **out);

/**
 * New matrix holding only A's nonzero entries (pattern and values copied): for the
 * products of a matrix whose assembly pattern is much wider than its values (e.g. the
 * mass or linear stiffness of a mixed model in the pattern of its tangent).
 * @return CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_sparse_create_nonzeros(csub_context *ctx, const csub_sparse *A,
                                         csub_sparse **out);

/** New matrix with A's pattern (copied) and zero values. Returns CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM. */
CSUB_API int csub_sparse_create_like(csub_context *ctx, const csub_sparse *A, csub_sparse **out);

/**
 * New matrix C = a A + b B whose pattern is the union of A's and B's
 * (same dimensions required). Set-up cost (allocates); use csub_sparse_lincomb
 * to refill it later.
 * @return CSUB_OK, CSUB_EINPUT (dimensions differ), CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_sparse_create_sum(csub_context *ctx, csub_real a, const csub_sparse *A,
                                    csub_real b, const csub_sparse *B, csub_sparse **out);

/**
 * New matrix holding the rows and columns i with keep[i] != 0 (square A only),
 * renumbered in order. Used to remove fixed dofs.
 * @return CSUB_OK, CSUB_EINPUT (A not square), CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_sparse_submatrix(csub_context *ctx, const csub_sparse *A, const csub_index *keep,
                                   csub_sparse **out);

/** Free a matrix and set *A to NULL; accepts NULL and *A == NULL. */
CSUB_API void csub_sparse_free(csub_sparse **A);

/** Set all stored values to 0 (pattern kept). */
CSUB_API void csub_sparse_zero(csub_sparse *A);

/** 1 if A and B have identical dimensions and patterns, else 0. O(nnz). */
CSUB_API int csub_sparse_same_pattern(const csub_sparse *A, const csub_sparse *B);

/** Position of entry (row, col) in rowind/values, or -1 if not in the pattern (binary search). */
CSUB_API csub_index csub_sparse_find(const csub_sparse *A, csub_index row, csub_index col);

/** Value of entry (row, col); 0 if outside the pattern or out of range. */
CSUB_API csub_real csub_sparse_get(const csub_sparse *A, csub_index row, csub_index col);

/**
 * A(dofs[i], dofs[j]) += scale * dense[i + n*j] for all i, j with both
 * indices ≥ 0. No allocation.
 * @return CSUB_OK; CSUB_ENOTFOUND if some entry is not in the pattern (that
 *         entry is dropped, all others are added); CSUB_EINPUT if an index is
 *         out of range (that entry is dropped).
 */
CSUB_API int csub_sparse_add_block(csub_sparse *A, int n, const csub_index *dofs,
                                   const csub_real *dense_colmajor, csub_real scale);

/**
 * A(rows[i], cols[j]) += scale * dense[i + nr*j] (nr × nc column-major block).
 * @return as csub_sparse_add_block
 */
CSUB_API int csub_sparse_add_block_rect(csub_sparse *A, int nr, const csub_index *rows, int nc,
                                        const csub_index *cols, const csub_real *dense_colmajor,
                                        csub_real scale);

/**
 * Precompute the value positions of an n×n block: map[i + n*j] = position of
 * (dofs[i], dofs[j]) or -1 if an index is negative. map has n*n entries
 * (caller-owned, typically allocated at set-up per element).
 * @return CSUB_OK; CSUB_ENOTFOUND if some entry is not in the pattern (its map is -1)
 */
CSUB_API int csub_sparse_block_map(const csub_sparse *A, int n, const csub_index *dofs,
                                   csub_index *map);

/** values[map[k]] += scale * dense[k] for k < n*n with map[k] ≥ 0. No search, no allocation. */
CSUB_API void csub_sparse_add_block_mapped(csub_sparse *A, int n, const csub_index *map,
                                           const csub_real *dense_colmajor, csub_real scale);

/** y = A x (x has ncols entries, y nrows; x and y must not overlap). */
CSUB_API void csub_sparse_matvec(const csub_sparse *A, const csub_real *x, csub_real *y);

/** y1 = A x1 and y2 = A x2 in one pass over A (the same values as two csub_sparse_matvec
 *  calls, with A read once; no vector may overlap another). */
CSUB_API void csub_sparse_matvec2(const csub_sparse *A, const csub_real *x1, const csub_real *x2,
                                  csub_real *y1, csub_real *y2);

/** y += alpha A x (x and y must not overlap). */
CSUB_API void csub_sparse_matvec_add(const csub_sparse *A, csub_real alpha, const csub_real *x,
                                     csub_real *y);

/**
 * C = a A + b B for three matrices of the same pattern (C may be A or B).
 * @return CSUB_OK; CSUB_EINPUT if the patterns differ (C unchanged)
 */
CSUB_API int csub_sparse_lincomb(csub_sparse *C, csub_real a, const csub_sparse *A, csub_real b,
                                 const csub_sparse *B);

/**
 * C = a A + b B where C's pattern contains both A's and B's (as made by
 * csub_sparse_create_sum); entries of C outside A ∪ B become 0. No allocation.
 * @return CSUB_OK; CSUB_EINPUT if an entry of A or B is missing in C
 *         (C is then partially overwritten)
 */
CSUB_API int csub_sparse_lincomb_into(csub_sparse *C, csub_real a, const csub_sparse *A,
                                      csub_real b, const csub_sparse *B);

/** Write A densely, column-major with leading dimension ld ≥ nrows (zeros outside the pattern). */
CSUB_API void csub_sparse_to_dense(const csub_sparse *A, csub_real *dense, csub_index ld);

/**
 * Inertia of a symmetric matrix (Sylvester's law) by a dense Bunch–Kaufman
 * LDLᵀ factorization (LAPACK dsytrf): counts of negative, zero and positive
 * eigenvalues. For checks on small problems: O(n²) memory, O(n³) time (n up
 * to a few thousand). An eigenvalue of a 1×1 or 2×2 pivot block D_k is
 * counted as zero when its magnitude is ≤ n · 1e-15 · max|A_ij|. Symmetry is
 * checked first (|A_ij − A_ji| ≤ 1e-12 · max|A_ij|), then the lower triangle is used.
 * @param n_neg, n_zero, n_pos  outputs (any may be NULL)
 * @return CSUB_OK; CSUB_EINPUT (A not square or not symmetric); CSUB_ENOMEM;
 *         CSUB_ESOLVER (LAPACK failure). Outputs untouched on failure.
 */
CSUB_API int csub_sparse_inertia_dense(csub_context *ctx, const csub_sparse *A, csub_index *n_neg,
                                       csub_index *n_zero, csub_index *n_pos);

/* ------------------------------------------------------------------ KLU */

/** Opaque KLU factorization (symbolic analysis kept across numeric factorizations). */
typedef struct csub_klu csub_klu;

/** Counters of a csub_klu (for tests and logs). */
typedef struct csub_klu_stats {
  long n_analyze;           /**< symbolic analyses (klu_l_analyze) */
  long n_factor;            /**< fresh numeric factorizations (klu_l_factor) */
  long n_refactor;          /**< refactorizations with the old pivots (klu_l_refactor) */
  long n_refactor_fallback; /**< refactorizations replaced by a fresh factor (tiny pivot) */
  long n_solve;             /**< calls of csub_klu_solve / csub_klu_solve_transpose */
} csub_klu_stats;

/**
 * Symbolic analysis (ordering COLAMD + BTF) of the square matrix A's pattern,
 * done once. The values of A are not used here.
 * @param ctx  context for errors (may be NULL); must outlive the object
 * @param out  receives the object (NULL on failure)
 * @return CSUB_OK, CSUB_EINPUT (A not square or invalid), CSUB_ENOMEM, CSUB_ESOLVER
 */
CSUB_API int csub_klu_create(csub_context *ctx, const csub_sparse *A, csub_klu **out);

/** Fill-reducing orderings of csub_klu_create_ordered. */
typedef enum csub_klu_ordering {
  CSUB_KLU_ORDERING_AMD = 0,    /**< AMD on A + Aᵀ: for structurally symmetric matrices */
  CSUB_KLU_ORDERING_COLAMD = 1, /**< COLAMD on A: for unsymmetric patterns (the default) */
  CSUB_KLU_ORDERING_GIVEN = 2   /**< A's own order, no BTF: the caller has ordered A (the
                                     bordered blocks of csub_klu_dd, whose last rows and
                                     columns must stay last) */
} csub_klu_ordering;

/**
 * As csub_klu_create with a chosen ordering. On the condensed dynamic matrix of the
 * 20×40 half tube (4 683 unknowns) AMD gives 0.90 M entries in L+U and 0.11 Gflop per
 * factorization, COLAMD 2.34 M and 0.62 Gflop (docs/la.md).
 */
CSUB_API int csub_klu_create_ordered(csub_context *ctx, const csub_sparse *A,
                                     csub_klu_ordering ordering, csub_klu **out);

/** Free and set *k to NULL; accepts NULL. */
CSUB_API void csub_klu_free(csub_klu **k);

/**
 * Numeric LU factorization of A (same pattern as at creation). The first call
 * does a fresh factorization with partial pivoting (klu_l_factor); later calls
 * reuse the pivot sequence (klu_l_refactor) and fall back to a fresh
 * factorization when the refactorization hits a zero pivot or its reciprocal
 * pivot growth estimate (klu_l_rcond) drops below 1e-12 × that of the last
 * fresh factorization (the old pivots no longer suit the values).
 * @return CSUB_OK; CSUB_ESINGULAR (message names the first singular column,
 *         0-based, in A's numbering; the object holds no factorization then);
 *         CSUB_EINPUT (pattern differs); CSUB_ENOMEM; CSUB_ESOLVER
 */
CSUB_API int csub_klu_factor(csub_klu *k, const csub_sparse *A);

/**
 * Solve A X = B in place: b is n × nrhs column-major (leading dimension n).
 * @return CSUB_OK; CSUB_EINVAL (no factorization, nrhs < 1); CSUB_ESOLVER
 */
CSUB_API int csub_klu_solve(csub_klu *k, csub_real *b, int nrhs);

/** Solve Aᵀ X = B in place (as csub_klu_solve). */
CSUB_API int csub_klu_solve_transpose(csub_klu *k, csub_real *b, int nrhs);

/**
 * Sign and log|det| of the factored A: det A = sign · exp(log_abs_det), from
 * sign(row permutation Pnum) · sign(column permutation Q) · ∏ sign(U_ii)
 * (the row scaling is positive) and Σ log|U_ii| + Σ log R_ii.
 * The sign gives the PARITY of the number of negative eigenvalues of a
 * symmetric A, not their count (use csub_sparse_inertia_dense for that).
 * @param sign  receives -1 or +1 (0 never: a singular matrix is not factored)
 * @param log_abs_det  receives ln|det A| (may be NULL)
 * @return CSUB_OK; CSUB_EINVAL (no factorization)
 */
CSUB_API int csub_klu_det_sign(const csub_klu *k, int *sign, double *log_abs_det);

/**
 * Cheap reciprocal condition estimate min|U_ii| / max|U_ii| (klu_l_rcond).
 * @return CSUB_OK; CSUB_EINVAL (no factorization)
 */
CSUB_API int csub_klu_rcond(csub_klu *k, double *rcond);

/** Counters since creation. */
CSUB_API void csub_klu_get_stats(const csub_klu *k, csub_klu_stats *stats);

/**
 * Schur complement T = A_tt − A_tl A_ll⁻¹ A_lt of the factored A on its last m rows and
 * columns (t), read off the trailing blocks of the LU factors: T = R_t P_tᵀ L_tt U_tt,
 * with KLU's row scaling R and pivot rows P. Needs CSUB_KLU_ORDERING_GIVEN (no column
 * permutation) and a factorization whose pivot rows for the last m columns are the last
 * m rows of A (partial pivoting did not cross the border).
 * @param T     m × m, column-major, receives the complement
 * @param work  m scratch values
 * @return CSUB_OK; CSUB_EINVAL (no factorization, not GIVEN, m out of range);
 *         CSUB_ESOLVER (the pivots crossed the border: T is not available; ask
 *         csub_klu_border_crossed first)
 */
CSUB_API int csub_klu_trailing_schur(const csub_klu *k, csub_index m, csub_real *T,
                                     csub_real *work);

/** 1 if partial pivoting of the factored A took a pivot row for one of the last m columns
 *  from before the border (csub_klu_trailing_schur is then not available), 0 if not, −1
 *  (no factorization, not GIVEN, m out of range). */
CSUB_API int csub_klu_border_crossed(const csub_klu *k, csub_index m);

/* ------------------------------------------------- KLU on two substructures */

/**
 * Opaque two-substructure KLU: A's unknowns split by a vertex separator Γ (one
 * breadth-first level of A's pattern, thinned) into two parts with no entry between
 * them; each part is factored by KLU bordered by Γ, the two on two threads, and Γ's
 * dense Schur complement by LAPACK (docs/la.md "Two-substructure KLU"). For the large
 * structurally symmetric iteration matrices of full shell models on 2 cores.
 */
typedef struct csub_klu_dd csub_klu_dd;

/**
 * Find the separator, order each part by AMD and analyze both bordered blocks (once).
 * A must be structurally symmetric (checked: no entry may join the two parts).
 * @param threads   2: the second part on a worker thread; 1: both in turn (same results)
 * @param min_size  below this n no split is tried
 * @param out       receives the object, or NULL (with CSUB_OK) when A has no useful
 *                  split: n < min_size, a separator above n/8 or a part below n/4
 * @return CSUB_OK, CSUB_EINPUT (not square), CSUB_EINVAL, CSUB_ENOMEM, CSUB_ESOLVER
 */
CSUB_API int csub_klu_dd_create(csub_context *ctx, const csub_sparse *A, int threads,
                                csub_index min_size, csub_klu_dd **out);

/** Free and set *dd to NULL (joins the worker thread); accepts NULL. */
CSUB_API void csub_klu_dd_free(csub_klu_dd **dd);

/** Number of separator unknowns (0 for NULL). */
CSUB_API csub_index csub_klu_dd_separator_size(const csub_klu_dd *dd);

/**
 * Factor A (the pattern given at creation): both bordered blocks (csub_klu_factor:
 * refactorization with the old pivots where possible), their trailing Schur
 * complements and the LU of Γ's complement. No allocation.
 * @param crossed out: 1 when a block's pivots crossed its border — nothing usable was
 *        factored, the split does not suit this matrix: free dd and use a plain csub_klu
 *        (CSUB_OK is returned then); 0 when the factors are ready
 * @return CSUB_OK; CSUB_ESINGULAR; CSUB_EINPUT (pattern differs); CSUB_EINVAL
 */
CSUB_API int csub_klu_dd_factor(csub_klu_dd *dd, const csub_sparse *A, int *crossed);

/**
 * Solve A x = b in place (one right-hand side): a forward and a backward sweep through
 * each block, the two blocks in parallel. No allocation.
 * @return CSUB_OK; CSUB_EINVAL; CSUB_ESOLVER
 */
CSUB_API int csub_klu_dd_solve(csub_klu_dd *dd, csub_real *b);

/** Counters of the first block's KLU (the blocks are factored and solved together). */
CSUB_API void csub_klu_dd_get_stats(const csub_klu_dd *dd, csub_klu_stats *stats);

/**
 * Sign and ln|det A| of the factored A: det A_11 · det A_22 · det S_Γ (each block's
 * leading pivots stay in its rows, so its factor holds det A_ii; S_Γ from LAPACK's LU).
 * @return CSUB_OK; CSUB_EINVAL (NULL, or the last factorization failed)
 */
CSUB_API int csub_klu_dd_det_sign(const csub_klu_dd *dd, int *sign, double *log_abs_det);

/* ------------------------------------------------- KLU on a Schur complement */

/**
 * Opaque solver for A x = b that condenses small LOCAL blocks before KLU: the
 * local unknowns L (e.g. the stress parameters of mixed elements, each block
 * coupled only to its element's other unknowns) are eliminated block by block,
 * S = A_KK − A_KL A_LL⁻¹ A_LK is factored by csub_klu (one symbolic analysis),
 * and the local unknowns are recovered after the solve. The blocks are the
 * connected components of A_LL's pattern; A_LL must be nonsingular.
 */
typedef struct csub_klu_schur csub_klu_schur;

/**
 * Size of the largest local block (connected component of A_LL's pattern) and
 * their number, without building anything (to decide whether condensing pays).
 * @param local  [n] 1 = local unknown
 * @return CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM
 */
CSUB_API int csub_klu_schur_largest_block(const csub_sparse *A, const unsigned char *local,
                                          csub_index *largest, csub_index *n_blocks);

/**
 * Analyse A's pattern: groups, S's pattern (A_KK ∪ the U_g × V_g couplings of
 * every block), scatter maps, and KLU's symbolic analysis of S. Values unused.
 * @param local      [n] 1 = local unknown (at least one unknown must be kept)
 * @param max_block  largest allowed block (dense LU per block, O(m³))
 * @return CSUB_OK; CSUB_EINPUT (not square, all local, a block > max_block);
 *         CSUB_ENOMEM; CSUB_ESOLVER (KLU analysis)
 */
CSUB_API int csub_klu_schur_create(csub_context *ctx, const csub_sparse *A,
                                   const unsigned char *local, csub_index max_block,
                                   csub_klu_schur **out);

/** Free and set *s to NULL; accepts NULL. */
CSUB_API void csub_klu_schur_free(csub_klu_schur **s);

/** Number of kept unknowns (the order of S); 0 for NULL. */
CSUB_API csub_index csub_klu_schur_size(const csub_klu_schur *s);

/**
 * Factor: LU of every local block (LAPACK dgetrf), the Schur update of S, and
 * csub_klu_factor(S) (refactorization with the old pivots where possible).
 * @return CSUB_OK; CSUB_ESINGULAR (a local block or S singular; no factorization
 *         then); CSUB_EINPUT (pattern differs); CSUB_ENOMEM; CSUB_ESOLVER
 */
CSUB_API int csub_klu_schur_factor(csub_klu_schur *s, const csub_sparse *A);

/**
 * Solve A x = b in place (b has n entries, A's numbering).
 * @return CSUB_OK; CSUB_EINVAL (no factorization); CSUB_ESOLVER
 */
CSUB_API int csub_klu_schur_solve(csub_klu_schur *s, csub_real *b);

/**
 * Sign and ln|det A| of the factored A: det A = det A_LL · det S (block elimination).
 * @return CSUB_OK; CSUB_EINVAL (no factorization)
 */
CSUB_API int csub_klu_schur_det_sign(const csub_klu_schur *s, int *sign, double *log_abs_det);

/** Counters of the KLU factorization of S (csub_klu_get_stats). */
CSUB_API void csub_klu_schur_get_stats(const csub_klu_schur *s, csub_klu_stats *stats);

/**
 * Factor and solve S from now on as two KLU substructures (csub_klu_dd, threads and
 * min_size as csub_klu_dd_create) when S splits usefully; otherwise, and after a
 * factorization whose pivots crossed a border, one KLU as before (same results up to
 * round-off, det sign included). Call before the first factorization or between two.
 * @return CSUB_OK (also without a split); CSUB_EINVAL; CSUB_ENOMEM; CSUB_ESOLVER
 */
CSUB_API int csub_klu_schur_split(csub_klu_schur *s, int threads, csub_index min_size);

/** Separator size of the split S (0: one KLU). */
CSUB_API csub_index csub_klu_schur_separator_size(const csub_klu_schur *s);

#ifdef __cplusplus
}
#endif
#endif
