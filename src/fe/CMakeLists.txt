# SPDX-License-Identifier: GPL-3.0-or-later
# The fe room: dof manager, constraints, assembly, statics, modes, buckling (docs/fe.md).
csub_add_room(fe
  SOURCES model.c finalize.c assemble.c lu.c statics.c modes.c element_registry.c
          model_create.c classify.c follower.c
  DEPENDS csub_core csub_la csub_mesh csub_fe_shell csub_fe_beam
  # threaded element assembly
  USES core/worker.h)

if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_fe.c)
  add_executable(bench_fe ${PROJECT_SOURCE_DIR}/benchmarks/bench_fe.c)
  target_link_libraries(bench_fe PRIVATE csub_fe)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_factor.c)
  add_executable(bench_factor ${PROJECT_SOURCE_DIR}/benchmarks/bench_factor.c)
  target_link_libraries(bench_factor PRIVATE csub_fe)
endif()
