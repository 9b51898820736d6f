# SPDX-License-Identifier: GPL-3.0-or-later
# Rotating cantilever (Euler-Bernoulli, no hub radius) for the stiffness study:
# a uniform beam clamped on the hub axis, turning at a constant rate about z.
# Reference: Hamza-Cherif & Houmat, ICAS 2004, Table 2 (read from
# octave-user/mboct-fem-pkg, inst/fem_tests.m, TEST 60), slenderness
# lambda = L / sqrt(I/A) = 70, dimensionless speed mu = Omega sqrt(rho A L^4 / EI)
# and frequency omega sqrt(rho A L^4 / EI).
#
# The square section (side b, I/A = b^2/12) has equal flapwise and chordwise
# bending stiffness, so both families start at 3.5160 (Thomson) at rest.
# Flapwise = out of the rotation plane (along z), chordwise = in the plane (y).
#   corosub stiffness models/rotating-cantilever.yaml --set mu=10

parameters:
  length: 1.0                          # L [m]
  slenderness: 70.0                    # L / sqrt(I/A) [-]
  side: ${sqrt(12) * length / slenderness} # square section side b [m]
  young: 70.0e9                        # E [Pa]
  density: 2700.0                      # rho [kg/m^3]
  n_axial: 20                          # beam elements
  mu: 10.0                             # largest dimensionless speed of the study [-]
  # hub rate for mu: Omega = mu sqrt(EI / (rho A L^4)) = mu sqrt(E / rho) / (slenderness L)
  omega: ${mu * sqrt(young / density) / (slenderness * length)}
  stiffness_study: rotating            # rotating | path | maneuver (corosub stiffness)
  stiffness_points: 6                  # rates 0, omega/5, ..., omega
  stiffness_modes: 8                   # frequencies per state

materials:
  steel_like:
    young: $young
    poisson: 0.3
    density: $density

substructures:
  beam:
    mesh: {generator: line, length: $length, n_axial: $n_axial}   # along +x from the hub
    element: beam_mixed
    material: steel_like
    section:
      area: ${side^2}
      iy: ${side^4 / 12}
      iz: ${side^4 / 12}
      torsion_j: ${0.1406 * side^4}    # square section (Roark), not excited here
      orientation: [0, 1, 0]           # local y along global y: iz is the chordwise stiffness
    interfaces:
      root: {set: root, node: hub}
      tip: {set: tip, node: tip}
    reduction: full

nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [$length, 0, 0]}

joints:
  hub_drive: {type: prescribed_rotation, node: hub, motion: spin}

# A spin-up to omega: the stiffness study takes the rates 0..omega from this law
# (and a maneuver study the snapshots of its run).
motions:
  spin: {law: spinup, omega_s: $omega, t_s: 1.0, axis: [0, 0, 1]}

solver:
  t_end: 2.0
  rtol: 1.0e-6
  atol: 1.0e-9

outputs:
  history_interval: 0.01
  quantities:
    tip_v: {type: relative_displacement, node: tip, frame: hub, component: y}
