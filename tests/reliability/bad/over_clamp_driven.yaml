# SPDX-License-Identifier: GPL-3.0-or-later
# Over-constrained system: the root cross-section is clamped in the boundary
# conditions although the hub joint turns it.
include: [_tube_base.yaml]
substructures:
  tube:
    boundary:
      - {type: clamp, set: root}
motions:
  spin: {law: spinup, omega_s: 1.0, t_s: 1.0}
joints:
  drive: {type: prescribed_rotation, node: hub, motion: spin}
