# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_room(mesh
  SOURCES mesh.c generate.c gen_tube.c gen_rect.c gen_panel.c gen_hemisphere.c gen_line.c
          geometry.c check.c gmsh.c inp.c atomic_file.c vtu.c pvd.c placement.c
  DEPENDS csub_core)
