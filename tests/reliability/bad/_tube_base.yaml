# SPDX-License-Identifier: GPL-3.0-or-later
# Small valid tube shared by the bad cases of this folder (they include it and
# add one mistake). Not itself a bad case: the catalogue checks it is accepted.
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
substructures:
  tube:
    mesh: {generator: tube, radius: 0.05, length: 1.0, n_circ: 4, n_axial: 4, symmetry: full}
    element: shell_mixed
    material: alu
    thickness: 0.001
    interfaces:
      root: {set: root, node: hub}
      tip: {set: tip, node: tip}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [1, 0, 0]}
