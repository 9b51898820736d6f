# SPDX-License-Identifier: GPL-3.0-or-later
# The project's tube with a load on a node set its mesh does not have: every verb must
# refuse it before writing anything (tests/cli/test_cli.sh).
include: [../../../models/tube.yaml]
loads:
  path:
    sign: 1
    items:
      - {type: set_force, substructure: tube, set: no_such_set, force: [0, 1, 0]}
