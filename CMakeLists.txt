# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(corosub VERSION 0.2.0 LANGUAGES C
        DESCRIPTION "Corotational substructure dynamics of thin-walled elastic structures")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CSUB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSUB_WERROR "Treat warnings as errors" OFF)
option(CSUB_BUILD_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CSUB_WERROR)
  add_compile_options(-Werror)
endif()
if(CSUB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
include(cmake/dependencies.cmake)

configure_file(include/corosub/version.h.in ${PROJECT_BINARY_DIR}/include/corosub/version.h @ONLY)

# Each room (folder of src/) is an object library; csub_<room> is a static
# archive of it for the room's own tests, and `corosub` joins all rooms.
set(CSUB_ROOM_DIRS core output la mesh io fe/shell fe/beam fe path reduce dyn study)
foreach(dir IN LISTS CSUB_ROOM_DIRS)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${dir}/CMakeLists.txt)
    add_subdirectory(src/${dir})
  endif()
endforeach()

get_property(_csub_rooms GLOBAL PROPERTY CSUB_ROOM_NAMES)
set(_csub_objects)
foreach(room IN LISTS _csub_rooms)
  list(APPEND _csub_objects $<TARGET_OBJECTS:csub_${room}_obj>)
endforeach()
add_library(corosub SHARED ${_csub_objects})
add_library(corosub::corosub ALIAS corosub)
target_include_directories(corosub PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(corosub PRIVATE csub_deps)
# SOVERSION: the major version; while it is 0 every minor release may change the ABI
# (semantic versioning's 0.y), so it is "0.y" then: libcorosub.so.0.2
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(CSUB_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(CSUB_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(corosub PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${CSUB_SOVERSION})

add_subdirectory(src/cli)

if(CSUB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
