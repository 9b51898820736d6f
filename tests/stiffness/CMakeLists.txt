# SPDX-License-Identifier: GPL-3.0-or-later
# Stiffness studies (verify: published rotating-beam table, path limit point) and plots (unit).
csub_add_test(test_stiffness_rotating SOURCES test_stiffness_rotating.c LIBS csub_study
              LABELS verify TIMEOUT 60)
csub_add_test(test_stiffness_path SOURCES test_stiffness_path.c LIBS csub_study
              LABELS verify TIMEOUT 60)
