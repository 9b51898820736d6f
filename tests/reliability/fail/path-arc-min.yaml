# SPDX-License-Identifier: GPL-3.0-or-later
# The coarse tube's path with every arc-length step fixed (arc_min = arc_initial = arc_max):
# the first step that must be cut (the corrector fails or the tangent turns too far near a
# limit point) is already at arc_min, so the path has to stop there with a located message.
include: [../../../models/tube.yaml]
parameters:
  n_circ: 8
  n_axial: 10
solver:
  path:
    arc_initial: 0.2
    arc_min: 0.2
    arc_max: 0.2
