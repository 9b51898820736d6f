# SPDX-License-Identifier: GPL-3.0-or-later
# Sources of the io room (owned by its module; list every .c here).
csub_add_room(io SOURCES ${PROJECT_SOURCE_DIR}/src/core/empty.c DEPENDS csub_core)
