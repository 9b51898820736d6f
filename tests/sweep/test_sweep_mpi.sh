#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# corosub sweep under mpirun -n 2 gives the serial sweep's sweep.csv (all but wall_time_s)
# and critical value; rank 0 writes the files, every point folder holds its run.
# Skips (exit 77) without mpirun or in a build without MPI (summary.json mpi_ranks = 1).
set -u
cli=$1
if ! command -v mpirun > /dev/null; then
  echo "test_sweep_mpi: SKIPPED: no mpirun on PATH"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/csub_sweep_mpi_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
args=(sweep tests/sweep/spinup-short.yaml --set sweep.param=omega_s --set sweep.lo=2
      --set sweep.hi=10 --set sweep.tol=0.5 --set sweep.criterion=tip --set sweep.bound=0.04)
"$cli" "${args[@]}" --set sweep.workers=1 -o "$tmp/serial" > "$tmp/serial.log" 2>&1 ||
  { echo "FAIL: serial sweep"; cat "$tmp/serial.log"; exit 1; }
mpirun --allow-run-as-root --oversubscribe -n 2 "$cli" "${args[@]}" -o "$tmp/mpi" \
  > "$tmp/mpi.log" 2>&1
rc=$?
if grep -q "built without MPI" "$tmp/mpi.log"; then
  echo "test_sweep_mpi: SKIPPED: corosub built without MPI (CSUB_HAVE_MPI)"
  exit 77
fi
[ $rc = 0 ] && grep -q '"mpi_ranks": 2' "$tmp/mpi/summary.json" ||
  { echo "FAIL: mpirun sweep (exit $rc)"; cat "$tmp/mpi.log"; exit 1; }
fail=0
cut -d, -f1-7,9 "$tmp/serial/sweep.csv" > "$tmp/a.csv"
cut -d, -f1-7,9 "$tmp/mpi/sweep.csv" > "$tmp/b.csv"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || { echo "FAIL: sweep.csv differs"; diff "$tmp/a.csv" "$tmp/b.csv"; fail=1; }
for key in critical_value bracket_lo bracket_hi points; do
  a=$(grep "\"$key\"" "$tmp/serial/summary.json"); b=$(grep "\"$key\"" "$tmp/mpi/summary.json")
  [ "$a" = "$b" ] || { echo "FAIL: $key: serial $a, mpi $b"; fail=1; }
done
n=$(($(wc -l < "$tmp/mpi/sweep.csv") - 1))
for ((k = 0; k < n; k++)); do
  [ -f "$tmp/mpi/points/$k/history.csv" ] || { echo "FAIL: points/$k has no history.csv"; fail=1; }
done
[ "$(grep -c '^sweep: critical_value' "$tmp/mpi.log")" = 1 ] ||
  { echo "FAIL: the summary must be printed once (rank 0)"; fail=1; }
[ $fail = 0 ] && echo "test_sweep_mpi: $n points, serial = mpirun -n 2: ok"
exit $fail
