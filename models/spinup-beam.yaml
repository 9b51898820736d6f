# SPDX-License-Identifier: GPL-3.0-or-later
# Spin-up of a flexible beam (Simo & Vu-Quoc 1986; Kane, Ryan & Banerjee 1987):
# a 10 m beam clamped to a hub whose angle follows
#   psi(t) = (omega_s/T_s) [t^2/2 + (T_s/2pi)^2 (cos(2 pi t/T_s) - 1)]  for t <= T_s,
#   psi(t) = omega_s (t - T_s/2)                                        after,
# simulated for 0 <= t <= 30 s.
#
# The benchmark gives stiffness and inertia *products*: EA, GA, EI, rho A, rho I.
# The engine needs a material and a section, so we pick E and nu and derive
#   A = EA/E, I = EI/E, rho = rhoA/A, shear area = GA/G with G = E/(2(1+nu)).
# Then rho I = rhoA EI/EA = 6e-4 kg m automatically, as in the benchmark. Any E
# gives the same products; 70 GPa makes A and I look like an aluminium bar.

parameters:
  length: 10.0          # L [m]
  n_axial: 10           # beam elements
  EA: 2.8e7             # axial stiffness [N]
  GA: 1.0e7             # shear stiffness [N]
  EI: 1.4e4             # bending stiffness [N m^2]
  rhoA: 1.2             # mass per length [kg/m]
  young: 70.0e9         # chosen E [Pa]
  poisson: 0.3          # chosen nu [-]
  omega_s: 4.0          # final angular rate [rad/s]
  t_s: 15.0             # spin-up time [s]

materials:
  beam_material:
    young: $young
    poisson: $poisson
    density: ${rhoA * young / EA}     # rho = rhoA / A [kg/m^3]

substructures:
  beam:
    mesh: {generator: line, length: $length, n_axial: $n_axial}   # along +x from the hub
    element: beam_mixed
    material: beam_material
    section:
      area: ${EA / young}                                # [m^2]
      iy: ${EI / young}                                  # [m^4]
      iz: ${EI / young}                                  # [m^4] (planar benchmark: same)
      torsion_j: ${2 * EI / young}                       # [m^4] (not excited in-plane)
      shear_area_y: ${GA / (young / (2 * (1 + poisson)))} # [m^2]
      shear_area_z: ${GA / (young / (2 * (1 + poisson)))}
      orientation: [0, 1, 0]                             # local y axis of the section
    interfaces:
      root: {set: root, node: hub}                       # clamped to the hub
      tip: {set: tip, node: tip}                         # free end, for the output
    reduction: full

nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [$length, 0, 0]}

joints:
  hub_drive: {type: prescribed_rotation, node: hub, motion: spinup}

motions:
  spinup: {law: spinup, omega_s: $omega_s, t_s: $t_s, axis: [0, 0, 1]}

solver:
  t_end: 30.0
  rtol: 1.0e-6
  atol: 1.0e-8

outputs:
  history_interval: 0.01
  quantities:
    # tip deflection relative to the rotating undeformed axis (the benchmark's plot)
    tip_v: {type: relative_displacement, node: tip, frame: hub, component: y}
    hub_torque: {type: joint_reaction, joint: hub_drive}
