# SPDX-License-Identifier: GPL-3.0-or-later
# The spin-up beam driven by a tabulated hub acceleration that ramps from 0.5 rad/s^2 at
# t = 1 s to 1e308 rad/s^2 at 1.5 s: finite input that passes validation, but the inertia
# forces overflow to Inf/NaN inside a step after t = 1 s.
include: [../../../models/spinup-beam.yaml]
joints:
  hub_drive: {type: prescribed_rotation, node: hub, motion: overflow}
motions:
  overflow: {law: table, quantity: acceleration, time: [0, 1, 1.5, 3], value: [0.5, 0.5, 1e308, 1e308], axis: [0, 0, 1]}
solver:
  t_end: 3.0
  max_steps: 2000     # steps per output interval (about 50 needed): the crawl at t = 1 s ends soon
