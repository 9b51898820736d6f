# SPDX-License-Identifier: GPL-3.0-or-later
# A joint on a system node that no interface attaches (it would hold nothing).
include: [_tube_base.yaml]
nodes:
  shaft: {position: [-1, 0, 0]}
joints:
  hold: {type: clamp, node: hub}
  bearing: {type: clamp, node: shaft}
