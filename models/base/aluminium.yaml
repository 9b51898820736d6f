# SPDX-License-Identifier: GPL-3.0-or-later
# Shared material data, included by the models that use aluminium.
# Units: SI throughout (Pa, -, kg/m^3).
materials:
  aluminium:
    young: 70.0e9     # Young's modulus E [Pa]
    poisson: 0.3      # Poisson's ratio nu [-]
    density: 2700.0   # mass density rho [kg/m^3]
