# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_output SOURCES test_output.c LIBS csub_output LABELS unit)
csub_add_test(test_csv SOURCES test_csv.c LIBS csub_output LABELS unit)
