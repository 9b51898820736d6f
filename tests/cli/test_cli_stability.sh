#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `stable` of corosub run and the default criterion of corosub sweep (docs/dynamics.md §4g)
# on the asymmetric shaft spun up about its own axis (tests/sweep/axial-shaft.yaml): the
# straight state loses stability when the rate passes the lower bending frequency
# ω_1 = 1.8751² √(EI_1/(ρA L⁴)) = 3.79773 rad/s (Euler–Bernoulli, analytic); the time
# follows from the spin-up law ω(t) = ω_s (t − t_s/2π sin(2πt/t_s))/t_s.
# Usage: test_cli_stability.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# the time the rate reaches ω_1 (× $3) for the final rate $1 and spin-up time $2 (bisection)
t_cross() { # [$3: a multiple of ω_1]
  awk -v ws="$1" -v ts="$2" -v f="${3:-1}" 'BEGIN { pi = atan2(0, -1); w1 = f * 1.875104068711961^2 * sqrt(1.4e4 / 1.2e4);
    a = 0; b = ts; for (i = 0; i < 100; i++) { c = (a + b) / 2;
      if (ws * (c - ts / (2 * pi) * sin(2 * pi * c / ts)) / ts < w1) a = c; else b = c }
    printf "%.9f", (a + b) / 2 }'
}

shaft_r=tests/dyn/shaft-reduced.yaml       # model 1 of the shaft, λ_1 as IDA root function
shaft_f=tests/sweep/axial-shaft.yaml       # the full beam model, det sign at output rows
want=$(t_cross 6 3)

# 1. reduced, ω_s = 6: unstable from the crossing on
"$exe" run $shaft_r --set omega_s=6 -o "$tmp/r6" >"$tmp/out" 2>"$tmp/err" || bad "run reduced ω_s 6 exit $?"
s=$(json "$tmp/r6/summary.json" stable); ti=$(json "$tmp/r6/summary.json" instability_s)
[ "$s" = false ] && ok "reduced ω_s 6: stable false" || bad "reduced ω_s 6: stable $s"
# the root of λ_1 on a 10-element model 1: the discretization's 1e-4 against the analytic time
close "$ti" "$want" 2e-4 && ok "reduced ω_s 6: instability_s $ti (analytic $want)" \
  || bad "reduced ω_s 6: instability_s $ti, analytic $want"
grep -q "run: stable = false (tangent criterion): instability at t = " "$tmp/err" \
  && ok "reduced: the verdict with its time on stderr" || bad "reduced: no verdict line"
[ "$(json "$tmp/r6/summary.json" stable_criterion)" = '"tangent"' ] && ok "criterion named" \
  || bad "stable_criterion not tangent"
# the tip criterion (an option) judges the same run stable: the tip stays near the axis
"$exe" run $shaft_r --set omega_s=6 --set run.stability=tip -o "$tmp/r6t" >/dev/null 2>&1
[ "$(json "$tmp/r6t/summary.json" stable)" = true ] && ok "tip criterion: stable true" \
  || bad "tip criterion: stable $(json "$tmp/r6t/summary.json" stable)"

# 2. reduced, ω_s = 3.5 < ω_1: stable
"$exe" run $shaft_r --set omega_s=3.5 -o "$tmp/r35" >/dev/null 2>&1 || bad "run reduced ω_s 3.5"
[ "$(json "$tmp/r35/summary.json" stable)" = true ] && ok "reduced ω_s 3.5: stable true" \
  || bad "reduced ω_s 3.5: stable $(json "$tmp/r35/summary.json" stable)"

# 3. full model, ω_s = 6: the det sign flips between the output rows (every 0.05 s) around
# the analytic time; the verdict names the last stable row before it
"$exe" run $shaft_f --set omega_s=6 --set t_s=3 --set t_hold=0 -o "$tmp/f6" >/dev/null 2>&1 \
  || bad "run full ω_s 6"
s=$(json "$tmp/f6/summary.json" stable); ti=$(json "$tmp/f6/summary.json" instability_s)
[ "$s" = false ] && ok "full ω_s 6: stable false" || bad "full ω_s 6: stable $s"
awk -v t="$ti" -v w="$want" 'BEGIN { exit !(t <= w && t > w - 0.0501) }' \
  && ok "full ω_s 6: instability_s $ti, the row before $want" || bad "full: instability_s $ti vs $want"
