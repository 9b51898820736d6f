# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_test(test_so3 SOURCES test_so3.c LIBS csub_la LABELS unit)
csub_add_test(test_sparse SOURCES test_sparse.c LIBS csub_la LABELS unit)
csub_add_test(test_klu SOURCES test_klu.c la_testutil.c LIBS csub_la LABELS unit)
csub_add_test(test_klu_schur SOURCES test_klu_schur.c LIBS csub_la LABELS unit)
csub_add_test(test_eigen SOURCES test_eigen.c la_testutil.c LIBS csub_la LABELS unit)
csub_add_test(test_sundials_layout SOURCES test_sundials_layout.c LIBS csub_la LABELS unit)
csub_add_test(test_klu_dd SOURCES test_klu_dd.c LIBS csub_la LABELS unit)
csub_add_test(test_factor SOURCES test_factor.c la_testutil.c LIBS csub_la LABELS unit)
