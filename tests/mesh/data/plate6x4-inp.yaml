# SPDX-License-Identifier: GPL-3.0-or-later
# plate6x4.yaml with its mesh from the Abaqus/CalculiX deck plate6x4.inp (the same
# plate, numbered and ordered differently; its *SHELL SECTION says 0.01 m too).
include: [plate6x4.yaml]
substructures:
  plate:
    mesh: {generator: file, file: plate6x4.inp}
