# SPDX-License-Identifier: GPL-3.0-or-later
# The tube of models/tube.yaml for a short reduced run (0-0.3 s of the seed's manoeuvre):
# enough to see whether a reduced model is stable at rest (docs/reduction.md, "The mixed
# reduced model", measured with --set reduction=model2 --set reduction_stress=...).
include: [../../models/tube.yaml]
parameters:
  n_circ: 8
  n_axial: 12
  reduction: model2
solver:
  t_end: 0.3
outputs:
  directory: results/tube-run-short
  vtu_interval: 1.0
