# SPDX-License-Identifier: GPL-3.0-or-later
# Sources of the la room: SO(3), sparse CSC assembly, KLU, the factorization object
# (csub_factor: KLU and MUMPS backends), ARPACK eigensolvers.
csub_add_room(la SOURCES so3.c sparse_pattern.c sparse_matrix.c klu_solver.c klu_schur.c klu_dd.c inertia.c
              factor.c factor_klu.c factor_mumps.c
              eigen_common.c eigen_arpack.c eigen_buckling.c
              DEPENDS csub_core
              # the worker threads of the two-substructure KLU
              USES core/worker.h)

# Benchmark (run by benchmarks/run; argument: elements per side, default 200).
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_la.c)
  add_executable(bench_la ${PROJECT_SOURCE_DIR}/benchmarks/bench_la.c)
  target_link_libraries(bench_la PRIVATE csub_la)
endif()
