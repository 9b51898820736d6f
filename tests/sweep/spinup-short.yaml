# SPDX-License-Identifier: GPL-3.0-or-later
# The spin-up beam (models/spinup-beam.yaml) over its spin-up phase only (0 <= t <= 15 s),
# where the tip deflection peaks: a cheap model for the sweep tests.
include: [../../models/spinup-beam.yaml]

parameters:
  max_steps: 100000     # solver.max_steps, lowered by a test to force a failed run

solver:
  t_end: 15.0
  max_steps: $max_steps

outputs:
  history_interval: 0.05
