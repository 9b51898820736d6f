# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the path room: analytic equilibrium paths (verify) and the API contracts (unit).
csub_add_test(test_path_truss SOURCES test_path_truss.c LIBS csub_path LABELS verify TIMEOUT 60)
csub_add_test(test_path_pitchfork SOURCES test_path_pitchfork.c LIBS csub_path LABELS verify TIMEOUT 60)
if(TARGET csub_fe)
  csub_add_test(test_path_euler SOURCES test_path_euler.c LIBS csub_path csub_fe LABELS verify
                TIMEOUT 60)
endif()
if(TARGET csub_fe)
  csub_add_test(test_path_factor SOURCES test_path_factor.c LIBS csub_path csub_fe LABELS unit
                TIMEOUT 60)
endif()
