# SPDX-License-Identifier: GPL-3.0-or-later
# The Gmsh mesh has two separate plates; only the first is clamped, the
# second floats unattached (a meshing mistake, e.g. a forgotten shared edge).
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  plate:
    mesh: {generator: gmsh, file: two_parts.msh}
    material: alu
    thickness: 0.001
    boundary:
      - {type: clamp, set: clamped}
