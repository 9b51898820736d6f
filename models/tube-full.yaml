# SPDX-License-Identifier: GPL-3.0-or-later
# Variant of tube.yaml: the whole tube (no symmetry plane) with a finer mesh.
# Everything not written here comes from tube.yaml; the parameters below
# replace its values (command-line --set still overrides both).
include: [tube.yaml]

parameters:
  symmetry: full
  n_circ: 40              # around the whole circumference: same element size as the half model
