# SPDX-License-Identifier: GPL-3.0-or-later
# The mixed moderate-rotation beam element (kind "beam_mixed", see docs/beam.md).
csub_add_room(fe_beam
  SOURCES beam_frame.c beam_linear.c beam_cubic.c beam_mass.c beam_output.c beam_kind.c
  DEPENDS csub_core
  # the element-kind table the beam registers into
  USES fe/element.h)
