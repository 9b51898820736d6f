# SPDX-License-Identifier: GPL-3.0-or-later
# A duplicate field inside a flow mapping: which node does `tip` follow?
include: [_tube_base.yaml]
substructures:
  tube:
    interfaces:
      tip: {set: tip, node: tip, node: hub}
joints:
  hold: {type: clamp, node: hub}
