# SPDX-License-Identifier: GPL-3.0-or-later
# Over-constrained system: the hub is driven by a prescribed rotation and also
# clamped to ground by a second joint.
include: [_tube_base.yaml]
motions:
  spin: {law: spinup, omega_s: 1.0, t_s: 1.0}
joints:
  drive: {type: prescribed_rotation, node: hub, motion: spin}
  hold: {type: clamp, node: hub}
