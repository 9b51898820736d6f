# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_room(output SOURCES files.c atomic_file.c table.c json.c csv.c DEPENDS csub_core)
