/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The kind table of the mixed moderate-rotation beam element "beam_mixed". */
#include "fe/beam/beam_internal.h"

const csub_element_kind csub_element_beam_mixed = {
    .name = "beam_mixed",
    .n_nodes = 2,
    .n_stress = 1,
    .work_size = CSUB_BEAM_WORK_SIZE,
    .linear = csub_beam_linear,
    .cubic = csub_beam_cubic,
    .mass = csub_beam_mass,
    .n_output = CSUB_BEAM_N_OUTPUT,
    .output = csub_beam_output,
    .output_names = csub_beam_output_names,
};
