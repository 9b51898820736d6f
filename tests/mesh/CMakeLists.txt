# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_mesh_generate SOURCES test_mesh_generate.c LIBS csub_mesh LABELS unit verify)
csub_add_test(test_mesh_gmsh SOURCES test_mesh_gmsh.c LIBS csub_mesh LABELS unit)
csub_add_test(test_mesh_check SOURCES test_mesh_check.c LIBS csub_mesh LABELS unit)
csub_add_test(test_mesh_output SOURCES test_mesh_output.c LIBS csub_mesh LABELS unit)
# every VTU/PVD the verbs write, read back with VTK (python3-vtk9; skipped without it)
add_test(NAME test_vtu_readback COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_vtu_readback.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_vtu_readback PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 300 SKIP_RETURN_CODE 77)
csub_add_test(test_mesh_inp SOURCES test_mesh_inp.c LIBS csub_mesh LABELS unit)
# the same plate from .msh and from .inp: the same frequencies
add_test(NAME test_inp_frequencies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_inp_frequencies.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_inp_frequencies PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 120)
