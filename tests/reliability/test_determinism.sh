#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Determinism: the same model run twice gives byte-identical summary.json and modes.csv.
# Usage: test_determinism.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
for run in a b; do
  if ! "$exe" modes models/tube.yaml --set n_circ=8 --set n_axial=8 -q -o "$tmp/$run" \
       >"$tmp/$run.out" 2>"$tmp/$run.err"; then
    echo "FAIL: run $run exited non-zero"; cat "$tmp/$run.err"; exit 1
  fi
done
for f in summary.json modes.csv; do
  if [ ! -s "$tmp/a/$f" ]; then echo "FAIL: $f missing or empty"; fail=1; continue; fi
  if cmp -s "$tmp/a/$f" "$tmp/b/$f"; then
    echo "ok: $f identical ($(wc -c <"$tmp/a/$f") bytes)"
  else
    echo "FAIL: $f differs between two runs"; diff "$tmp/a/$f" "$tmp/b/$f" | head; fail=1
  fi
done
exit $fail
