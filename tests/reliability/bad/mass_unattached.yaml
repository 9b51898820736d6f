# SPDX-License-Identifier: GPL-3.0-or-later
# A point mass on a system node that no interface attaches (its mass would be lost).
include: [_tube_base.yaml]
nodes:
  payload: {position: [1.2, 0, 0]}
joints:
  hold: {type: clamp, node: hub}
point_masses:
  body: {node: payload, mass: 10}
