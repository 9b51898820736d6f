#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A full shell model through a dynamic buckle, in seconds (issue 16 item 4): the seed's
# tube (models/tube.yaml) on a coarse 6 x 8 half mesh, the hub maneuver of seed Eq. (25)
# at 2.5 x its acceleration, 0-0.8 s, every other setting the default. The tip mass
# (55 kg against 0.85 kg of tube) loads the tube like a tip force, so the dynamic state
# must lose stability where the static path of the same mesh under a tip force has its
# limit point (corosub path, arc-length continuation: a second method, not the run):
#  - run: exit 0, t_end reached, `stable: false`; the tangent count 0 at every row before
#    instability_s and > 0 at the row after it;
#  - at instability_s the tip deflection within 2 % of the static limit point's, and the
#    hub torque (the root moment) within 3 % of P_lim (L + u_x) (measured 0.5 % and
#    1.0 %: the tube's own inertia, the Coriolis and centrifugal terms and the 1 ms rows);
#  - energy: |T + W - W_drive + D| <= 10 rtol max(T + W) at every row (measured 0.37 rtol),
#    while D (the post-critical damping's, docs/dynamics.md §4h) is > 100 times that bound
#    (leaving it out would fail).
# Usage: verify_full_buckle.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# col FILE NAME: the column number of NAME in a CSV header
col() { head -1 "$1" | tr ',' '\n' | grep -n -x "$2" | cut -d: -f1; }

mesh="--set n_circ=6 --set n_axial=8"
# the static limit point of the same mesh (the path stops past it, at 0.2 m)
"$exe" path models/tube.yaml $mesh --set max_deflection=0.2 -o "$tmp/path" 2> "$tmp/path.err" \
  || bad "path exit $?"
p="$tmp/path/path.csv"
lim=$(awk -F, -v l="$(col "$p" load_N)" -v d="$(col "$p" deflection_m)" -v x="$(col "$p" tip_ux_m)" \
  -v t="$(col "$p" point_type)" 'NR > 1 && $t == "limit_max" { print $l, $d, $x; exit }' "$p")
read -r P_lim d_lim ux_lim <<< "$lim"
[ -n "${P_lim:-}" ] && ok "static limit: P = $P_lim N at $d_lim m" || bad "no limit point on the path"

# the maneuver at 2.5 x with the full model, defaults otherwise
"$exe" run models/tube.yaml $mesh --set reduction=full --set accel_scale=2.5 \
  --set solver.t_end=0.8 --set outputs.vtu_interval=0 -o "$tmp/run" 2> "$tmp/err" \
  || bad "run exit $?"
s="$tmp/run/summary.json"; h="$tmp/run/history.csv"
[ "$(json "$s" stable)" = false ] && ok "stable: false" || bad "stable: $(json "$s" stable)"
[ "$(json "$s" t_end_reached)" = true ] && close "$(json "$s" t_reached_s)" 0.8 1e-12 \
  && ok "t_end reached" || bad "t_end not reached: $(json "$s" t_reached_s)"
ti=$(json "$s" instability_s)
grep -q "instability at t = " "$tmp/err" && ok "the verdict with its time on stderr" \
  || bad "no verdict line on stderr"

# the tangent count: 0 before the crossing, > 0 at the next row
cnt=$(awk -F, -v c="$(col "$h" tangent_unstable_count)" -v t="$ti" \
  'NR > 1 && $1 < t - 1e-9 && $c != 0 { bad++ } NR > 1 && $1 > t + 1e-9 && after == "" { after = $c }
   END { print bad + 0, after }' "$h")
read -r n_before n_after <<< "$cnt"
[ "$n_before" = 0 ] && [ "${n_after:-0}" -gt 0 ] && ok "count 0 before $ti s, $n_after after" \
  || bad "count: $n_before rows unstable before $ti s, $n_after after"

# the state at the crossing against the static limit point
at=$(awk -F, -v t="$ti" -v y="$(col "$h" tip_uy_m)" -v m="$(col "$h" hub_torque_Nm)" \
  'NR > 1 && $1 > t - 1e-9 { print ($y < 0 ? -$y : $y), ($m < 0 ? -$m : $m); exit }' "$h")
read -r d_dyn M_dyn <<< "$at"
M_lim=$(awk -v p="$P_lim" -v u="$ux_lim" 'BEGIN { printf "%.10g", p * (2.0 + u) }')
close "$d_dyn" "$d_lim" 0.02 && ok "tip deflection at $ti s: $d_dyn m (static limit $d_lim m)" \
  || bad "tip deflection at $ti s: $d_dyn m, static limit $d_lim m"
close "$M_dyn" "$M_lim" 0.03 && ok "root moment at $ti s: $M_dyn N m (static $M_lim N m)" \
  || bad "root moment at $ti s: $M_dyn N m, static P_lim (L + u_x) = $M_lim N m"

# the energy balance T + W - W_drive + D = 0 to the tolerance (rtol 1e-6 of models/tube.yaml)
en=$(awk -F, -v k="$(col "$h" kinetic_J)" -v w="$(col "$h" strain_J)" \
  -v e="$(col "$h" work_external_J)" -v d="$(col "$h" dissipated_J)" \
  'NR > 1 { b = $k + $w - $e + $d; if (b < 0) b = -b; if (b > m) m = b; if ($k + $w > E) E = $k + $w; D = $d }
   END { printf "%.6g %.6g %.6g %d", m, 10e-6 * E, D, (m <= 10e-6 * E && D > 100 * 10e-6 * E) }' "$h")
read -r e_max e_bound D_end e_ok <<< "$en"
[ "$e_ok" = 1 ] && ok "energy balance: max |T + W - W_drive + D| = $e_max J <= $e_bound J, D = $D_end J" \
  || bad "energy balance: max $e_max J, bound $e_bound J, D = $D_end J (must exceed 100 x bound)"
exit $fail
