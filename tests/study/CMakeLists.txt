# SPDX-License-Identifier: GPL-3.0-or-later
# Studies run from model files (docs/rigid.md "Model-file multibody systems").
csub_add_test(test_double_pendulum SOURCES test_double_pendulum.c LIBS csub_study csub_dyn LABELS verify)
csub_add_test(test_multibody_checkpoint SOURCES test_multibody_checkpoint.c LIBS csub_study csub_dyn LABELS verify)
csub_add_test(test_stress_resultants SOURCES test_stress_resultants.c LIBS csub_study LABELS verify)
csub_add_test(test_stress_analytic SOURCES test_stress_analytic.c LIBS csub_study LABELS verify)
