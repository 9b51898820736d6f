#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Determinism of path and run: two serial runs give byte-identical tables and summaries
# (summary lines of wall-clock times excepted). Usage: test_determinism_studies.sh COROSUB_EXE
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
same "$tmp/path-a/path.csv" "$tmp/path-b/path.csv"
same "$tmp/path-a/state_C.bin" "$tmp/path-b/state_C.bin"
same "$tmp/path-a/summary.json" "$tmp/path-b/summary.json" "$wall"
same "$tmp/run-a/history.csv" "$tmp/run-b/history.csv"
same "$tmp/run-a/summary.json" "$tmp/run-b/summary.json" "$wall"
exit $fail
