#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `corosub buckle` against two classical results for the project's tube
# (R = 0.05 m, t = 0.5 mm, aluminium E = 70 GPa, nu = 0.3):
#  - Euler buckling of the 2 m cantilever tube under an axial tip force,
#    P = pi^2 EI / (4 L^2) (Timoshenko & Gere); the shell is slightly softer
#    (shear): expect -2 % < error < 0.5 %.
#  - local buckling of a short tube (L = 50 mm, elements of 2 mm, about four
#    per buckle half-wave 1.72 sqrt(R t)) under axial compression, classical
#    stress sigma = E t / (R sqrt(3 (1 - nu^2))) (Timoshenko & Gere;
#    ../shared/reference/benchmarks.md); clamped rigid ends raise it slightly:
#    expect 0 < error < 6 %.
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
first() { awk -F, 'NR == 2 { print $3 }' "$1"; }
in_range() { # value ref lo hi what
  if awk -v g="$1" -v w="$2" -v lo="$3" -v hi="$4" 'BEGIN { e = (g - w) / w; exit !(e >= lo && e <= hi) }'; then
    echo "ok: $5: $1 vs $2"
  else
    echo "FAIL: $5: $1 vs $2 (relative error outside [$3, $4])"; fail=1
  fi
}
model=tests/cli/data/tube-axial.yaml
euler=$(awk 'BEGIN { pi = atan2(0, -1); R = 0.05; t = 5e-4; L = 2; E = 70e9;
  I = pi * R * t * (R * R + t * t / 4); printf "%.3f", pi * pi * E * I / (4 * L * L) }')
"$exe" buckle "$model" -o "$tmp/e" -q || { echo "FAIL: buckle run"; exit 1; }
in_range "$(first "$tmp/e/buckling.csv")" "$euler" -0.02 0.005 "Euler load of the cantilever tube"
classical=$(awk 'BEGIN { pi = atan2(0, -1); R = 0.05; t = 5e-4; E = 70e9; nu = 0.3;
  printf "%.3f", E * t / (R * sqrt(3 * (1 - nu * nu))) * 2 * pi * R * t }')
"$exe" buckle "$model" --set length=0.05 --set n_axial=25 --set n_circ=80 -o "$tmp/c" -q || { echo "FAIL: buckle run"; exit 1; }
in_range "$(first "$tmp/c/buckling.csv")" "$classical" 0 0.06 "axial buckling load of a short tube vs classical"
exit $fail
