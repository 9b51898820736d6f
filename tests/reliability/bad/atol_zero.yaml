# SPDX-License-Identifier: GPL-3.0-or-later
# Tolerance out of range: the absolute tolerance must be > 0.
include: [_tube_base.yaml]
joints:
  hold: {type: clamp, node: hub}
solver:
  atol: 0
