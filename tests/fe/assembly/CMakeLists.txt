# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the fe room: assembly identities (unit) and comparisons with published values (verify).
csub_add_test(test_fe_beam SOURCES test_fe_beam.c LIBS csub_fe LABELS verify TIMEOUT 60)
csub_add_test(test_fe_obstacle SOURCES test_fe_obstacle.c LIBS csub_fe LABELS verify TIMEOUT 60)
csub_add_test(test_fe_shell_verify SOURCES test_fe_shell_verify.c LIBS csub_fe LABELS verify TIMEOUT 60)
csub_add_test(test_fe_assembly SOURCES test_fe_assembly.c LIBS csub_fe LABELS unit TIMEOUT 60)
csub_add_test(test_fe_lumped SOURCES test_fe_lumped.c LIBS csub_fe LABELS verify TIMEOUT 60)
csub_add_test(test_fe_follower SOURCES test_fe_follower.c LIBS csub_fe LABELS verify TIMEOUT 60)
csub_add_test(test_fe_factor SOURCES test_fe_factor.c LIBS csub_fe LABELS unit TIMEOUT 60)
