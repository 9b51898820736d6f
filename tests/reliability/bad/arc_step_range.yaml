# SPDX-License-Identifier: GPL-3.0-or-later
# Tolerance out of range: the first arc-length step is larger than the largest.
include: [_tube_base.yaml]
joints:
  hold: {type: clamp, node: hub}
solver:
  path: {arc_initial: 0.5, arc_max: 0.1}
