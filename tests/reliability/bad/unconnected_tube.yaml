# SPDX-License-Identifier: GPL-3.0-or-later
# Under-constrained system: a tube with its two rigid cross-sections on system
# nodes but no joint to ground and no clamp; it floats freely (6 rigid-body
# motions), so its static or eigen study would have a singular stiffness.
include: [_tube_base.yaml]
