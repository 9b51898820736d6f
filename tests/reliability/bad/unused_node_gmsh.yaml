# SPDX-License-Identifier: GPL-3.0-or-later
# The Gmsh mesh has one plate and a node used by no element
# (its degrees of freedom would have no stiffness).
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  plate:
    mesh: {generator: gmsh, file: unused_node.msh}
    material: alu
    thickness: 0.001
    boundary:
      - {type: clamp, set: clamped}
