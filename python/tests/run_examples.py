#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs python/examples/ on their small default meshes (ctest test_python_examples) in a
temporary folder, with coarser sweep tolerances (0.05) and two tip masses (70, 85 kg:
thresholds inside the initial bracket) to keep CI short, and checks what they claim: the figures are PNG files, model 2's
maneuver follows the full model's (the seed's Fig. 8: within 2 % of the peak; measured
-0.10 % on 8 x 10, -0.45 % on 20 x 40 in the README), the sweep's critical value lies in
its bracket, and a heavier tip mass lowers the critical acceleration scale (the inertia
load of the tip grows with the mass at a given hub acceleration)."""
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples"))
sys.path.insert(0, os.path.join(HERE, ".."))

import tip_mass_study  # noqa: E402
import tube_study  # noqa: E402


def png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10000


def main():
    failed = []

    def check(ok, what):
        print(f"examples: {what} = {'ok' if ok else 'FAILED'}")
        if not ok:
            failed.append(what)

    with tempfile.TemporaryDirectory(prefix="corosub-examples-") as tmp:
        os.chdir(tmp)
        r = tube_study.main(["--out", "tube", "--sweep-tol", "0.05"])
        for fig in ("modes.png", "path.png", "maneuver.png", "sweep.png"):
            check(png(os.path.join("tube", fig)), f"tube_study {fig}")
        f = r["frequencies_hz"]
        check(all(a <= b for a, b in zip(f, f[1:])), "tube_study frequencies ascending")
        rel = abs(r["peak_model2"] - r["peak_full"]) / r["peak_full"]
        check(rel < 0.02, f"tube_study model 2 peak within 2 % of full ({100 * rel:.2f} %)")
        lo, hi = r["bracket"]
        check(lo < r["critical"] <= hi, "tube_study critical value in its bracket")
        rows = tip_mass_study.main(["--out", "tip", "--masses", "70", "85"])
        check(png(os.path.join("tip", "critical_accel_scale.png")), "tip_mass_study figure")
        crit = [row[1] for row in rows]
        check(all(a > b for a, b in zip(crit, crit[1:])),
              f"tip_mass_study critical value falls with the tip mass {crit}")
    print(f"examples: failed = {len(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
