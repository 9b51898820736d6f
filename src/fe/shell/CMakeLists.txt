# SPDX-License-Identifier: GPL-3.0-or-later
# Mixed Hellinger–Reissner 4-node shell element (docs/shell.md).
csub_add_room(fe_shell
  SOURCES shell_frame.c shell_membrane.c shell_bending.c shell_drill.c shell_cubic.c
          shell_mass.c shell_output.c shell_mixed.c
  DEPENDS csub_core
  # the element-kind table the shell registers into
  USES fe/element.h)

if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_shell.c)
  add_executable(bench_shell ${PROJECT_SOURCE_DIR}/benchmarks/bench_shell.c)
  target_link_libraries(bench_shell PRIVATE csub_fe_shell)
endif()
