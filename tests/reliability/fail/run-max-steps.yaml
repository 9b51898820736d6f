# SPDX-License-Identifier: GPL-3.0-or-later
# The spin-up beam allowed 5 integrator steps per output interval: IDA gives up (too much work).
include: [../../../models/spinup-beam.yaml]
solver:
  max_steps: 5
