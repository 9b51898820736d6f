/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The kind table of the mixed moderate-rotation beam element "beam_mixed". */
#include "fe/beam/beam_internal.h"

int csub_beam_linear(const csub_real *X, const csub_element_section *sec, csub_real *A_lin,
                     csub_real *work);
int csub_beam_cubic(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                    csub_real *A1, csub_real *f3, csub_real *work);
int csub_beam_mass(const csub_real *X, const csub_element_section *sec, int lumped,
                   csub_real *M, csub_real *work);
int csub_beam_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                     csub_real *out, csub_real *work);
extern const char *const csub_beam_output_names[6];

const csub_element_kind csub_element_beam_mixed = {
    .name = "beam_mixed",
    .n_nodes = 2,
    .n_stress = 1,
    .work_size = CSUB_BEAM_WORK_SIZE,
    .linear = csub_beam_linear,
    .cubic = csub_beam_cubic,
    .mass = csub_beam_mass,
    .n_output = 6,
    .output = csub_beam_output,
    .output_names = csub_beam_output_names,
};
