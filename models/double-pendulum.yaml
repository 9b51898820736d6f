# SPDX-License-Identifier: GPL-3.0-or-later
# Flexible double pendulum: two beams, each a reduced substructure on its own FREE frame
# (docs/rigid.md "Model-file multibody systems"), hinged to the ground at `pivot` and to
# each other at the elbow (revolute joints about z), gravity along -y, released from rest:
# beam 1 horizontal along +x, beam 2 placed at the end of beam 1 and turned by `angle2`
# about z (the `placement` key: its line mesh is generated along +x and then moved).
#   corosub run models/double-pendulum.yaml
# Why soft: with EI = 10 N m^2 the beams' first bending modes (~1.6 Hz clamped-free) are
# close to the pendulum's own frequencies, so the elastic motion visibly changes the swing
# (in-plane tip deflection of beam 2 in its frame ~1.65 cm over 2 s) while the moderate-
# rotation beam model stays valid. The motion stays planar: out-of-plane tip displacement
# 2.9e-13 m (docs/rigid.md section 6; it was 3.3 mm before the reduce room kept the
# repeated bending pair at the mode cutoff whole: natural_modes 3 gives 4 modes, logged).
# The rigid double pendulum is recovered with stiff beams: tests/study/test_double_pendulum.c
# runs this file with --set EI=1e5 EA=1e8 GA=4e7 and compares both hinge angles with the
# classical compound double pendulum (GSL odeiv2) and checks energy conservation.

parameters:
  L1: 1.0               # length of beam 1 [m]
  L2: 0.8               # length of beam 2 [m]
  angle2: -0.6          # initial angle of beam 2 about z, from +x [rad]
  n_axial: 6            # beam elements per beam
  EA: 2.8e5             # axial stiffness [N]
  GA: 1.0e5             # shear stiffness [N]
  EI: 10.0              # bending stiffness [N m^2]
  rhoA: 1.2             # mass per length [kg/m]
  young: 70.0e9         # chosen E [Pa]
  poisson: 0.3          # chosen nu [-]
  natural_modes: 3      # fixed-interface modes per beam (plus 6 constraint modes of the far end)
  t_end: 2.0            # [s]

materials:
  beam_material:
    young: $young
    poisson: $poisson
    density: ${rhoA * young / EA}

substructures:
  upper:
    mesh: {generator: line, length: $L1, n_axial: $n_axial}   # along +x from the pivot
    element: beam_mixed
    material: beam_material
    section: &section
      area: ${EA / young}
      iy: ${EI / young}
      iz: ${EI / young}
      torsion_j: ${2 * EI / young}
      shear_area_y: ${GA / (young / (2 * (1 + poisson)))}
      shear_area_z: ${GA / (young / (2 * (1 + poisson)))}
      orientation: [0, 1, 0]              # in the mesh's own axes: turns with the placement
    interfaces:
      root: {set: root, node: pivot}      # the frame of flexible body 1
      tip: {set: tip, node: elbow_upper}
    reduction: {strategy: custom, natural_modes: $natural_modes}
  lower:
    mesh: {generator: line, length: $L2, n_axial: $n_axial}
    placement:                            # x -> origin + R(z, angle2) x
      origin: [$L1, 0, 0]
      rotation: {axis: [0, 0, 1], angle: $angle2}
    element: beam_mixed
    material: beam_material
    section: *section
    interfaces:
      root: {set: root, node: elbow_lower}  # the frame of flexible body 2
      tip: {set: tip, node: tip}
    reduction: {strategy: custom, natural_modes: $natural_modes}

nodes:
  pivot: {position: [0, 0, 0]}
  elbow_upper: {position: [$L1, 0, 0]}
  elbow_lower: {position: [$L1, 0, 0]}
  tip: {position: ['${L1 + L2 * cos(angle2)}', '${L2 * sin(angle2)}', 0]}

joints:
  shoulder: {type: revolute, node: pivot, axis: [0, 0, 1]}
  elbow: {type: revolute, node: elbow_upper, other: elbow_lower, axis: [0, 0, 1]}

gravity: [0, -9.81, 0]

solver:
  t_end: $t_end
  rtol: 1.0e-7
  atol: 1.0e-9

outputs:
  history_interval: 0.01
  vtu_interval: 0.05
  quantities:
    tip_rel: {type: relative_displacement, node: tip, frame: elbow_lower}
