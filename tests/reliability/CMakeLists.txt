# SPDX-License-Identifier: GPL-3.0-or-later
# Reliability: fuzz regressions, the bad-input catalogue through the program, determinism.
csub_add_test(test_regress SOURCES test_regress.c LIBS csub_io csub_mesh csub_core
              LABELS unit TIMEOUT 300)
add_test(NAME test_bad_catalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_catalogue.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_bad_catalogue PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 300)
add_test(NAME test_determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_determinism.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_determinism PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 300)
# Interruption (kill -9 / Ctrl-C, --resume) and solver-failure reporting through the program.
foreach(t test_kill_path test_kill_run test_kill_sweep test_determinism_studies test_failures)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
    add_test(NAME ${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:corosub_cli>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${t} PROPERTIES LABELS "verify;nomemcheck" TIMEOUT 300)
  endif()
endforeach()
# A path whose residual turns NaN: recoverable cuts, then a stop below ds_min (path room).
csub_add_test(test_path_nan SOURCES test_path_nan.c LIBS csub_path LABELS unit)
# The sweep journal on an analytic indicator: resume takes the recorded points (unit).
csub_add_test(test_sweep_resume SOURCES test_sweep_resume.c LIBS csub_study LABELS unit)
