/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small tube models for the reduce tests: project tube section, rigid end sections. */
#ifndef CSUB_TEST_REDUCE_UTIL_H
#define CSUB_TEST_REDUCE_UTIL_H

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/path.h"

#define TUBE_R 0.05
#define TUBE_T 0.5e-3
#define TUBE_E 70e9
#define TUBE_NU 0.3
#define TUBE_RHO 2700.0

/** A tube model of length L (n_circ x n_axial, half: symmetry z = 0) with rigid end
 *  sections root (x = 0) and tip (x = L), reference points on the axis. clamp_root:
 *  1 clamps the root's reference node. tip_force: force [N] along +y on the tip
 *  reference node (0: none); tip_mass [kg] (0: none). points[0..1] receive the
 *  reference points of root and tip. */
int rt_tube(csub_context *ctx, int n_circ, int n_axial, int half, double L, int clamp_root,
            double tip_force, double tip_mass, csub_fe_model **out, csub_index points[2]);

/** The fe model's static path problem f_int(z) = λ p (the callbacks use fe as user data):
 *  its pattern, a copy of the load vector p and the stress flags are allocated into *pat,
 *  *load, *mask (caller frees: csub_sparse_free, free, free). */
int rt_fe_path_problem(csub_context *ctx, csub_fe_model *fe, csub_path_problem *pb,
                       csub_sparse **pat, csub_real **load, unsigned char **mask);
#endif
