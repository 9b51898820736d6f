# SPDX-License-Identifier: GPL-3.0-or-later
# Pull-out of an open-ended cylinder (Sze, Liu & Lo 2004, problem 3.5): E = 10.5e6,
# nu = 0.3125, R = 4.953, L = 10.35, h = 0.094, two opposite radial forces P pulling at
# A = the mid-length points of one diameter, Pmax = 40000. Both ends are free.
# The model format has no 1/8 panel, so the upper half of the cylinder (z >= 0, the
# whole length) is meshed and the two other symmetry planes are imposed as boundary
# conditions on the interior node lines that lie in them: the mid-length section
# (normal x) and the crown line through A (normal y); the straight edges at z = 0 get
# the third (normal z). It is the 1/8 problem on a mesh of (n_axial/2) x (n_circ/2)
# per eighth. The node at A carries the whole P. Points (Sze): A = (L/2, 0, R) (w_A
# along z), B = (L/2, R, 0) at mid-length and C = (0, R, 0) at the free end, 90 degrees
# from A (u_B, u_C along y; Sze's -u is inward).
parameters:
  path_branch: primary  # secondary: switch at the first bifurcation (corosub path)
  path_branch_side: 1   # +1 / -1: side of the critical mode
  n_axial: 16           # elements along the whole length (Sze's 1/8 mesh: n_axial/2)
  n_circ: 24            # elements around the half circumference (1/8 mesh: n_circ/2)
  p_max: 40000.0        # Sze's load scale [force units]
  p_stop: ${0.55 * p_max}
  angle: ${pi}           # the half circumference [rad]
materials:
  shell: {young: 10.5e6, poisson: 0.3125, density: 1.0}
substructures:
  cylinder:
    mesh: {generator: panel, radius: 4.953, length: 10.35, angle: $angle, n_circ: $n_circ,
           n_axial: $n_axial}
    element: shell_mixed
    material: shell
    thickness: 0.094
    boundary:
      - {set: edge0, type: symmetry, normal: z}
      - {set: edge1, type: symmetry, normal: z}
      - {set: crown, type: symmetry, normal: y}
      - {set: midspan, type: symmetry, normal: x}
loads:
  path:
    items:
      - {type: set_force, substructure: cylinder, set: crown_mid, force: [0, 0, 1.0]}
solver:
  path:
    load_case: path
    max_load: $p_stop
    arc_initial: 0.01
    arc_max: 0.05
    max_points: 300
