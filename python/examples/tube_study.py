#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The tube study of the seed paper end to end from Python: natural frequencies, the
static path of the full model and of model 2 (seed Fig. 7), the maneuver of seed
Eq. (25) with the full model and model 2 (seed Fig. 8) with model 2's participation
factors (Fig. 9), and the critical acceleration scale (threshold sweep, tangent
criterion). Figures (PNG, matplotlib's Agg backend) and every result folder go to
--out.

The default mesh is the coarse 8 x 10 half tube (835 unknowns; minutes on 2 cores,
as CI runs it); --n-circ 20 --n-axial 40 is the paper-like mesh of the README (the
model-2 basis then takes about 8 min, the full maneuver 1-2 min).

    PYTHONPATH=python python3 python/examples/tube_study.py --out results/py-tube
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import corosub  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TUBE = os.path.join(HERE, "..", "..", "models", "tube.yaml")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n-circ", type=int, default=8)
    ap.add_argument("--n-axial", type=int, default=10)
    ap.add_argument("--out", default="results/py-tube")
    ap.add_argument("--sweep-tol", type=float, default=0.01)
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    mesh = dict(n_circ=a.n_circ, n_axial=a.n_axial)
    sub = lambda name: os.path.join(a.out, name)  # noqa: E731
    quiet = dict(verbosity=0)

    full = corosub.Model(TUBE, **quiet, **mesh)
    m2 = corosub.Model(TUBE, **quiet, **mesh, reduction="model2")
    size = full.check()
    print(f"tube: mesh = {a.n_circ} x {a.n_axial}, unknowns = {size['unknowns_total']}")

    # natural frequencies of the tube on the hub at rest
    modes = full.modes(out=sub("modes"))
    f = modes.frequencies_hz
    print(f"modes: f1..f3 = {f[0]:.4g}, {f[1]:.4g}, {f[2]:.4g} Hz")
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.bar(np.arange(1, len(f) + 1), f, color="tab:blue")
    ax.set(xlabel="mode", ylabel="frequency [Hz]", yscale="log",
           title=f"tube {a.n_circ}x{a.n_axial}: natural frequencies (hub at rest)")
    fig.tight_layout()
    fig.savefig(sub("modes.png"), dpi=110)

    # the static path: full model and model 2 (seed Fig. 7)
    pf = full.path(out=sub("path-full"))
    p2 = m2.path(out=sub("path-model2"))
    fig, ax = plt.subplots(figsize=(6, 4))
    for p, label in ((pf, "full"), (p2, "model 2")):
        t = p.table
        ax.plot(np.abs(t["deflection_m"]), np.abs(t["load_N"]), label=label)
        for c in p.limit_points:
            ax.plot(abs(c["tip_deflection_m"]), abs(c["load_N"]), "ko", ms=4)
    ax.set(xlabel="tip deflection [m]", ylabel="tip force [N]",
           title="static equilibrium path (limit points marked)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(sub("path.png"), dpi=110)
    lim_f, lim_2 = pf.limit_points[0], p2.limit_points[0]
    print(f"path: limit load full = {lim_f['load_N']:.1f} N at {lim_f['tip_deflection_m']:.4f} m"
          f", model 2 = {lim_2['load_N']:.1f} N at {lim_2['tip_deflection_m']:.4f} m")

    # the maneuver (seed Eq. 25): full model vs model 2 (seed Fig. 8, 9)
    rf = full.run(out=sub("run-full"))
    r2 = m2.run(out=sub("run-model2"))
    peak_f = rf["tip_displacement_max_m"]
    peak_2 = r2["tip_displacement_max_m"]
    print(f"run: tip peak full = {peak_f:.4f} m ({rf['wall_time_s']:.1f} s), model 2 = "
          f"{peak_2:.4f} m ({r2['wall_time_s']:.2f} s), difference = "
          f"{100 * (peak_2 - peak_f) / peak_f:+.2f} %")
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    ax.plot(rf.time, rf.tip[:, 1], label="full")
    ax.plot(r2.time, r2.tip[:, 1], "--", label="model 2")
    ax.set(ylabel="tip displacement [m]", title="maneuver: tip relative to the rotating axis")
    ax.legend()
    eta = r2.participation
    for k in range(eta.shape[1]):
        bx.plot(r2.time, eta[:, k], lw=0.8)
    bx.set(xlabel="time [s]", ylabel="participation factor",
           title="model 2: internal modes")
    fig.tight_layout()
    fig.savefig(sub("maneuver.png"), dpi=110)

    # the critical acceleration scale: threshold sweep with model 2, tangent criterion
    sw = m2.sweep(out=sub("sweep"), criterion="tangent", tol=a.sweep_tol)
    lo, hi = sw.bracket
    print(f"sweep: critical accel_scale = {sw.critical_value:.4f}, bracket [{lo:.4f}, "
          f"{hi:.4f}], points = {len(sw.verdicts)}")
    fig, ax = plt.subplots(figsize=(6, 3))
    colours = {"stable": "tab:green", "unstable": "tab:red", "failed": "tab:gray"}
    for v, verdict in sw.verdicts:
        ax.plot(v, 0, "o", color=colours[verdict])
    ax.axvline(sw.critical_value, color="k", lw=0.8)
    ax.set(xlabel="accel_scale", yticks=[], title="sweep verdicts (green stable, red "
           "unstable)")
    fig.tight_layout()
    fig.savefig(sub("sweep.png"), dpi=110)
    return {"frequencies_hz": f, "limit_full": lim_f, "limit_model2": lim_2,
            "peak_full": peak_f, "peak_model2": peak_2, "critical": sw.critical_value,
            "bracket": (lo, hi)}


if __name__ == "__main__":
    main(sys.argv[1:])
