# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package (python/corosub, docs/python.md): its tests and examples run with
# Debian's python3 (python3-numpy, python3-scipy, python3-matplotlib), the library of
# this build and the CLI binary to compare with. Not under CSUB_SANITIZE: an ASan
# library cannot be loaded into an uninstrumented interpreter.
add_executable(csub_py_layout layout.c)
target_link_libraries(csub_py_layout PRIVATE corosub)
find_program(CSUB_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CSUB_PYTHON3 python3)
if(CSUB_PYTHON3 AND NOT CSUB_SANITIZE)
  set(_py_env
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python"
    "CSUB_LIBRARY=$<TARGET_FILE:corosub>"
    "CSUB_CLI=$<TARGET_FILE:corosub_cli>"
    "CSUB_LAYOUT=$<TARGET_FILE:csub_py_layout>"
    "CSUB_SOURCE=${PROJECT_SOURCE_DIR}"
    "MPLBACKEND=Agg"
    # one OpenBLAS thread in this process, the CLI it runs and the sweep workers: the
    # studies work on small dense blocks, where spinning BLAS threads cost more than
    # they give on a shared machine (docs/dynamics.md §6); both sides alike, so the
    # comparisons stay exact
    "OPENBLAS_NUM_THREADS=1")
  # test_python: the package against the CLI, bad models, leaks, operators (fast);
  # test_python_examples: the two examples on small meshes
  add_test(NAME test_python
           COMMAND ${CSUB_PYTHON3} -m unittest discover -v -s ${PROJECT_SOURCE_DIR}/python/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_python PROPERTIES LABELS "verify;python" TIMEOUT 1800
                       ENVIRONMENT "${_py_env}")
  add_test(NAME test_python_examples
           COMMAND ${CSUB_PYTHON3} ${PROJECT_SOURCE_DIR}/python/tests/run_examples.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_python_examples PROPERTIES LABELS "verify;python" TIMEOUT 1800
                       ENVIRONMENT "${_py_env}")
endif()
