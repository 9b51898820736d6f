# SPDX-License-Identifier: GPL-3.0-or-later
foreach(sub shell beam assembly)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
