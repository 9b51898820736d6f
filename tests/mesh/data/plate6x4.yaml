# SPDX-License-Identifier: GPL-3.0-or-later
# A steel plate 0.6 m x 0.4 m x 10 mm clamped along x = 0, read from Gmsh
# (plate6x4.msh); plate6x4-inp.yaml reads the same plate from an .inp deck
# (tests/mesh/test_inp_frequencies.sh compares their natural frequencies).
materials:
  steel: {young: 210e9, poisson: 0.3, density: 7850}
substructures:
  plate:
    mesh: {generator: file, file: plate6x4.msh}
    element: shell_mixed
    material: steel
    thickness: 0.01
    boundary:
      - {set: clamped, type: clamp}
solver:
  eigen: {n_modes: 6}
