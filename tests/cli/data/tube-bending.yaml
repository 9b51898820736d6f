# SPDX-License-Identifier: GPL-3.0-or-later
# The project's tube in pure bending: a moment about z on the tip cross-section
# (Brazier check, tests/cli/verify_brazier.sh). It bends the tube in the x-y
# plane, as the tip force of the `path` load case does.
include: [../../../models/tube.yaml]
parameters:
  max_deflection: 0.8
loads:
  path:
    sign: 1
    items:
      - {type: nodal, node: tip, moment: [0, 0, 1]}
solver:
  path:
    max_points: 14       # the limit point is near point 9; past it the path wanders
