# SPDX-License-Identifier: GPL-3.0-or-later
# The asymmetric shaft of tests/sweep/axial-shaft.yaml (a cantilever spun up about its own
# axis, EI_2 = 2 EI_1) as a reduced model 1 with the run's quasi-static modal coordinates:
# λ_1 of its tangent crosses zero when the rate passes ω_1 = 1.8751² √(EI_1/(ρA L⁴)) =
# 3.7977 rad/s, where `run` turns the quasi-static coordinates dynamic. A small transverse
# gravity perturbs the straight beam so the post-crossing motion is not zero.
# Used by tests/dyn/test_dyn_resume_switch.c (checkpoint after the switch, resume).
include: [../sweep/axial-shaft.yaml]

parameters:
  omega_s: 6.0
  t_s: 3.0
  t_hold: 0.0

substructures:
  beam:
    reduction: {strategy: model1}

gravity: [0, 0, -0.001]

solver:
  rtol: 1.0e-8
  atol: 1.0e-12

outputs:
  history_interval: 0.025
  directory: results/test-dyn-resume-switch
