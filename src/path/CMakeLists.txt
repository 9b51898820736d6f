# SPDX-License-Identifier: GPL-3.0-or-later
# The path room: arc-length continuation on KINSOL, stability, critical points (docs/path.md).
csub_add_room(path
  SOURCES path_create.c path_corrector.c path_tangent.c path_step.c path_locate.c
          path_checkpoint.c path_linear.c
  DEPENDS csub_core csub_la
  # KINSOL's linear solver on our KLU (a SUNLinearSolver built in la)
  USES la/sunls_custom.h)

if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_path.c AND TARGET csub_fe)
  add_executable(bench_path ${PROJECT_SOURCE_DIR}/benchmarks/bench_path.c)
  target_link_libraries(bench_path PRIVATE csub_path csub_fe)
endif()
