/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file shell_mixed.h
 * @brief Declares the mixed Hellinger–Reissner 4-node shell element kind.
 *
 * src/fe/element.h does not declare the individual kinds, so the registry
 * (element_registry.c) and the tests include this header to reach it.
 */
#ifndef CSUB_FE_SHELL_MIXED_H
#define CSUB_FE_SHELL_MIXED_H

#include "fe/element.h"

/**
 * "shell_mixed": 4-node flat facet, 6 DOF per node (ux uy uz rx ry rz, global
 * axes) followed by 5 Pian–Sumihara membrane stress parameters
 * [Nxx0 Nyy0 Nxy0 b4 b5] (element frame, N/m). Membrane: mixed HR with
 * moderate-rotation strains (cubic energy); bending: DKQ; drilling penalty.
 * See docs/shell.md. Outputs (element frame, at the centroid):
 * Nxx Nyy Nxy [N/m], Mxx Myy Mxy [N m/m].
 */
extern const csub_element_kind csub_element_shell_mixed;

#endif
