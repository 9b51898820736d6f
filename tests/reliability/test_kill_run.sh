#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Interruption of `corosub run`: Ctrl-C (checkpoint), resume with --checkpoint-every, kill -9
# after a row checkpoint, resume again from it;
# the history must match an uninterrupted run. Usage: test_kill_run.sh COROSUB_EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib_kill.sh"
# the spin-up beam with 40 elements: about 1-4 s of wall time, long enough to interrupt
base=(models/spinup-beam.yaml --set n_axial=40)
args=("${base[@]}" -q)

"$exe" run "${args[@]}" -o "$tmp/ref" >"$tmp/ref.out" 2>&1 || { cat "$tmp/ref.out"; exit 1; }

# 1. Ctrl-C when about a fifth of the history is written: the run checkpoints and stops
"$exe" run "${args[@]}" -o "$tmp/int" >"$tmp/a.out" 2>&1 &
pid=$!
part="$tmp/int/history.csv.partial"
wait_for $pid 50 size_gt "$part" 80000
case $? in 1) say_fail "run ended before it could be interrupted"; exit 1;; 2) say_fail "timeout"; exit 1;; esac
kill -INT $pid
wait $pid
st=$?
[ $st -eq 130 ] || { say_fail "run stopped by SIGINT exited $st (expected 130)"; cat "$tmp/a.out"; }
[ -s "$tmp/int/checkpoint.bin" ] || { say_fail "no checkpoint.bin after SIGINT"; exit 1; }
check_interrupted_folder "$tmp/int" history.csv t_end_reached
t_ck=$(json_value "$tmp/int/summary.json" stopped_at_s)
echo "ok: SIGINT stop at t = $t_ck s, $(flines "$part") rows kept as history.csv.partial"

# 2. resume with a checkpoint every 200 output rows (2 s of model time), then kill -9 once
#    a checkpoint newer than the SIGINT one exists and the history has grown past it
touch -r "$tmp/int/checkpoint.bin" "$tmp/ck.sigint"
"$exe" run "${args[@]}" --resume --checkpoint-every 200 -o "$tmp/int" >"$tmp/b.out" 2>&1 &
pid=$!
newer_ckpt() { [ "$tmp/int/checkpoint.bin" -nt "$tmp/ck.sigint" ] && size_gt "$part" 250000; }
wait_for $pid 50 newer_ckpt
case $? in 1) say_fail "resumed run ended before it could be killed"; cat "$tmp/b.out"; exit 1;;
           2) say_fail "timeout"; exit 1;; esac
kill_hard $pid
check_interrupted_folder "$tmp/int" history.csv t_end_reached
echo "ok: kill -9 with $(flines "$part") rows in history.csv.partial, no history.csv, a row checkpoint"

# 3. resume again: runs from the last row checkpoint (not the SIGINT one) to the end
if ! "$exe" run "${base[@]}" --resume -o "$tmp/int" >"$tmp/c.out" 2>&1; then
  say_fail "second --resume failed"; cat "$tmp/c.out"; exit 1
fi
t_res=$(sed -n 's/^run: resume = .*, t = \([0-9.e+-]*\) s$/\1/p' "$tmp/c.out" | head -1)
[ -n "$t_res" ] || say_fail "no 'run: resume = ..., t = ...' line"
# checkpoints every 200 rows of 0.01 s after the SIGINT stop: t_res = t_ck + 2 s x k, k >= 1
awk -v a="$t_res" -v b="$t_ck" 'BEGIN { k = (a - b) / 2; d = k - int(k + 0.5); if (d < 0) d = -d;
  exit !(k > 0.5 && d < 1e-6) }' || say_fail "resumed at t = $t_res s, not t_ck + k x 2 s (t_ck = $t_ck)"
echo "ok: resumed from the row checkpoint at t = $t_res s (SIGINT stop at $t_ck s)"
[ -e "$part" ] && say_fail "history.csv.partial left after a complete run"
[ "$(json_value "$tmp/int/summary.json" t_end_reached)" = true ] || say_fail "t_end_reached != true"

