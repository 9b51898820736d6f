# SPDX-License-Identifier: GPL-3.0-or-later
csub_add_room(study SOURCES build.c check.c modes.c buckle.c run.c run_setup.c run_loop.c run_checkpoint.c run_output.c run_summary.c run_history.c run_postcritical.c stability.c reduce.c validate.c path.c path_setup.c ovalization.c path_reduced.c path_march.c path_point.c path_critical.c path_state.c path_summary.c
              sweep.c sweep_point.c progress.c vtu_series.c element_fields.c accuracy.c accuracy_controller.c stiffness.c run_multibody.c run_mb_checkpoint.c
              DEPENDS csub_core csub_output csub_io csub_mesh csub_fe csub_reduce csub_dyn csub_path
              # the run's modal coordinates and post-critical damping; the basis build in
              # the mesh's body axes; the basis cache's SHA-256 key; generalized-α, the accuracy
              # study's fixed-step peer
              USES dyn/modal.h reduce/placed.h io/sha256.h dyn/genalpha.h)
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/bench_accuracy.c)
  add_executable(bench_accuracy ${PROJECT_SOURCE_DIR}/benchmarks/bench_accuracy.c)
  target_link_libraries(bench_accuracy PRIVATE csub_study)
endif()
