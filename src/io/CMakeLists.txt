# SPDX-License-Identifier: GPL-3.0-or-later
# The io room, model part: the YAML model-file parser (see docs/model-format.md).
csub_add_room(io
  SOURCES ytree.c diag.c expr.c sha256.c params.c schema.c
          read_basic.c read_sub.c read_system.c read_run.c motion.c model.c
  DEPENDS csub_core)
