# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_sweep_search SOURCES test_sweep_search.c LIBS csub_study LABELS unit TIMEOUT 60)
csub_add_test(test_sweep_spinup SOURCES test_sweep_spinup.c LIBS csub_study LABELS verify TIMEOUT 60)
csub_add_test(test_genalpha_order SOURCES test_genalpha_order.c LIBS csub_study LABELS verify TIMEOUT 60)
csub_add_test(test_sweep_tangent SOURCES test_sweep_tangent.c LIBS csub_study LABELS verify TIMEOUT 60)
csub_add_test(test_sweep_tangent_run SOURCES test_sweep_tangent_run.c LIBS csub_study LABELS unit TIMEOUT 30)
csub_add_test(test_stability_monitor SOURCES test_stability_monitor.c LIBS csub_study LABELS unit TIMEOUT 30)
add_test(NAME test_sweep_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_mpi.sh
         $<TARGET_FILE:corosub_cli> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# 300 s as every test (csub_add_test): a timeout only catches hangs, not a loaded machine
set_tests_properties(test_sweep_mpi PROPERTIES LABELS "verify;mpi" TIMEOUT 300 SKIP_RETURN_CODE 77)
csub_add_test(test_accuracy_checkpoint SOURCES test_accuracy_checkpoint.c LIBS csub_study LABELS verify TIMEOUT 120)
csub_add_test(test_accuracy_controller SOURCES test_accuracy_controller.c LIBS csub_study LABELS verify TIMEOUT 120)
