#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The same plate read from Gmsh (plate6x4.msh) and from an Abaqus/CalculiX deck
# (plate6x4.inp: other node and element numbers, other order) has the same natural
# frequencies: `corosub modes` on both, the six frequencies equal to 1e-9 (the orderings
# could differ, so the factorizations could round differently); as a plausibility
# check of the units and the section (not a verification: the plate is 1.5 times as
# long as wide, on a coarse mesh), the first is within 5 % of the clamped-free strip's
# 1.8751^2 sqrt(D / (rho t)) / (2 pi L^2). Usage: test_inp_frequencies.sh COROSUB_EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" modes tests/mesh/data/plate6x4.yaml -q -o "$tmp/msh" >/dev/null || exit 1
"$exe" modes tests/mesh/data/plate6x4-inp.yaml -q -o "$tmp/inp" >/dev/null || exit 1
awk -F, '
  FNR == 1 { for (i = 1; i <= NF; i++) if ($i == "frequency_hz") col = i; next }
  FNR == NR { f[FNR] = $col; n = FNR; next }
  { g = $col; d = (g - f[FNR]) / f[FNR]; if (d < 0) d = -d; if (d > worst) worst = d; m++ }
  END {
    E = 210e9; nu = 0.3; rho = 7850; t = 0.01; L = 0.6; pi = 3.14159265358979
    D = E * t^3 / (12 * (1 - nu^2)); strip = 1.8751^2 * sqrt(D / (rho * t)) / (2 * pi * L^2)
    printf "test_inp_frequencies: %d modes, largest relative difference .inp vs .msh %.2e; " \
           "f1 = %.6g Hz, clamped-free strip %.6g Hz (%+.2f %%)\n", m, worst, f[2], strip,
           100 * (f[2] / strip - 1)
    r = f[2] / strip - 1; if (r < 0) r = -r
    exit !(m == 6 && n == 7 && worst <= 1e-9 && r < 0.05)
  }' "$tmp/msh/modes.csv" "$tmp/inp/modes.csv"
