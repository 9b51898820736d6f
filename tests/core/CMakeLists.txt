# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_core SOURCES test_core.c LIBS csub_core LABELS unit)
csub_add_test(test_worker SOURCES test_worker.c LIBS csub_core Threads::Threads LABELS unit)
