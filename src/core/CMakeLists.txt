# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_room(core SOURCES error.c context.c log.c worker.c clock.c)
