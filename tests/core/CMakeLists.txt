# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_core SOURCES test_core.c LIBS csub_core LABELS unit)
