# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the model-file parser (data under tests/io/data, bad inputs under tests/io/bad).
csub_add_test(test_io_expr SOURCES test_io_expr.c LIBS csub_io LABELS unit TIMEOUT 10)
csub_add_test(test_io_model SOURCES test_io_model.c LIBS csub_io LABELS unit TIMEOUT 10)
csub_add_test(test_io_bad SOURCES test_io_bad.c LIBS csub_io LABELS unit TIMEOUT 10)
