#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `corosub modes` on the project's tube (R = 0.05 m, t = 0.5 mm, L = 2 m, aluminium)
# against beam theory:
#  - plain cantilever (tip_mass = 0): Euler-Bernoulli f1 = (1.8751^2 / 2 pi L^2) sqrt(EI / rho A)
#    (Thomson, Theory of Vibration, App. D), I = pi R t (R^2 + t^2/4), A = 2 pi R t.
#    Shear and ovalization make the shell slightly softer: expect -1 % < error < 0.
#  - with the 55 kg tip mass: Rayleigh's cantilever with end mass,
#    omega^2 = 3 EI / (L^3 (M + 0.2357 m_beam))  (within 1 %).
#  - full tube: the two bending modes of the first pair are degenerate (axisymmetry).
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
col() { awk -F, -v m="$2" -v c="$3" 'NR > 1 && $2 == m { print $c }' "$1"; }
check_close() { # got want reltol what
  if awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { e = (g - w) / w; exit !(e <= t && e >= -t) }'; then
    echo "ok: $4: $1 vs $2"
  else
    echo "FAIL: $4: $1 vs $2 (tolerance $3)"; fail=1
  fi
}
ref=$(awk 'BEGIN { pi = atan2(0, -1); R = 0.05; t = 5e-4; L = 2; E = 70e9; rho = 2700;
  I = pi * R * t * (R * R + t * t / 4); A = 2 * pi * R * t;
  printf "%.6f", 1.8751^2 / (2 * pi * L * L) * sqrt(E * I / (rho * A)) }')
"$exe" modes models/tube.yaml --set tip_mass=0 -o "$tmp/a" -q || { echo "FAIL: modes run"; exit 1; }
f1=$(col "$tmp/a/modes.csv" 1 3)
check_close "$f1" "$ref" 0.01 "cantilever tube f1 vs Euler-Bernoulli"
awk -v g="$f1" -v w="$ref" 'BEGIN { exit !(g < w) }' && echo "ok: shell is softer than Euler-Bernoulli" || { echo "FAIL: f1 above Euler-Bernoulli"; fail=1; }
grep -q '"frequencies_hz": \[' "$tmp/a/summary.json" && echo "ok: summary has frequencies_hz" || { echo "FAIL: summary"; fail=1; }
[ "$(col "$tmp/a/modes.csv" 1 5)" = bending_xy ] && echo "ok: mode 1 is bending in x-y" || { echo "FAIL: mode 1 class"; fail=1; }

ref_mass=$(awk 'BEGIN { pi = atan2(0, -1); R = 0.05; t = 5e-4; L = 2; E = 70e9; rho = 2700; M = 55;
  I = pi * R * t * (R * R + t * t / 4); m = 2 * pi * R * t * L * rho;
  printf "%.6f", sqrt(3 * E * I / (L^3 * (M + 0.2357 * m))) / (2 * pi) }')
"$exe" modes models/tube.yaml -o "$tmp/b" -q || { echo "FAIL: modes run"; exit 1; }
check_close "$(col "$tmp/b/modes.csv" 1 3)" "$ref_mass" 0.01 "tube with 55 kg tip mass vs Rayleigh"

"$exe" modes models/tube.yaml --set symmetry=full --set n_circ=32 --set n_axial=40 --set tip_mass=0 -o "$tmp/c" -q || { echo "FAIL: full modes"; exit 1; }
check_close "$(col "$tmp/c/modes.csv" 1 3)" "$(col "$tmp/c/modes.csv" 2 3)" 1e-6 "full tube: degenerate bending pair"
check_close "$(col "$tmp/c/modes.csv" 1 3)" "$ref" 0.01 "full tube f1 vs Euler-Bernoulli"
exit $fail
