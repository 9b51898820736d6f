/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include "corosub/core.h"
int main(void) { puts("corosub"); return 0; }
