# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_mesh_generate SOURCES test_mesh_generate.c LIBS csub_mesh LABELS unit verify)
csub_add_test(test_mesh_gmsh SOURCES test_mesh_gmsh.c LIBS csub_mesh LABELS unit)
csub_add_test(test_mesh_check SOURCES test_mesh_check.c LIBS csub_mesh LABELS unit)
csub_add_test(test_mesh_output SOURCES test_mesh_output.c LIBS csub_mesh LABELS unit)
