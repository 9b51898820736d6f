# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_dyn_jacobian SOURCES test_dyn_jacobian.c LIBS csub_dyn csub_mesh LABELS unit)
csub_add_test(test_dyn_spinup SOURCES test_dyn_spinup.c ref_planar_beam.c
              LIBS csub_dyn csub_study LABELS verify TIMEOUT 120)
csub_add_test(test_dyn_frame SOURCES test_dyn_frame.c ref_planar_beam.c
              LIBS csub_dyn csub_mesh LABELS unit)
csub_add_test(test_dyn_reduced SOURCES test_dyn_reduced.c LIBS csub_dyn csub_reduce LABELS "unit;nomemcheck")
csub_add_test(test_rigid_jacobian SOURCES test_rigid_jacobian.c LIBS csub_dyn LABELS unit)
csub_add_test(test_andrews SOURCES test_andrews.c LIBS csub_dyn LABELS verify)
csub_add_test(test_rigid_motion SOURCES test_rigid_motion.c LIBS csub_dyn LABELS verify)
csub_add_test(test_dyn_checkpoint SOURCES test_dyn_checkpoint.c LIBS csub_study csub_dyn LABELS unit)
csub_add_test(test_flex_free SOURCES test_flex_free.c LIBS csub_dyn csub_reduce LABELS verify)
csub_add_test(test_flex_jacobian SOURCES test_flex_jacobian.c LIBS csub_dyn csub_reduce LABELS unit)
csub_add_test(test_flex_hub SOURCES test_flex_hub.c LIBS csub_dyn csub_reduce LABELS verify)
csub_add_test(test_flex_pendulum SOURCES test_flex_pendulum.c LIBS csub_dyn csub_reduce LABELS verify)
csub_add_test(test_dyn_damping SOURCES test_dyn_damping.c LIBS csub_dyn csub_reduce LABELS verify)
csub_add_test(test_flex_run SOURCES test_flex_run.c LIBS csub_study csub_dyn LABELS verify)
csub_add_test(test_dyn_tangent SOURCES test_dyn_tangent.c LIBS csub_dyn csub_reduce LABELS verify)
csub_add_test(test_flex_tube SOURCES test_flex_tube.c LIBS csub_dyn csub_reduce csub_mesh LABELS verify)
