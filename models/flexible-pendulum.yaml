# SPDX-License-Identifier: GPL-3.0-or-later
# Flexible pendulum: a soft beam on a revolute joint about z at its root, a tip mass,
# gravity along -y, released horizontal from rest. The beam is a reduced substructure
# (6 constraint modes of the tip + 4 fixed-interface natural modes) on a FREE frame
# (docs/dynamics.md "Free frames"): the frame's rotation is an unknown of the
# multibody system, not a prescribed motion.
#   corosub run models/flexible-pendulum.yaml
# Rigid limit (EI -> infinity) for comparison: the compound pendulum reaches the bottom
# after K(1/sqrt 2) / sqrt(m g d / I_p) (tests/dyn/test_flex_pendulum.c).

parameters:
  length: 1.0           # L [m]
  n_axial: 8            # beam elements
  EA: 2.8e5             # axial stiffness [N]
  GA: 1.0e5             # shear stiffness [N]
  EI: 20.0              # bending stiffness [N m^2] (first bending mode ~ 1/10 s)
  rhoA: 1.2             # mass per length [kg/m]
  young: 70.0e9         # chosen E [Pa]
  poisson: 0.3          # chosen nu [-]
  tip_mass: 0.3         # [kg]
  natural_modes: 4

materials:
  beam_material:
    young: $young
    poisson: $poisson
    density: ${rhoA * young / EA}

substructures:
  beam:
    mesh: {generator: line, length: $length, n_axial: $n_axial}   # along +x from the pivot
    element: beam_mixed
    material: beam_material
    section:
      area: ${EA / young}
      iy: ${EI / young}
      iz: ${EI / young}
      torsion_j: ${2 * EI / young}
      shear_area_y: ${GA / (young / (2 * (1 + poisson)))}
      shear_area_z: ${GA / (young / (2 * (1 + poisson)))}
      orientation: [0, 1, 0]
    interfaces:
      root: {set: root, node: pivot}     # the frame of the flexible body
      tip: {set: tip, node: tip}
    reduction:
      strategy: custom
      natural_modes: $natural_modes

nodes:
  pivot: {position: [0, 0, 0]}
  tip: {position: [$length, 0, 0]}

joints:
  hinge: {type: revolute, node: pivot, axis: [0, 0, 1]}

point_masses:
  tip_body: {node: tip, mass: $tip_mass}

gravity: [0, -9.81, 0]

solver:
  t_end: 2.0
  rtol: 1.0e-7
  atol: 1.0e-9

outputs:
  history_interval: 0.01
  vtu_interval: 0.05
  quantities:
    tip_v: {type: relative_displacement, node: tip, frame: pivot, component: y}
