# SPDX-License-Identifier: GPL-3.0-or-later
# A cantilever spun up about its own axis (the spin-up beam's law, axis along the beam) with
# unequal bending stiffnesses EI_1 < EI_2: in the rotating frame mode 1 of each direction
# obeys q1'' - 2 W q2' + (w1^2 - W^2) q1 = 0, q2'' + 2 W q1' + (w2^2 - W^2) q2 = 0, which
# diverges for w1 < W < w2 (the classical asymmetric-shaft instability), w_i = 1.8751^2
# sqrt(EI_i / (rho A L^4)). A case for the tangent criterion of the sweep.
include: [../../models/spinup-beam.yaml]

parameters:
  omega_s: 3.0          # final spin rate [rad/s]
  t_s: 6.0              # spin-up time [s]
  t_hold: 2.0           # at the final rate after the spin-up [s]
  stiff_ratio: 2.0      # EI_2 / EI_1
  stiffness_points: 33  # snapshots of the tangent criterion
  stiffness_study: maneuver  # `corosub stiffness` of this file: the criterion's indicator

substructures:
  beam:
    section:
      iy: ${stiff_ratio * EI / young}

motions:
  spinup: {law: spinup, omega_s: $omega_s, t_s: $t_s, axis: [1, 0, 0]}

solver:
  t_end: ${t_s + t_hold}

outputs:
  history_interval: 0.05
