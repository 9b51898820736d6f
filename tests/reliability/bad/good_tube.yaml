# SPDX-License-Identifier: GPL-3.0-or-later
# Control case: the shared tube held by a clamp joint at the hub is valid.
include: [_tube_base.yaml]
joints:
  hold: {type: clamp, node: hub}
