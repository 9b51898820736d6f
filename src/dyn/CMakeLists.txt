# SPDX-License-Identifier: GPL-3.0-or-later
# The dyn room: corotational substructure dynamics on IDA with KLU (docs/dynamics.md).
csub_add_room(dyn
  SOURCES sub_full.c sub_reduced.c modal.c damping_switch.c system.c integrator.c steady.c linsol.c checkpoint.c
          ida_history.c tangent_count.c det_sign.c reduced_inertia.c genalpha.c
          point_fields.c
          # the rigid multibody system (docs/rigid.md)
          rigid/rigid_system.c rigid/rigid_joint.c rigid/rigid_spring.c rigid/rigid_residual.c
          rigid/rigid_ic.c rigid/rigid_integrator.c rigid/rigid_output.c rigid/rigid_checkpoint.c
          # flexible bodies: reduced substructures on free frames (docs/dynamics.md)
          flex/flex_body.c flex/flex_inertia.c flex/flex_joint.c flex/flex_setup.c flex/flex_ic.c
  DEPENDS csub_core csub_la csub_fe csub_output csub_reduce
  # IDA's linear solver on our KLU and its threaded two-block variant, threaded element
  # assembly of the full kind, atomic checkpoint files
  USES core/worker.h fe/fe_worker.h la/klu_dd_worker.h la/sunls_custom.h)

# Benchmark (run from the repository root; argument: t_end in s, default 3).
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_dyn.c)
  add_executable(bench_dyn ${PROJECT_SOURCE_DIR}/benchmarks/bench_dyn.c)
  target_link_libraries(bench_dyn PRIVATE csub_study csub_dyn)
endif()
# The maneuver benchmark: full model vs model 2 side by side, mesh growth (docs/dynamics.md §6).
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_maneuver.c)
  add_executable(bench_maneuver ${PROJECT_SOURCE_DIR}/benchmarks/bench_maneuver.c)
  target_link_libraries(bench_maneuver PRIVATE csub_study csub_dyn)
endif()