# the histories at common times: same times, tip and hub values to the integrator's
# tolerance (rtol 1e-6: a restart changes IDA's step sequence, not the solution)
nr=$(flines "$tmp/ref/history.csv"); ni=$(flines "$tmp/int/history.csv")
[ "$nr" -eq "$ni" ] || say_fail "history rows: $ni resumed vs $nr uninterrupted"
cmp=$(paste -d, "$tmp/ref/history.csv" "$tmp/int/history.csv" | awk -F, '
  NR == 1 { n = NF / 2; next }
  { if ($1 != $(1 + n)) bad++;
    for (c = 2; c <= 11; c++) { d = $c - $(c + n); if (d < 0) d = -d;
      a = $c < 0 ? -$c : $c; if (a > amax[c]) amax[c] = a; if (d > dmax[c]) dmax[c] = d } }
  END { worst = 0; for (c = 2; c <= 11; c++) if (amax[c] > 0 && dmax[c] / amax[c] > worst) {
          worst = dmax[c] / amax[c]; wc = c }
        printf "%d %.3g %d\n", bad, worst, wc }')
set -- $cmp
[ "$1" -eq 0 ] || say_fail "$1 rows with different times"
echo "largest difference / largest value over columns 2-11: $2 (column $3)"
awk -v w="$2" 'BEGIN { exit !(w < 5e-4) }' || say_fail "resumed history differs by $2 (> 5e-4) of the column's range"
for k in tip_displacement_max_m tip_displacement_magnitude_max_m hub_torque_max_Nm t_reached_s; do
  a=$(json_value "$tmp/ref/summary.json" $k); b=$(json_value "$tmp/int/summary.json" $k)
  if close_rel "$a" "$b" 1e-4 0; then echo "ok: $k $b (uninterrupted $a)"
  else say_fail "$k: resumed $b vs uninterrupted $a"; fi
done
# 4. the cost of a resume: the checkpoint carries IDA's step history (order, step sizes,
#    divided differences) and the iteration matrix (format 4: the states of its pivots'
#    factorization and of its last set-up), so the resumed part takes the steps the
#    uninterrupted run takes. The 4 x 6 tube to 3 s (where a restart at order 1 took
#    15 432 steps, 3 558 error-test failures and 7 138 Jacobians against the uninterrupted
#    6 583, 558 and 1 132, its peak off by 5.6e-5 of itself; format 3, with the history
#    but a new matrix at the resume: 6 532, 553, 1 129, peak off by 1.4e-7; format 4: the
#    same counts and peak as uninterrupted)
tube=(models/tube.yaml --set n_circ=4 --set n_axial=6 --set solver.t_end=3 -q)
"$exe" run "${tube[@]}" -o "$tmp/tref" >"$tmp/tref.out" 2>&1 || { say_fail "tube run"; cat "$tmp/tref.out"; }
"$exe" run "${tube[@]}" --checkpoint-every 1000 -o "$tmp/tint" >"$tmp/ta.out" 2>&1 &
pid=$!
has_ckpt() { [ -s "$tmp/tint/checkpoint.bin" ]; }
wait_for $pid 100 has_ckpt
kill_hard $pid
"$exe" run "${tube[@]}" --resume -o "$tmp/tint" >"$tmp/tb.out" 2>&1 || { say_fail "tube resume"; cat "$tmp/tb.out"; }
for k in steps error_test_fails jacobian_evals residual_evals; do
  a=$(json_value "$tmp/tref/summary.json" $k); b=$(json_value "$tmp/tint/summary.json" $k)
  if close_rel "$a" "$b" 0 1; then echo "ok: tube resumed: $k $b (uninterrupted $a)"
  else say_fail "tube resumed: $k $b vs uninterrupted $a (expected within 1)"; fi
done
a=$(json_value "$tmp/tref/summary.json" tip_displacement_max_m); b=$(json_value "$tmp/tint/summary.json" tip_displacement_max_m)
close_rel "$a" "$b" 1e-9 0 && echo "ok: tube resumed: peak $b (uninterrupted $a)" ||
  say_fail "tube resumed: peak $b vs uninterrupted $a (expected within 1e-9)"
[ $fail -eq 0 ] && echo "ok: run interrupted twice gives the uninterrupted history"
exit $fail
