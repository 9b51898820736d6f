# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_room(fe_beam SOURCES ${PROJECT_SOURCE_DIR}/src/core/empty.c DEPENDS csub_core)
