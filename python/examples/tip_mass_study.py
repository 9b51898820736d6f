#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A parameter study from Python: the critical acceleration scale of the tube's
maneuver (seed Eq. 25) over the tip mass, each point a threshold sweep with model 2 and
the tangent criterion (docs/sweep.md). The model-2 basis depends on the tip mass (it is
a point mass on an interface node), so each mass builds its own basis once (cached in
results/tube-reduce/ under its key). Figure critical_accel_scale.png and a CSV table go
to --out.

Defaults: the coarse 8 x 10 half tube and 3 masses (minutes on 2 cores, as CI runs it).
A lighter tip raises the threshold above the initial bracket [1, 1.5]: the sweep then
expands it (more points, each stable point a whole 3 s maneuver).

    PYTHONPATH=python python3 python/examples/tip_mass_study.py --masses 40 55 70 85
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import corosub  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TUBE = os.path.join(HERE, "..", "..", "models", "tube.yaml")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--masses", type=float, nargs="+", default=[55, 70, 85])
    ap.add_argument("--n-circ", type=int, default=8)
    ap.add_argument("--n-axial", type=int, default=10)
    ap.add_argument("--tol", type=float, default=0.05)
    ap.add_argument("--out", default="results/py-tip-mass")
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for mass in a.masses:
        m = corosub.Model(TUBE, verbosity=0, n_circ=a.n_circ, n_axial=a.n_axial,
                          reduction="model2", tip_mass=mass)
        sw = m.sweep(out=os.path.join(a.out, f"sweep-{mass:g}kg"), criterion="tangent",
                     tol=a.tol)
        lo, hi = sw.bracket
        rows.append((mass, sw.critical_value, lo, hi, len(sw.verdicts), sw["stop"]))
        print(f"tip_mass = {mass:g} kg: critical accel_scale = {sw.critical_value:.4f} "
              f"[{lo:.4f}, {hi:.4f}], points = {len(sw.verdicts)}, stop = {sw['stop']}")
        m.close()
    with open(os.path.join(a.out, "critical.csv"), "w", encoding="utf-8") as f:
        f.write("tip_mass_kg,critical_accel_scale,bracket_lo,bracket_hi,points,stop\n")
        for r in rows:
            f.write(",".join(f"{x:.17g}" if isinstance(x, float) else str(x) for x in r) + "\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    ms = [r[0] for r in rows]
    ax.plot(ms, [r[1] for r in rows], "o-", label="critical value")
    ax.fill_between(ms, [r[2] for r in rows], [r[3] for r in rows], alpha=0.3,
                    label="bracket")
    ax.set(xlabel="tip mass [kg]", ylabel="critical accel_scale",
           title=f"tube {a.n_circ}x{a.n_axial}, model 2: loss of stability of the maneuver")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "critical_accel_scale.png"), dpi=110)
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
