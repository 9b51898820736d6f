# SPDX-License-Identifier: GPL-3.0-or-later
# Under-constrained system: the hub is only pinned (spherical joint), so the
# cantilever can turn freely about the hub in a static or eigen study.
include: [_tube_base.yaml]
joints:
  pin: {type: spherical, node: hub}
