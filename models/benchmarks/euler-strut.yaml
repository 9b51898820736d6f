# SPDX-License-Identifier: GPL-3.0-or-later
# Euler strut for branch switching in `corosub path`: a cantilever clamped at x = 0 under
# an axial compressive tip force P (1 N per unit load factor). The primary path is
# straight; it meets the first simple bifurcation at P_cr = pi^2 E I_z / (4 L^2) = 518.1 N
# (weak axis I_z, buckling in the x-y plane). With `--set path_branch=1` the study
# switches there onto the secondary (buckled) branch and follows it; path_branch_side
# picks the side (+1/-1). Section and material as tests/path/test_path_euler.c.
#   corosub path models/benchmarks/euler-strut.yaml --set path_branch=1
parameters:
  length: 1.0           # L [m]
  n: 20                 # beam elements
  iz: 1.0e-9            # weak-axis second moment [m^4]
  path_branch: primary  # primary, or secondary (1): switch at the first bifurcation
  path_branch_side: 1   # +1 / -1: side of the buckling mode to follow
  p_cr: ${pi^2 * 2.1e11 * iz / (4 * length^2)}   # Euler load [N]
materials:
  steel: {young: 2.1e11, poisson: 0.3, density: 7850.0}
substructures:
  strut:
    mesh: {generator: line, length: $length, n_axial: $n}
    element: beam_mixed
    material: steel
    section: {area: 1.0e-3, iy: 4.0e-9, iz: $iz, torsion_j: 2.0e-9, orientation: [0, 1, 0]}
    boundary:
      - {set: root, type: clamp, dofs: [ux, uy, uz, rx, ry, rz]}
loads:
  path:
    items:
      - {type: set_force, substructure: strut, set: tip, force: [-1.0, 0, 0]}
solver:
  path:
    load_case: path
    max_load: ${1.5 * p_cr}
    arc_initial: 0.05
    arc_max: 0.1
    max_points: 60
