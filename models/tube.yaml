# SPDX-License-Identifier: GPL-3.0-or-later
# The accelerated thin-walled tube of the seed paper (Figs. 3-11), with the
# geometry fixed by the project (see DESIGN.md, "The tube").
#
# How to read this file (full reference: docs/model-format.md):
#  - SI units everywhere: m, kg, s, N, Pa, rad.
#  - `parameters:` holds the numbers you are likely to vary. The rest of the
#    file refers to them as `$name` (the whole value) or `${expression}`
#    (arithmetic: + - * / ^, sqrt, sin, cos, ..., pi). Every parameter can be
#    changed on the command line without editing the file, for example
#      corosub run models/tube.yaml --set n_circ=48 --set symmetry=full
#  - Values describe the whole physical structure. With `symmetry: half` the
#    later stages model the half z >= 0 and take half of the masses and loads
#    that sit on the symmetry plane (the tip mass, the tip force).

# Material data shared with other models (path relative to this file).
# Keys written below override or extend what the included file says.
include: [base/aluminium.yaml]

parameters:
  radius: 0.05          # mid-surface radius R [m]
  thickness: 0.5e-3     # wall thickness t [m]
  length: 2.0           # tube length L [m], from the hub (x = 0) to the tip (x = L)
  tip_mass: 55.0        # point mass at the tip cross-section's centre [kg]
  accel_scale: 1.0      # factor s on the hub acceleration of seed Eq. (25) (the seed reports 1.5 unstable)
  symmetry: half        # half: model z >= 0 with a symmetry plane z = 0; full: whole tube
  n_circ: 20            # elements around the modelled circumference (the half if symmetry: half)
  n_axial: 40           # elements along the tube
  grading: 1.0          # tip/root element length ratio (1 uniform, > 1 finer at the root)
  reduction: full       # full | model1 | model2 (seed: 14 natural modes; 10 natural + 4 static)
  reduction_stress: auto # how the shell stresses enter a reduced model (docs/reduction.md):
                        # auto (= split, the mixed reduced model: right limit load, stable at
                        # rest) | split | condensed (displacement-only Ritz: locks, too stiff) |
                        # tied (the seed's Eq. 21 literally: too soft, unstable at rest)
  critical_modes: auto  # extra columns per state C: the buckling mode(s) of the tangent at C;
                        # auto = 1 for model2, 0 otherwise; 0 gives the paper's literal model 2
  stress_pairs: auto    # split stress space: the second-order stresses of pairs of constraint
                        # columns; auto = them for model1 (never softer than the full model),
                        # not for model2 (docs/reduction.md) | none | constraint
  load_sign: -1         # sign of the static tip force of the `path` load case: -1 pushes along -y
  max_deflection: 0.3   # the static path stops at this tip deflection [m]
  velocity_tolerance: 0 # solver.atol_velocity [m/s]; 0 = atol for the velocities too. The
                        # uniform atol makes a full model resolve its shell's highest modes:
                        # 1.0e-6 runs the full 20x40 maneuver 5x faster, its tip history
                        # within 4.4e-4 of the peak (docs/dynamics.md "Velocity tolerance")

# The tube is one substructure of shell elements (mixed Hellinger-Reissner
# form, seed Eqs. 12-15). Its two end cross-sections are rigid: each follows
# a system node with 6 degrees of freedom.
substructures:
  tube:
    mesh:
      generator: tube     # axis along +x, the point at angle a is (x, R cos a, R sin a)
      radius: $radius
      length: $length
      n_circ: $n_circ
      n_axial: $n_axial
      grading: $grading
      symmetry: $symmetry # half also applies the symmetry plane z = 0 on the node set `symmetry`
    element: shell_mixed
    material: aluminium
    thickness: $thickness
    interfaces:           # rigid cross-sections: node set of the mesh -> system node
      root: {set: root, node: hub}
      tip: {set: tip, node: tip}
    reduction:
      strategy: $reduction
      stress: $reduction_stress
      critical_modes: $critical_modes
      stress_pairs: $stress_pairs
      static_states:      # model2's static modes: states C (limit point) and D of the
        load_case: path   # lowest equilibrium path of this load case (seed Fig. 6)
        d_factor: 1.5     # D at 1.5 times C's tip deflection

# System nodes (rigid-body poses the substructures hang on).
nodes:
  hub: {position: [0, 0, 0]}          # centre of the root cross-section, on the hub axis
  tip: {position: [$length, 0, 0]}    # centre of the tip cross-section

# The hub turns the root about the global z axis; the tube bends in the x-y plane.
joints:
  hub_drive: {type: prescribed_rotation, node: hub, motion: hub_maneuver}

# Seed Eq. (25): piecewise-linear angular acceleration over 0 <= t <= 2 s, times s.
motions:
  hub_maneuver: {law: hub_eq25, scale: $accel_scale, axis: [0, 0, 1]}

point_masses:
  tip_body: {node: tip, mass: $tip_mass}

# Static load case for path tracing (seed Fig. 5): a transverse force on the tip
# cross-section. The applied force is lambda * sign * force, lambda the load
# factor traced by the arc-length solver.
loads:
  path:
    sign: $load_sign
    items:
      - {type: nodal, node: tip, force: [0, 1, 0]}   # reference force [N], +y

solver:
  t_end: 3.0              # dynamics from 0 to 3 s [s]
  rtol: 1.0e-6
  atol: 1.0e-8
  atol_velocity: $velocity_tolerance
  path:
    load_case: path
    max_deflection: $max_deflection
    max_points: 400
  eigen:
    n_modes: 20

outputs:
  directory: results/tube-${n_circ}x${n_axial}
  history_interval: 0.001 # [s]
  vtu_interval: 0.05      # [s]
  quantities:
    # tip displacement relative to the rotating undeformed axis (seed Fig. 8)
    tip_w: {type: relative_displacement, node: tip, frame: hub, component: y}
    hub_torque: {type: joint_reaction, joint: hub_drive}
    energy: {type: energy}
