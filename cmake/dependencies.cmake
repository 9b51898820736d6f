# SPDX-License-Identifier: GPL-3.0-or-later
# Third-party libraries, all from Debian's archive (see docs/dependencies.md).
find_package(SUNDIALS 6.4 REQUIRED CONFIG
             COMPONENTS ida kinsol sunlinsolklu sunmatrixsparse nvecserial)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib klu amd colamd btf suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
find_package(GSL 2.7 REQUIRED)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
# MUMPS: Debian ships no CMake config or .pc file for it (docs/la.md "The factorization
# object"). The header dmumps_c.h is the same for both builds (libmumps-headers-dev).
# CSUB_MPI=OFF (default): sequential libmumps-seq-dev, its MPI stubs in mpiseq_seq.
# CSUB_MPI=ON: parallel libmumps-dev on Open MPI, for `mpirun -n N corosub path` (the
# factorization distributed over the ranks, docs/la.md "MUMPS on MPI"). The two cannot be
# linked together: both define dmumps_c and the mpiseq stubs would shadow Open MPI.
option(CSUB_MPI "Link the parallel MUMPS (libmumps-dev) with Open MPI" OFF)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED) # not mumps_seq/: its mpi.h stub would hide Open MPI's
if(CSUB_MPI)
  set(CSUB_MUMPS_LIBS dmumps mumps_common pord)
else()
  set(CSUB_MUMPS_LIBS dmumps_seq mumps_common_seq mpiseq_seq pord_seq)
endif()
foreach(lib ${CSUB_MUMPS_LIBS})
  find_library(MUMPS_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND MUMPS_LIBRARIES ${MUMPS_${lib}_LIBRARY})
endforeach()
find_package(Threads REQUIRED) # the worker of the two-substructure KLU (src/la/klu_dd.c)

# Optional: Open MPI for `mpirun -n N corosub sweep` (docs/sweep.md).
option(CSUB_WITH_MPI "Build MPI support for sweeps when MPI is found" ON)
if(CSUB_MPI AND NOT CSUB_WITH_MPI)
  message(FATAL_ERROR "CSUB_MPI=ON (parallel MUMPS) needs CSUB_WITH_MPI=ON")
endif()
if(CSUB_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
elseif(CSUB_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()

# One interface target that carries every dependency; rooms link it PRIVATE.
add_library(csub_deps INTERFACE)
target_include_directories(csub_deps INTERFACE ${KLU_INCLUDE_DIR} ${MUMPS_INCLUDE_DIR})
target_link_libraries(csub_deps INTERFACE
  SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::nvecserial
  SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu
  ${SUITESPARSE_LIBRARIES} PkgConfig::ARPACK PkgConfig::LAPACKE
  LAPACK::LAPACK BLAS::BLAS GSL::gsl PkgConfig::FYAML Threads::Threads m)
if(CSUB_WITH_MPI AND MPI_C_FOUND)
  target_link_libraries(csub_deps INTERFACE MPI::MPI_C)
  target_compile_definitions(csub_deps INTERFACE CSUB_HAVE_MPI)
endif()
if(CSUB_MPI)
  target_compile_definitions(csub_deps INTERFACE CSUB_HAVE_MPI_MUMPS)
endif()
# After Open MPI: mpiseq_seq also defines MPI_Init, MPI_Comm_rank, MPI_Finalize and
# MPI_Wtime (C stubs for sequential MUMPS); the first library in the link order wins, and
# the sweep's MPI calls must reach Open MPI (MUMPS calls only mpiseq's Fortran stubs).
target_link_libraries(csub_deps INTERFACE ${MUMPS_LIBRARIES})

# csub_private_includes(<target> <room folder> [private headers of other rooms])
# The include path of one room's sources: the public headers (include/) and a folder in the
# build tree that holds a link to the room's own folder and links to exactly the private
# headers of other rooms it declares, so "dyn/dyn_impl.h" works inside dyn and fails to
# compile anywhere else unless the using room names it (docs/design.md "Rooms").
function(csub_private_includes target folder)
  set(priv ${PROJECT_BINARY_DIR}/private/${target})
  get_filename_component(parent ${priv}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${folder} ${priv}/${folder} SYMBOLIC)
  foreach(hdr IN LISTS ARGN)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${hdr})
      message(FATAL_ERROR "${target}: declared private header src/${hdr} does not exist")
    endif()
    get_filename_component(hdir ${priv}/${hdr} DIRECTORY)
    file(MAKE_DIRECTORY ${hdir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${hdr} ${priv}/${hdr} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PRIVATE
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include ${priv})
endfunction()

# csub_add_room(<room> SOURCES ... [DEPENDS other rooms] [USES private headers of other
# rooms, as paths under src/])
function(csub_add_room room)
  cmake_parse_arguments(R "" "" "SOURCES;DEPENDS;USES" ${ARGN})
  add_library(csub_${room}_obj OBJECT ${R_SOURCES})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  csub_private_includes(csub_${room}_obj ${folder} ${R_USES})
  target_compile_definitions(csub_${room}_obj PRIVATE CSUB_BUILDING_LIBRARY)
  target_link_libraries(csub_${room}_obj PUBLIC csub_deps)
  add_library(csub_${room} STATIC $<TARGET_OBJECTS:csub_${room}_obj>)
  # White-box tests and benchmarks link the archive and see every room's private headers.
  target_include_directories(csub_${room} PUBLIC
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(csub_${room} PUBLIC ${R_DEPENDS} csub_deps)
  set_property(GLOBAL APPEND PROPERTY CSUB_ROOM_NAMES ${room})
endfunction()

# csub_add_test(<name> SOURCES ... LIBS ... LABELS ... [ARGS ...])
function(csub_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} csub_testlib)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Timeouts only catch hangs; a loaded machine (CI on 2 cores) must not fail
  # a correct test, so no test gets less than 300 s.
  if(NOT T_TIMEOUT OR T_TIMEOUT LESS 300)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()
