# SPDX-License-Identifier: GPL-3.0-or-later
# Two joints with the same name (the second would silently replace the first).
include: [_tube_base.yaml]
joints:
  drive: {type: clamp, node: hub}
  drive: {type: clamp, node: tip}
