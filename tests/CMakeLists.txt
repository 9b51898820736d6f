# SPDX-License-Identifier: GPL-3.0-or-later
# Labels: unit (fast, per module), verify (against external references), slow.
add_library(csub_testlib STATIC testlib.c)
target_include_directories(csub_testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csub_testlib PUBLIC m)

foreach(dir core output la mesh io fe path pathstudy reduce dyn cli study stiffness sweep reliability fuzz python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
