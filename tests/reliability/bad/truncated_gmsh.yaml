# SPDX-License-Identifier: GPL-3.0-or-later
# The model is fine, its Gmsh mesh file is cut in the middle of $Nodes.
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  plate:
    mesh: {generator: gmsh, file: truncated.msh}
    material: alu
    thickness: 0.001
    boundary:
      - {type: clamp, set: clamped}
