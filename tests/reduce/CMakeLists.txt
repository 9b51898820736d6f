# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the reduce room: identities (unit) and external references (verify).
add_library(csub_reduce_testutil STATIC reduce_testutil.c)
target_link_libraries(csub_reduce_testutil PUBLIC csub_fe csub_mesh)
csub_add_test(test_reduce_identities SOURCES test_reduce_identities.c
              LIBS csub_reduce csub_reduce_testutil LABELS unit TIMEOUT 60)
csub_add_test(test_reduce_transform SOURCES test_reduce_transform.c
              LIBS csub_reduce csub_reduce_testutil LABELS unit TIMEOUT 60)
csub_add_test(test_reduce_modes SOURCES test_reduce_modes.c
              LIBS csub_reduce csub_reduce_testutil LABELS verify TIMEOUT 60)
csub_add_test(test_reduce_placement SOURCES test_reduce_placement.c
              LIBS csub_reduce csub_mesh LABELS verify TIMEOUT 60)
csub_add_test(test_reduce_softer SOURCES test_reduce_softer.c
              LIBS csub_reduce csub_path csub_reduce_testutil LABELS verify TIMEOUT 120)
add_test(NAME test_reduce_softer_model2 COMMAND test_reduce_softer model2)
set_tests_properties(test_reduce_softer_model2 PROPERTIES LABELS slow TIMEOUT 900)
add_test(NAME test_reduce_softer_heavy COMMAND test_reduce_softer heavy
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_reduce_softer_heavy PROPERTIES LABELS slow TIMEOUT 900)
csub_add_test(test_reduce_path SOURCES test_reduce_path.c
              LIBS csub_reduce csub_path csub_reduce_testutil LABELS slow TIMEOUT 600)
add_test(NAME test_reduce_path_heavy COMMAND test_reduce_path heavy
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_reduce_path_heavy PROPERTIES LABELS slow TIMEOUT 900)
if(TARGET csub_study)
  csub_add_test(test_reduce_key SOURCES test_reduce_key.c LIBS csub_study csub_io
                LABELS unit TIMEOUT 60)
  csub_add_test(test_reduce_key_placement SOURCES test_reduce_key_placement.c
                LIBS csub_study csub_io LABELS unit TIMEOUT 60)
endif()
# measure_mixed: limit loads and stability at rest of the reduced tube in every stress
# formulation from the cached bases; `softer`: the −P path P(v) against a full path.csv
# (a measurement tool for docs/reduction.md, no test)
if(TARGET csub_study)
  add_executable(measure_mixed measure_mixed.c)
  target_link_libraries(measure_mixed PRIVATE corosub csub_deps)
endif()
