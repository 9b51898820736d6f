#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Determinism of path, run and sweep: two runs give byte-identical tables and summaries
# (wall-clock times excepted); a sweep with 1 and with 2 workers gives the same files. Usage: test_determinism_studies.sh COROSUB_EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
# wall-clock fields of summary.json, the only ones allowed to differ (no CSV has one)
wall='"(time_s|wall_time_s|setup_s|integration_wall_s)":'
same() { # same FILE_A FILE_B [filter regex]
  if [ ! -s "$1" ]; then echo "FAIL: $1 missing or empty"; fail=1; return; fi
  if [ -n "${3:-}" ]; then
    grep -Ev "$3" "$1" >"$1.f"; grep -Ev "$3" "$2" >"$2.f"; set -- "$1.f" "$2.f"
  fi
  if cmp -s "$1" "$2"; then echo "ok: ${1#$tmp/} identical ($(wc -c <"$1") bytes)"
  else echo "FAIL: ${1#$tmp/} differs between two runs"; diff "$1" "$2" | head; fail=1; fi
}
for run in a b; do
  "$exe" path models/tube.yaml --set n_circ=8 --set n_axial=10 -q -o "$tmp/path-$run" \
    >"$tmp/p$run.out" 2>&1 || { echo "FAIL: path $run"; cat "$tmp/p$run.out"; exit 1; }
  "$exe" run models/spinup-beam.yaml -q -o "$tmp/run-$run" \
    >"$tmp/r$run.out" 2>&1 || { echo "FAIL: run $run"; cat "$tmp/r$run.out"; exit 1; }
done
# sweep: serial (a) and 2 workers (b) on the spin-up beam (tests/sweep), 11 points
for run in a b; do
  w=1; [ $run = b ] && w=2
  "$exe" sweep tests/sweep/spinup-short.yaml --set sweep.param=omega_s --set sweep.lo=2 \
    --set sweep.hi=10 --set sweep.criterion=tip --set sweep.bound=0.04 --set sweep.tol=0.25 --set sweep.workers=$w -q \
    -o "$tmp/sweep-$run" >"$tmp/s$run.out" 2>&1 || { echo "FAIL: sweep $run"; cat "$tmp/s$run.out"; exit 1; }
  cut -d, -f1-7,9 "$tmp/sweep-$run/sweep.csv" >"$tmp/sweep-$run/sweep-nowall.csv" # 8: wall_time_s
done
same "$tmp/path-a/path.csv" "$tmp/path-b/path.csv"
same "$tmp/path-a/state_C.bin" "$tmp/path-b/state_C.bin"
same "$tmp/path-a/summary.json" "$tmp/path-b/summary.json" "$wall"
same "$tmp/run-a/history.csv" "$tmp/run-b/history.csv"
same "$tmp/run-a/summary.json" "$tmp/run-b/summary.json" "$wall"
same "$tmp/sweep-a/sweep-nowall.csv" "$tmp/sweep-b/sweep-nowall.csv"
same "$tmp/sweep-a/summary.json" "$tmp/sweep-b/summary.json" '"(wall_time_s|workers)":'
np=0
for h in "$tmp"/sweep-a/points/*/history.csv; do
  k=${h#$tmp/sweep-a/points/}; k=${k%%/*}
  cmp -s "$h" "$tmp/sweep-b/points/$k/history.csv" || { echo "FAIL: point $k history differs"; fail=1; }
  np=$((np + 1))
done
[ $np -ge 11 ] || { echo "FAIL: only $np point histories"; fail=1; }
echo "ok: $np sweep point histories identical, 1 vs 2 workers"
exit $fail
