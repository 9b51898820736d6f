# SPDX-License-Identifier: GPL-3.0-or-later
# A thin cylinder (R = 0.05 m, t = 0.5 mm, L = 0.5 m) under internal pressure p = 1 kPa,
# clamped at x = 0, for test_stress_analytic: `open` is the pressure alone (free end,
# no axial force), `closed` adds the end cap's resultant p pi R^2 along +x on the free
# end's nodes (membrane theory: N_hoop = p R, N_axial = p R / 2).
parameters:
  radius: 0.05
  pressure: 1000.0
  n_circ: 32
  n_axial: 50
materials:
  aluminium: {young: 70.0e9, poisson: 0.3, density: 2700.0}
substructures:
  cylinder:
    mesh: {generator: tube, radius: $radius, length: 0.5, n_circ: $n_circ, n_axial: $n_axial,
           symmetry: full}
    element: shell_mixed
    material: aluminium
    thickness: 0.5e-3
    boundary:
      - {set: root, type: clamp}
loads:
  open:
    items:
      - {type: pressure, substructure: cylinder, pressure: $pressure}
  closed:
    items:
      - {type: pressure, substructure: cylinder, pressure: $pressure}
      - {type: set_force, substructure: cylinder, set: tip,
         force: ['${pressure * pi * radius^2}', 0, 0]}