# past ω_2 = √2 ω_1 (EI_2 = 2 EI_1; ω_s = 6 > 5.371) both planes are unstable: the det
# sign is +1 again, the count of negative eigenvalues (LDLᵀ inertia) is 2 and keeps the
# state unstable to t_end; the reduced model counts the same 2 from its λ
lg=$(json "$tmp/f6/summary.json" tangent_unstable_longest_s)
cm=$(json "$tmp/f6/summary.json" tangent_unstable_count_max)
ce=$(json "$tmp/f6/summary.json" tangent_unstable_count)
awk -v l="$lg" -v t="$ti" 'BEGIN { exit !(l >= 3 - t - 1e-9) }' && [ "$cm" = 2 ] && [ "$ce" = 2 ] \
  && ok "full ω_s 6: unstable to t_end past ω_2 (longest $lg s, 2 negative eigenvalues)" \
  || bad "full ω_s 6: longest $lg s, count $ce (max $cm): expected unstable from $ti to 3 s, 2"
[ "$(json "$tmp/r6/summary.json" tangent_unstable_count)" = 2 ] && ok "reduced ω_s 6: count 2" \
  || bad "reduced ω_s 6: count $(json "$tmp/r6/summary.json" tangent_unstable_count), expected 2"
# history.csv's count at every row against the analytic crossings ω = ω_1 and ω = √2 ω_1
# (rows within 0.02 s of them not judged: the beam's discretization and the det grid)
want2=$(t_cross 6 3 1.4142135623730951)
awk -F, -v t1="$want" -v t2="$want2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "tangent_unstable_count") c = i; next }
  { w = $1 < t1 - 0.02 ? 0 : $1 > t1 + 0.02 && $1 < t2 - 0.02 ? 1 : $1 > t2 + 0.02 ? 2 : -1 }
  c && w >= 0 && $c != w { bad = 1 } c && w >= 0 { n++ } END { exit !(c && !bad && n > 50) }' \
  "$tmp/f6/history.csv" && ok "full ω_s 6: history.csv count 0, 1, 2 between the analytic crossings ($want, $want2 s)" \
  || bad "full ω_s 6: history.csv count vs the analytic crossings $want, $want2 s"
"$exe" run $shaft_f --set omega_s=3.5 --set t_s=3 --set t_hold=0 -o "$tmp/f35" >/dev/null 2>&1
[ "$(json "$tmp/f35/summary.json" stable)" = true ] && ok "full ω_s 3.5: stable true" \
  || bad "full ω_s 3.5: stable $(json "$tmp/f35/summary.json" stable)"
[ "$(json "$tmp/f35/summary.json" tangent_unstable_count_max)" = 0 ] && ok "full ω_s 3.5: count 0" \
  || bad "full ω_s 3.5: count max $(json "$tmp/f35/summary.json" tangent_unstable_count_max)"

# 4. bad criterion: input error
"$exe" run $shaft_r --set run.stability=wobble -o "$tmp/bad" >/dev/null 2>"$tmp/err"
[ $? = 2 ] && grep -q "expected tangent, tip or energy" "$tmp/err" && ok "unknown run.stability refused" \
  || bad "unknown run.stability not refused"

# 5. the default sweep (tangent criterion, the run's dwell 0.001 s) on the reduced shaft:
# the critical ω_s makes the rate reach ω_1 at t_end − dwell: ω_1 / (ω(2.999 s)/ω_s)
crit=$(awk 'BEGIN { pi = atan2(0, -1); w1 = 1.875104068711961^2 * sqrt(1.4e4 / 1.2e4);
  t = 2.999; printf "%.6f", w1 / ((t - 3 / (2 * pi) * sin(2 * pi * t / 3)) / 3) }')
"$exe" sweep $shaft_r --set sweep.param=omega_s --set sweep.lo=3.7 --set sweep.hi=3.9 \
  --set sweep.tol=0.1 --set sweep.workers=1 -o "$tmp/sw" >"$tmp/out" 2>"$tmp/err" || bad "sweep exit $?"
lo=$(json "$tmp/sw/summary.json" bracket_lo); hi=$(json "$tmp/sw/summary.json" bracket_hi)
awk -v a="$lo" -v b="$hi" -v c="$crit" 'BEGIN { exit !(a < c && c <= b && b - a <= 0.1 + 1e-9) }' \
  && ok "sweep: bracket [$lo, $hi] holds the analytic $crit" || bad "sweep: [$lo, $hi] vs $crit"
grep -q "sweep: point = 0, value = 3.7, started" "$tmp/err" && ok "sweep: a point's start printed" \
  || bad "sweep: no start line"
grep -q "sweep: point = 0, value = 3.7, verdict = stable.*wall_time_s" "$tmp/err" \
  && ok "sweep: a point's end printed" || bad "sweep: no end line"
grep -q "criterion = tangent" "$tmp/err" && ok "sweep: default criterion tangent" \
  || bad "sweep: default criterion not tangent"
exit $fail
