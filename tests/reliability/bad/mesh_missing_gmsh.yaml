# SPDX-License-Identifier: GPL-3.0-or-later
# The Gmsh mesh file named by the model does not exist (checked through the
# program; tests/io/bad/missing_mesh_file.yaml checks the parser alone).
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  plate:
    mesh: {generator: gmsh, file: no-such-mesh.msh}
    material: alu
    thickness: 0.001
