# SPDX-License-Identifier: GPL-3.0-or-later
# Under-constrained system: a revolute hub with nothing else holding the tube
# (the rotation about z stays free).
include: [_tube_base.yaml]
joints:
  hinge: {type: revolute, node: hub, axis: [0, 0, 1]}
