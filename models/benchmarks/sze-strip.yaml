# SPDX-License-Identifier: GPL-3.0-or-later
# Cantilever strip under end shear: Sze, Liu & Lo (2004), Finite Elements in Analysis
# and Design 40:1551-1569, problem 3.1. E = 1.2e6, nu = 0, L = 10, b = 1, h = 0.1,
# P0 = EI/L^2 = 1, Pmax = 4 (consistent units). Clamped at x = 0; the shear force acts
# at the free end x = L, shared by the end nodes. Reference mesh 16 x 1.
# `corosub path models/benchmarks/sze-strip.yaml` traces 0 <= P <= Pmax.
parameters:
  n1: 16
  p_max: 4.0
materials:
  strip: {young: 1.2e6, poisson: 0.0, density: 1.0}
substructures:
  strip:
    mesh: {generator: strip, length: 10.0, width: 1.0, n1: $n1, n2: 1}
    element: shell_mixed
    material: strip
    thickness: 0.1
    boundary:
      - {set: x0, type: clamp}
loads:
  path:
    items:
      - {type: set_force, substructure: strip, set: x1, force: [0, 0, 1.0]}
solver:
  path:
    load_case: path
    max_load: $p_max
    arc_initial: 0.0125   # load steps of P/Pmax = 0.0125 (table interpolation)
    arc_max: 0.0125
    max_points: 400
