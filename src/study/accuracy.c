/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Work-precision benchmark of IDA against generalized-alpha (placeholder while written). */
#include "corosub/study.h"
