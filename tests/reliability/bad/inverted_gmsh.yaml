# SPDX-License-Identifier: GPL-3.0-or-later
# A plate read from a Gmsh file with one inverted quadrilateral.
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  plate:
    mesh: {generator: gmsh, file: inverted.msh}
    material: alu
    thickness: 0.001
    boundary:
      - {type: clamp, set: clamped}
