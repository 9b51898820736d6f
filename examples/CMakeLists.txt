# SPDX-License-Identifier: GPL-3.0-or-later
# The examples, built against an installed corosub:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(corosub_examples LANGUAGES C)
find_package(corosub 0.2 REQUIRED)
add_executable(modes_example modes_example.c)
target_link_libraries(modes_example PRIVATE corosub::corosub)
