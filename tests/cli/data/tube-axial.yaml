# SPDX-License-Identifier: GPL-3.0-or-later
# The project's tube under axial compression at the tip cross-section (for the
# classical cylinder buckling check of tests/cli/verify_cylinder_buckling.sh).
include: [../../../models/tube.yaml]
loads:
  path:
    sign: 1
    items:
      - {type: nodal, node: tip, force: [-1, 0, 0]}
