# SPDX-License-Identifier: GPL-3.0-or-later
# Hinged cylindrical roof under a central point load (snap-through): Sze, Liu & Lo
# (2004), problem 3.8. R = 2540, whole roof 2L x 2theta with L = 254 (axial half
# length) and theta = 0.1 rad, h = 12.7 (thick roof; --set thickness=6.35 the thin one,
# with snap-back), E = 3102.75,
# nu = 0.3, Pmax = 3000 (both thicknesses). Straight edges hinged (u = v = w = 0), curved
# edges free. The whole roof is meshed (the model format has no quarter panel); an n x n
# mesh of the whole roof is Sze's n/2 x n/2 quarter mesh. load_N of `corosub path` is P.
parameters:
  path_branch: primary  # secondary: switch at the first bifurcation (corosub path)
  path_branch_side: 1   # +1 / -1: side of the critical mode
  thickness: 12.7
  n: 16                 # elements per side of the whole roof (even: crown and midspan nodes)
  p_max: 3000.0         # whole-roof load scale [N] (Sze: 3000, for both thicknesses)
  w_max: 30.0           # stop when -W under the load reaches this [length units]
materials:
  roof: {young: 3102.75, poisson: 0.3, density: 1.0}
substructures:
  roof:
    mesh: {generator: panel, radius: 2540.0, length: 508.0, angle: 0.2, n_circ: $n,
           n_axial: $n}
    element: shell_mixed
    material: roof
    thickness: $thickness
    boundary:
      - {set: edge0, type: clamp, dofs: [ux, uy, uz]}   # hinged straight edges
      - {set: edge1, type: clamp, dofs: [ux, uy, uz]}
loads:
  path:
    items:
      - {type: set_force, substructure: roof, set: crown_mid, force: [0, 0, -1.0]}
solver:
  path:
    load_case: path
    max_load: ${p_max * 1.2}
    max_deflection: $w_max
    arc_initial: 0.02
    arc_max: 0.05
    max_points: 300
