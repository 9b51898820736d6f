# SPDX-License-Identifier: GPL-3.0-or-later
add_library(csub_beam_testutil STATIC beam_testutil.c)
target_link_libraries(csub_beam_testutil PUBLIC csub_fe_beam csub_testlib)
csub_add_test(test_beam_linear SOURCES test_beam_linear.c LIBS csub_beam_testutil LABELS unit)
csub_add_test(test_beam_cubic SOURCES test_beam_cubic.c LIBS csub_beam_testutil LABELS unit)
csub_add_test(test_beam_buckling SOURCES test_beam_buckling.c LIBS csub_beam_testutil LABELS unit)
csub_add_test(test_beam_modes SOURCES test_beam_modes.c LIBS csub_beam_testutil LABELS unit)
csub_add_test(test_beam_newton SOURCES test_beam_newton.c LIBS csub_beam_testutil LABELS unit)
