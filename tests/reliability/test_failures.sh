#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Solver failures through the program: exit code 1, where and why in the message, results so
# far kept as .partial, summary not complete. Usage: test_failures.sh COROSUB_EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib_kill.sh"
# expect_words FILE WORDS...: every word (fixed string) appears in FILE
expect_words() {
  local f=$1; shift
  for w in "$@"; do grep -qF -- "$w" "$f" || say_fail "message lacks '$w': $(grep -i error "$f" | head -2)"; done
  grep -qE "Sanitizer|runtime error|Segmentation|Aborted|core dumped" "$f" && say_fail "crash report in $f"
  return 0
}

# 1. IDA gives up: 5 steps per output interval (tests/reliability/fail/run-max-steps.yaml)
"$exe" run tests/reliability/fail/run-max-steps.yaml -q -o "$tmp/r" >"$tmp/r.out" 2>&1
st=$?
[ $st -eq 1 ] || say_fail "run with max_steps 5 exited $st (expected 1)"
expect_words "$tmp/r.out" "IDASolve failed at t = " "step size" "IDA_TOO_MUCH_WORK" \
  "mxstep steps taken before reaching tout" "results written so far are in"
check_interrupted_folder "$tmp/r" history.csv t_end_reached
[ "$(flines "$tmp/r/history.csv.partial")" -ge 2 ] || say_fail "history.csv.partial has no row"
grep -q '"error": "dyn: IDASolve failed at t = ' "$tmp/r/summary.json" ||
  say_fail "summary.json of the failed run has no error entry"
echo "ok: run failure: $(grep -F 'error:' "$tmp/r.out" | cut -c1-110)..."

# 1b. a residual that becomes non-finite (tests/reliability/fail/run-nan-motion.yaml: a
#     tabulated hub acceleration ramping to 1e308 rad/s^2 after t = 1 s, finite so the model
#     is valid): every state past t = 1 s is refused as recoverable (IDA cuts the step), and
#     only when IDA cannot get on does the run fail with where and why
"$exe" run tests/reliability/fail/run-nan-motion.yaml -q -o "$tmp/n" >"$tmp/n.out" 2>&1
st=$?
[ $st -eq 1 ] || say_fail "run with an overflowing drive exited $st (expected 1)"
expect_words "$tmp/n.out" "IDASolve failed at t = 1 s" "step size" \
  "after a callback reported: recoverable failure" "results written so far are in"
check_interrupted_folder "$tmp/n" history.csv t_end_reached
refused=$(json_value "$tmp/n/summary.json" refused_states)
[ "${refused:-0}" -gt 0 ] || say_fail "no refused (recoverable) states counted before the failure"
t_ok=$(json_value "$tmp/n/summary.json" t_reached_s)
awk -v t="$t_ok" 'BEGIN { exit !(t >= 0.95 && t <= 1.0) }' || say_fail "t_reached_s = $t_ok, expected the last row before 1 s"
grep -q '"error": "dyn: IDASolve failed at t = 1 s' "$tmp/n/summary.json" || say_fail "no error entry"
echo "ok: non-finite residual: $refused states refused (recoverable) first, then: $(grep -F 'error:' "$tmp/n.out" | cut -c1-120)..."

# 1c. path: every arc-length step fixed at arc_min (tests/reliability/fail/path-arc-min.yaml)
#     must stop at the first step that needs a cut (src/study/path.c passes
#     solver.path.arc_min to the path room as ds_min = arc_min x lambda_ref), exit 1 with
#     where and why, the points so far kept and the reason in summary.json's "error"
"$exe" path tests/reliability/fail/path-arc-min.yaml -q -o "$tmp/p" >"$tmp/p.out" 2>&1
st=$?
[ $st -eq 1 ] || say_fail "path with fixed arc steps exited $st (expected 1)"
expect_words "$tmp/p.out" "failed below the smallest arc length" "lambda = " "load = " \
  "last solver message" "results written so far are in"
check_interrupted_folder "$tmp/p" path.csv complete
[ "$(flines "$tmp/p/path.csv.partial")" -ge 2 ] || say_fail "path.csv.partial has no point"
grep -q '"error": "path: the step after point' "$tmp/p/summary.json" ||
  say_fail "the path summary.json of a failed path has no error entry"
echo "ok: path failure: $(grep -F 'error:' "$tmp/p.out" | cut -c1-140)..."

# 2. --resume where there is no checkpoint yet (stopped before the first one): the study
#    starts from the beginning, with a notice naming the file, and completes
for verb in path run; do
  model=(models/spinup-beam.yaml --set n_axial=10 --set solver.t_end=0.5)
  [ $verb = path ] && model=(models/tube.yaml --set n_circ=8 --set n_axial=10 --set max_deflection=0.02)
  mkdir -p "$tmp/empty-$verb"
  "$exe" $verb "${model[@]}" --resume -o "$tmp/empty-$verb" >"$tmp/e$verb.out" 2>&1
  st=$?
  [ $st -eq 0 ] || say_fail "$verb --resume without a checkpoint exited $st (expected 0)"
  ck=path.ckpt; [ $verb = run ] && ck=checkpoint.bin
  expect_words "$tmp/e$verb.out" "$ck" "starting from the beginning"
  done_key=complete; [ $verb = run ] && done_key=t_end_reached
  [ "$(json_value "$tmp/empty-$verb/summary.json" $done_key)" = true ] ||
    say_fail "$verb: the study resumed without a checkpoint did not complete"
  echo "ok: $verb --resume, no checkpoint: $(grep -F 'notice' "$tmp/e$verb.out" | head -1 | cut -c1-120)"
done
exit $fail
