# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_sweep_search SOURCES test_sweep_search.c LIBS csub_study LABELS unit TIMEOUT 60)
