#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Brazier's ovalization limit of the project's tube in pure bending (a moment
# on the tip cross-section, tests/cli/data/tube-bending.yaml), traced with
# `corosub path` (arc length through the limit point).
# Reference (Brazier 1927, Proc. R. Soc. A 116:104; the derivation is in
# ../shared/reference/benchmarks.md): for a long elastic tube
#   M_max = (2 sqrt 2 / 9) pi E r t^2 / sqrt(1 - nu^2) = 905.6 N m here,
# reached at the flattening zeta = (D0 - D)/D0 = 2/9.
# The rigid end sections restrain the ovalization near the ends, so a tube of
# finite length (L/R = 40) carries a little more: accept 1.00 <= M/M_B <= 1.08,
# and a flattening at the limit between 0.17 and 0.23.
# Measured (half tube, L = 2 m): 12x30 mesh 965.7 N m = 1.066 M_B, flattening
# 0.213; 16x40 928.4 N m = 1.025 M_B, 0.208 (converging towards M_B). A 4 m tube
# on 50 mm elements collapses early (845 N m, flattening 0.08 near the tip):
# the spurious collapse of long elements that DESIGN.md warns about.
set -u
exe=$1
n_circ=${2:-12}
n_axial=${3:-30}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" path tests/cli/data/tube-bending.yaml --set n_circ="$n_circ" --set n_axial="$n_axial" -o "$tmp/p" -q ||
  { echo "FAIL: path run"; exit 1; }
mb=$(awk 'BEGIN { pi = atan2(0, -1); E = 70e9; r = 0.05; t = 5e-4; nu = 0.3;
  printf "%.4f", 2 * sqrt(2) / 9 * pi * E * r * t * t / sqrt(1 - nu * nu) }')
# the limit point row of path.csv: load (the moment in N m) and ovalization
row=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["point_type"] == "limit_max" { print $col["load_N"], $col["ovalization"]; exit }' "$tmp/p/path.csv")
[ -n "$row" ] || { echo "FAIL: no limit point on the path"; exit 1; }
set -- $row
fail=0
if awk -v m="$1" -v b="$mb" 'BEGIN { r = m / b; exit !(r >= 1.0 && r <= 1.08) }'; then
  echo "ok: limit moment $1 N m vs Brazier $mb N m"
else
  echo "FAIL: limit moment $1 N m vs Brazier $mb N m (expected 1.00..1.08 of it)"; fail=1
fi
if awk -v o="$2" 'BEGIN { z = o < 0 ? -o : o; exit !(z >= 0.17 && z <= 0.23) }'; then
  echo "ok: flattening at the limit $2 vs Brazier 2/9"
else
  echo "FAIL: flattening at the limit $2 vs Brazier 2/9 (expected 0.17..0.23)"; fail=1
fi
exit $fail
