# SPDX-License-Identifier: GPL-3.0-or-later
# A clamped Gmsh plate with a load on a node set the mesh does not have (its physical
# groups are corner, clamped, "loaded edge", plate): only the mesh stage can tell, and
# check and every study must refuse it before writing anything (tests/cli/test_cli.sh).
materials:
  steel: {young: 210e9, poisson: 0.3, density: 7850}
substructures:
  plate:
    mesh: {generator: gmsh, file: ../../mesh/data/plate2x2.msh}
    element: shell_mixed
    material: steel
    thickness: 0.01
    boundary:
      - {set: clamped, type: clamp}
loads:
  path:
    items:
      - {type: set_force, substructure: plate, set: loaded_edge, force: [0, 0, 1]}
solver:
  path: {load_case: path}
