# SPDX-License-Identifier: GPL-3.0-or-later
# Two clamped plates, both full models: `corosub modes` writes the shapes of each under
# its own name (mode_left_NN.vtu, mode_right_NN.vtu; tests/cli/test_cli.sh).
materials:
  steel: {young: 210e9, poisson: 0.3, density: 7850}
substructures:
  left:
    mesh: {generator: plate, length: 0.6, width: 0.4, n1: 4, n2: 3}
    element: shell_mixed
    material: steel
    thickness: 0.01
    boundary:
      - {set: x0, type: clamp}
  right:
    mesh: {generator: plate, length: 0.5, width: 0.4, n1: 4, n2: 3}
    element: shell_mixed
    material: steel
    thickness: 0.01
    boundary:
      - {set: x0, type: clamp}
solver:
  eigen: {n_modes: 4}
