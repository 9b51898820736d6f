# SPDX-License-Identifier: GPL-3.0-or-later
# The dyn room: corotational substructure dynamics on IDA with KLU (docs/dynamics.md).
csub_add_room(dyn
  SOURCES sub_full.c system.c integrator.c steady.c linsol.c
  DEPENDS csub_core csub_la csub_fe csub_output)
