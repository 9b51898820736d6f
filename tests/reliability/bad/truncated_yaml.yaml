# SPDX-License-Identifier: GPL-3.0-or-later
# A model file cut in the middle of a flow mapping (as by a full disk).
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
nodes:
  hub: {position: [0, 0