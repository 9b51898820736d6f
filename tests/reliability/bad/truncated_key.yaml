# SPDX-License-Identifier: GPL-3.0-or-later
# Cut right after a key: the value of `thickness` is missing.
include: [_tube_base.yaml]
substructures:
  tube:
    thickness:
