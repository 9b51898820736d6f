# SPDX-License-Identifier: GPL-3.0-or-later
# Stiffness studies (verify: published rotating-beam table, path limit point) and plots (unit).
csub_add_test(test_stiffness_rotating SOURCES test_stiffness_rotating.c LIBS csub_study
              LABELS verify TIMEOUT 300)
csub_add_test(test_stiffness_path SOURCES test_stiffness_path.c LIBS csub_study
              LABELS verify TIMEOUT 300)
if(TARGET corosub_cli)
  # Debian's python3 with python3-numpy recomputes the buckled shape's data
  find_program(CSUB_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(CSUB_PYTHON3 python3)
  add_test(NAME test_plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.sh
           $<TARGET_FILE:corosub_cli> ${CSUB_PYTHON3} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_plot PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 300)
endif()
