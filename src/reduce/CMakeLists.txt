# SPDX-License-Identifier: GPL-3.0-or-later
# Component mode synthesis with static equilibrium modes (seed Eqs. 20-23).
csub_add_room(reduce SOURCES reduced.c operators.c sub.c basis.c statics.c file.c project.c
              condense.c split.c pairs.c pathprob.c rmodes.c critical.c canon.c transform.c
              DEPENDS csub_core csub_la csub_fe csub_output csub_path)

if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_reduce.c)
  add_executable(bench_reduce ${PROJECT_SOURCE_DIR}/benchmarks/bench_reduce.c)
  target_link_libraries(bench_reduce PRIVATE corosub csub_deps)
endif()
# bench_reduce_tube: full / model 1 / model 2 limit loads and times (docs/reduction.md)
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_reduce_tube.c)
  add_executable(bench_reduce_tube ${PROJECT_SOURCE_DIR}/benchmarks/bench_reduce_tube.c)
  target_link_libraries(bench_reduce_tube PRIVATE corosub csub_deps)
endif()
