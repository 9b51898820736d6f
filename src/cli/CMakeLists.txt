# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(corosub_cli main.c verbs.c outdir.c verb_studies.c verb_run.c verb_reduce.c verb_path.c verb_sweep.c verb_stiffness.c verb_accuracy.c verb_plot.c plot_shape.c mpi.c)
set_target_properties(corosub_cli PROPERTIES OUTPUT_NAME corosub)
target_link_libraries(corosub_cli PRIVATE corosub csub_deps)
csub_private_includes(corosub_cli cli)
# the installed program finds the installed library relative to itself (relocatable)
set_target_properties(corosub_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
