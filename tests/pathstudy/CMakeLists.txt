# SPDX-License-Identifier: GPL-3.0-or-later
# Verification of the path study: published nonlinear shell benchmarks and the tube.
if(TARGET csub_study)
  foreach(t strip roof tube branch reduced)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_pathstudy_${t}.c)
      csub_add_test(test_pathstudy_${t} SOURCES test_pathstudy_${t}.c LIBS csub_study csub_io
                    LABELS verify TIMEOUT 60)
    endif()
  endforeach()
  # heavier benchmarks (about a minute of CPU each, several on a loaded machine)
  foreach(t roofthin pullout)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_pathstudy_${t}.c)
      csub_add_test(test_pathstudy_${t} SOURCES test_pathstudy_${t}.c LIBS csub_study csub_io
                    LABELS slow TIMEOUT 900)
    endif()
  endforeach()
endif()

# bench_pathstudy (benchmarks/): tube path per mesh, run by hand (docs/path-study.md)
if(TARGET csub_study AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_pathstudy.c)
  add_executable(bench_pathstudy ${PROJECT_SOURCE_DIR}/benchmarks/bench_pathstudy.c)
  target_link_libraries(bench_pathstudy PRIVATE csub_study csub_io)
endif()

# mpirun -n 2 corosub path = the one-process path (a CSUB_MPI build; skipped in others).
# Label mpi only: .ci/run runs it in its MPI build (the default build would skip it).
add_test(NAME test_path_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_path_mpi.sh
         $<TARGET_FILE:corosub_cli> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_path_mpi PROPERTIES LABELS mpi TIMEOUT 300 SKIP_RETURN_CODE 77)
