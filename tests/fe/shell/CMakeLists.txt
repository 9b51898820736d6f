# SPDX-License-Identifier: GPL-3.0-or-later
add_library(csub_test_shellutil STATIC shell_testutil.c)
target_link_libraries(csub_test_shellutil PUBLIC csub_fe_shell csub_testlib)
foreach(t test_shell_element test_shell_cubic test_shell_patch test_shell_beams test_shell_buckling)
  csub_add_test(${t} SOURCES ${t}.c LIBS csub_test_shellutil LABELS unit)
endforeach()
