# SPDX-License-Identifier: GPL-3.0-or-later
# A small half tube for the reduce tests (tests/reduce/test_reduce_study.c): the geometry
# of models/tube.yaml, short and coarse, with every reduction key as a parameter.
name: tube-reduce-test
parameters:
  radius: 0.05
  thickness: 0.5e-3
  length: 0.6
  n_circ: 6
  n_axial: 8
  tip_mass: 5.0
  accel_scale: 1.0
  t_end: 1.0
  strategy: custom
  natural_modes: 10
  static_modes: 4
  critical_modes: 1
  stress: tied
materials:
  alu: {young: 70.0e9, poisson: 0.3, density: 2700.0}
substructures:
  tube:
    mesh: {generator: tube, radius: $radius, length: $length, n_circ: $n_circ,
           n_axial: $n_axial, symmetry: half}
    element: shell_mixed
    material: alu
    thickness: $thickness
    interfaces:
      root: {set: root, node: hub}
      tip: {set: tip, node: tip}
    reduction:
      strategy: $strategy
      natural_modes: $natural_modes
      static_modes: $static_modes
      critical_modes: $critical_modes
      stress: $stress
      static_states: {load_case: path, d_factor: 1.5}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [$length, 0, 0]}
joints:
  hub_drive: {type: prescribed_rotation, node: hub, motion: hub_maneuver}
motions:
  hub_maneuver: {law: hub_eq25, scale: $accel_scale, axis: [0, 0, 1]}
point_masses:
  tip_body: {node: tip, mass: $tip_mass}
loads:
  path:
    sign: -1
    items:
      - {type: nodal, node: tip, force: [0, 1, 0]}
solver:
  t_end: $t_end
  path: {load_case: path, max_deflection: 0.1, max_points: 200}
outputs:
  directory: results/tube-reduce-test
