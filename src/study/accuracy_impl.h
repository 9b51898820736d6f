/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The accuracy study's set-up shared by accuracy.c (the rows, the files) and
 * accuracy_controller.c (the run's post-critical controller in every row). */
#ifndef CSUB_STUDY_ACCURACY_IMPL_H
#define CSUB_STUDY_ACCURACY_IMPL_H

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "dyn/genalpha.h"
#include "study/study_impl.h"

/* The set-up of the run study (run.c): frame on the first interface's node driven by
 * a prescribed rotation, tip output, symmetry share. */
typedef struct acc_setup {
  csub_context *ctx;
  const csub_model *m;
  csub_study_fe *s;
  csub_reduced *red; /* model1/model2/custom: the cached basis of `run`; NULL if full */
  csub_dyn_frame_motion fm;
  csub_dyn_options o;
  int component; /* tip component, -1 = magnitude */
  csub_real t_end;
  int ns;             /* samples */
  csub_real *tip_ref; /* [ns + 1] */
  csub_real *q_ref;   /* [n] final state of the reference */
  csub_real *tip;     /* [ns + 1] scratch */
  csub_index n;
  const char *ckpt; /* start checkpoint (NULL: from rest at 0) */
  csub_real t0;     /* start time of every run [s] */
  csub_real f_qs;   /* reduced: the run's quasi-static cutoff [Hz] (its layout) */
  int run_ctl;      /* 1: CSUB_ACCURACY_RUN (the run's controller), 0: undamped */
  csub_real zeta;   /* the run's post-critical damping ratio */
  int error_energy; /* the run's post-critical error norm is the energy norm (§4h) */
  csub_real dwell;  /* the run's instability dwell [s]: λ_1's root held after it */
  csub_real beta_model, beta_post, f_cut_full; /* full: β before/after the switch */
  csub_real t_switch_ref;   /* the reference's switch time (generalized-α rows), NaN: none */
  csub_real ga_newton_rtol; /* generalized-α's Newton increment tolerance */
} acc_setup;

/* The controller's state in one run. */
typedef struct acc_switch {
  int on;      /* switched */
  int held;    /* reduced: λ_1's root function frozen */
  csub_real t; /* switch time [s] (NaN: not yet) */
} acc_switch;

/* The run's dyn options (csub_study_dyn_options, the model's Rayleigh damping, the full
 * kind's switchable β, λ_1 as a root function for reduced models) into a->o. */
void csub_acc_ctl_options(acc_setup *a);
/* Before csub_dyn_init / the checkpoint read: a reduced model's quasi-static coordinates,
 * out of the error test and damped once dynamic (run_setup.c modal_setup). */
int csub_acc_ctl_prepare(const acc_setup *a, csub_dyn *d);
/* IDA located a zero of λ_1 at t: the first one makes the quasi-static coordinates
 * dynamic (run_loop.c on_crossing). */
int csub_acc_ctl_crossing(acc_setup *a, csub_dyn *d, csub_real t, acc_switch *sw);
/* After an IDA sample at t: a full model's tangent count, the damping on at the first
 * negative eigenvalue; a reduced model's λ_1 root held once the dwell has passed. */
int csub_acc_ctl_sample(acc_setup *a, csub_dyn *d, csub_real t, acc_switch *sw);
/* After a generalized-α step: at the first step end at or after the reference's switch
 * time (accuracy.c lands a step on it), the same switch at generalized-α's state, the integrator restarted there with the
 * system's consistent state; *st accumulates the counters of the finished part. */
int csub_acc_ctl_ga(acc_setup *a, csub_dyn *d, csub_ga *g, acc_switch *sw, csub_ga_stats *st);

#endif
