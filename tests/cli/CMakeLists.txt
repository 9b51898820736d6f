# SPDX-License-Identifier: GPL-3.0-or-later
add_test(NAME test_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 300)
add_test(NAME verify_tube_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_tube_modes.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(verify_tube_modes PROPERTIES LABELS "verify" TIMEOUT 300)
add_test(NAME verify_cylinder_buckling COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_cylinder_buckling.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(verify_cylinder_buckling PROPERTIES LABELS "slow" TIMEOUT 900)
add_test(NAME verify_brazier COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_brazier.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(verify_brazier PROPERTIES LABELS "verify" TIMEOUT 900)
add_test(NAME test_cli_stability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_stability.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli_stability PROPERTIES LABELS "unit;nomemcheck" TIMEOUT 600)
add_test(NAME test_cli_error_norm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_error_norm.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli_error_norm PROPERTIES LABELS "verify" TIMEOUT 300)
add_test(NAME verify_full_buckle COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_full_buckle.sh $<TARGET_FILE:corosub_cli>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(verify_full_buckle PROPERTIES LABELS "verify" TIMEOUT 300)
