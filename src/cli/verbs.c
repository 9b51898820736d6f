/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The table of verbs: name, help text, and the function that runs each. */
#include <stddef.h>

#include "cli/cli.h"

int cli_verb_run(csub_context *ctx, const cli_args *args);       /* verb_run.c (dyn room) */
int cli_verb_stiffness(csub_context *ctx, const cli_args *args); /* verb_stiffness.c */
int cli_verb_accuracy(csub_context *ctx, const cli_args *args);  /* verb_accuracy.c */
int cli_verb_plot(csub_context *ctx, const cli_args *args);      /* verb_plot.c */

const cli_verb cli_verbs[] = {
    {"check", "validate a model and print its size",
     "Reads MODEL (with its includes and --set overrides), builds its meshes and\n"
     "prints elements, nodes and unknowns by kind. Exit 0 for a valid model, 2 with\n"
     "file:line:col: field: message for an invalid one. Writes nothing. With -v also\n"
     "the node sets of every mesh (Gmsh physical groups) and their sizes.\n",
     NULL, cli_verb_check},
    {"modes", "natural frequencies and mode shapes",
     "Lowest natural frequencies of each substructure (ARPACK shift-invert with KLU).\n"
     "Writes modes.csv (frequency_hz, classification), modes VTU, summary.json\n"
     "(frequencies_hz ascending). The joints hold their nodes still (the hub at rest).\n"
     "The half tube has only the modes symmetric about its symmetry plane.\n",
     NULL, cli_verb_modes},
    {"buckle", "linear buckling load factors",
     "Linear buckling about the linear prestress state of the static load case.\n"
     "Writes buckling.csv, buckle_<k>.vtu and summary.json (load_factors).\n",
     NULL, cli_verb_buckle},
    {"path", "static equilibrium path by arc-length continuation",
     "Traces R(z, lambda) = f_int(z) - lambda p = 0 with KINSOL, detects limit and\n"
     "bifurcation points. Writes path.csv, VTU states and summary.json.\n",
     NULL, cli_verb_path},
    {"reduce", "build the reduced substructure (component mode synthesis)",
     "Constraint modes, fixed-interface natural modes and static equilibrium modes;\n"
     "writes the reduced-substructure file used by path, modes and run. Its folder is\n"
     "the shared cache the other verbs read, outputs.basis_cache (default\n"
     "results/<model>-reduce/; files keyed by what the basis depends on, so it is\n"
     "reused, never refused).\n",
     NULL, cli_verb_reduce},
    {"run", "dynamics of the maneuver with IDA",
     "Integrates the corotational equations of motion from 0 to t_end. Writes\n"
     "history.csv, a VTU/PVD series and summary.json.\n"
     "Checkpoints (DIR/checkpoint.bin, replaced atomically) every 60 s of wall time\n"
     "and at Ctrl-C (which then stops the run); after Ctrl-C or kill -9, --resume\n"
     "continues from the last one. history.csv stays history.csv.partial until t_end.\n"
     "  --checkpoint-every N        also a checkpoint every N output rows\n"
     "  --checkpoint-every Ss       a checkpoint every S seconds of wall time instead\n"
     "                              of 60 (e.g. 30s); same as --set run.checkpoint_rows=N\n"
     "                              and --set run.checkpoint_wall=S (0: none)\n",
     NULL, cli_verb_run},
    {"sweep", "instability-threshold search over a parameter",
     "Brackets and bisects the critical value of a model parameter (default\n"
     "accel_scale): each point is one `run` with the parameter overridden; rounds of\n"
     "per_round points (a k-section) run in parallel worker processes with results\n"
     "identical to a serial run. Writes sweep.csv, points/<k>/ and summary.json\n"
     "(critical_value, bracket_lo, bracket_hi). A run that fails to converge is\n"
     "reported as failed, never as unstable. Sweep options (see docs/sweep.md):\n"
     "  --set sweep.param=NAME      parameter to vary [accel_scale]\n"
     "  --set sweep.lo=X, sweep.hi=X  initial bracket [1, 1.5], expanded if needed\n"
     "  --set sweep.tol=X           bracket width to reach [0.01]\n"
     "  --set sweep.criterion=C     tangent | tip | energy [tangent: the run's verdict]\n"
     "  --set sweep.bound=X         tip: fraction of the tip distance [0.25]; energy: J\n"
     "  --set sweep.dwell=S         tangent: time the lowest eigenvalue stays < 0 [0.001]\n"
     "  --set sweep.workers=N       worker processes [number of cores]\n"
     "  --set sweep.per_round=N     points per round [3]\n"
     "Every finished point is appended to DIR/sweep.journal (fsync'ed); after an\n"
     "interruption (kill -9 included) `--resume -o DIR` with the same model, --set\n"
     "overrides and sweep options takes the recorded points and runs the rest, giving\n"
     "the sweep.csv of an uninterrupted sweep; other inputs are refused (exit 2).\n"
     "sweep.csv stays sweep.csv.partial (rewritten after each round) until complete.\n",
     NULL, cli_verb_sweep},
    {"stiffness", "natural frequencies about rotating, path or maneuver states",
     "Linearized natural frequencies of substructure 0 about a family of states,\n"
     "chosen by the model parameter stiffness_study: rotating (steady rotation at hub\n"
     "rates 0..max rate of the drive law), path (the static equilibrium path) or\n"
     "maneuver (snapshots of the run). Optional parameters stiffness_points,\n"
     "stiffness_modes, stiffness_rate_max [rad/s], stiffness_method (auto, gyroscopic,\n"
     "symmetric). Writes stiffness_<kind>.csv and summary.json (docs/stiffness.md).\n",
     NULL, cli_verb_stiffness},
    {"accuracy", "adaptive-step accuracy benchmark (IDA vs generalized-alpha)",
     "Work-precision study of the model's maneuver (docs/accuracy.md): IDA at relative\n"
     "tolerances 1e-2 ... 1e-8 and fixed-step generalized-alpha (rho_inf 0.9) with\n"
     "1, 2, 4, 8 steps per sample against a tight IDA reference (rtol 1e-10). Errors of\n"
     "the tip history and of the final state vs wall time, steps, residual and Jacobian\n"
     "evaluations. Writes accuracy.csv, reference.csv and summary.json; `corosub plot\n"
     "DIR` draws work_precision.png. Options, --set accuracy.NAME=VALUE:\n"
     "  controller=undamped|run  undamped and all-dynamic (default), or the equations of\n"
     "                           `corosub run` with its post-critical controller\n"
     "  start_checkpoint=PATH    every run from a checkpoint.bin of `corosub run` (e.g.\n"
     "                           --set run.stop_time=1.5, just before a bifurcation)\n"
     "  t_end=S  samples=N  rtol=R1,R2,...|none  ref_rtol=R  ga_steps=N1,...|none\n"
     "  rho_inf=RHO  ga_newton_rtol=R\n"
     "The model parameters accuracy_controller / accuracy_start_checkpoint, if declared,\n"
     "are used when the option is not given.\n",
     NULL, cli_verb_accuracy},
    {"plot", "PNG figures of result folders (gnuplot)",
     "corosub plot MODEL [--set ...] finds the folders the verbs wrote for MODEL (the\n"
     "same folder rule and --set overrides) and draws each one's figures into it.\n"
     "corosub plot DIR draws DIR/<figure>.png from the tables DIR holds: path.png (load vs tip\n"
     "deflection), history.png, energy.png, participation.png (eta_* columns),\n"
     "sweep.png, stiffness_<kind>.png, modes.png, buckling.png, work_precision.png,\n"
     "buckled_shape.png (a run's VTU series of a tube: the radial deflection relative to\n"
     "each cross-section's rigid motion at the state of the largest one after the loss of\n"
     "stability). A run that lost stability has its crossing time marked.\n"
     "DIR may be a comma-separated list of folders (e.g. full and reduced paths):\n"
     "their curves are overlaid and the figures written into the first folder, or\n"
     "into -o DIR. Needs gnuplot (Debian package gnuplot-nox); exit 2 without it.\n",
     NULL, cli_verb_plot},
    {NULL, NULL, NULL, NULL, NULL}};
