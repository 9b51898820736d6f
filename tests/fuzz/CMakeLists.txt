# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang only, -DCSUB_FUZZ=ON); scripts/fuzz builds and runs them.
# The whole tree must then be compiled with -fsanitize=fuzzer-no-link,address,undefined
# (scripts/fuzz passes it in CMAKE_C_FLAGS) so the libraries carry coverage counters.
option(CSUB_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(CSUB_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  foreach(target model expr gmsh)
    add_executable(fuzz_${target} fuzz_${target}.c)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_model PRIVATE csub_io csub_mesh csub_core)
  target_link_libraries(fuzz_expr PRIVATE csub_io)
  target_link_libraries(fuzz_gmsh PRIVATE csub_mesh csub_core)
endif()
