/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sizes and field offsets of the public structs the Python package mirrors in ctypes
 * (python/corosub/_lib.py), as JSON on stdout: test_layout.py compares them, so a
 * changed header fails the tests instead of corrupting memory. */
#include <stddef.h>
#include <stdio.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/sparse.h"
#include "corosub/study.h"

static int first = 1;
static void open_struct(const char *name, size_t size)
{
  printf("%s\"%s\": {\"size\": %zu", first ? "{" : "},\n ", name, size);
  first = 0;
}
#define S(type) open_struct(#type, sizeof(type))
#define F(type, field) printf(", \"%s\": %zu", #field, offsetof(type, field))

int main(void)
{
  S(csub_sparse);
  F(csub_sparse, nrows);
  F(csub_sparse, ncols);
  F(csub_sparse, nnz);
  F(csub_sparse, colptr);
  F(csub_sparse, rowind);
  F(csub_sparse, values);
  S(csub_model_location);
  F(csub_model_location, file);
  F(csub_model_location, line);
  F(csub_model_location, col);
  S(csub_model_param);
  F(csub_model_param, name);
  F(csub_model_param, is_string);
  F(csub_model_param, number);
  F(csub_model_param, string);
  F(csub_model_param, loc);
  S(csub_study_fe);
  F(csub_study_fe, model);
  F(csub_study_fe, substructure);
  F(csub_study_fe, mesh);
  F(csub_study_fe, fe);
  F(csub_study_fe, node_point);
  S(csub_study_path_sample);
  F(csub_study_path_sample, step);
  F(csub_study_path_sample, type);
  F(csub_study_path_sample, lambda);
  F(csub_study_path_sample, load);
  F(csub_study_path_sample, arc);
  F(csub_study_path_sample, newton_iters);
  F(csub_study_path_sample, det_sign);
  F(csub_study_path_sample, unstable_parity);
  F(csub_study_path_sample, n_unstable);
  F(csub_study_path_sample, tip);
  F(csub_study_path_sample, deflection);
  F(csub_study_path_sample, ovalization);
  F(csub_study_path_sample, ovalization_x);
  F(csub_study_path_sample, z);
  S(csub_study_path_options);
  F(csub_study_path_options, resume);
  F(csub_study_path_options, vtu_every);
  F(csub_study_path_options, load_drop);
  F(csub_study_path_options, eigenvalue);
  F(csub_study_path_options, max_points);
  F(csub_study_path_options, point_cb);
  F(csub_study_path_options, point_user);
  S(csub_study_stiffness_sample);
  F(csub_study_stiffness_sample, kind);
  F(csub_study_stiffness_sample, index);
  F(csub_study_stiffness_sample, parameter);
  F(csub_study_stiffness_sample, rate);
  F(csub_study_stiffness_sample, n);
  F(csub_study_stiffness_sample, freq_hz);
  F(csub_study_stiffness_sample, label);
  F(csub_study_stiffness_sample, point_type);
  F(csub_study_stiffness_sample, deflection);
  S(csub_study_stiffness_options);
  F(csub_study_stiffness_options, kind);
  F(csub_study_stiffness_options, method);
  F(csub_study_stiffness_options, n_modes);
  F(csub_study_stiffness_options, n_points);
  F(csub_study_stiffness_options, rate_max);
  F(csub_study_stiffness_options, path_every);
  F(csub_study_stiffness_options, point_cb);
  F(csub_study_stiffness_options, point_user);
  S(csub_run_options);
  F(csub_run_options, resume);
  F(csub_run_options, stop_time);
  F(csub_run_options, checkpoint_wall);
  F(csub_run_options, checkpoint_rows);
  F(csub_run_options, interrupt);
  F(csub_run_options, dcj_lsetup);
  F(csub_run_options, threads);
  F(csub_run_options, stop_on_instability);
  F(csub_run_options, instability_dwell);
  F(csub_run_options, stability);
  F(csub_run_options, keep_error_test);
  F(csub_run_options, post_critical_damping);
  F(csub_run_options, stability_bound);
  F(csub_run_options, post_critical_error);
  S(csub_sweep_options);
  F(csub_sweep_options, param);
  F(csub_sweep_options, lo);
  F(csub_sweep_options, hi);
  F(csub_sweep_options, tol);
  F(csub_sweep_options, criterion);
  F(csub_sweep_options, bound);
  F(csub_sweep_options, workers);
  F(csub_sweep_options, per_round);
  F(csub_sweep_options, max_expand);
  F(csub_sweep_options, max_rounds);
  F(csub_sweep_options, resume);
  F(csub_sweep_options, inputs);
  printf("}}\n");
  printf("%s", sizeof(sig_atomic_t) == sizeof(int) ? "" : "sig_atomic_t is not int\n");
  return sizeof(sig_atomic_t) == sizeof(int) ? 0 : 1;
}
