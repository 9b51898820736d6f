#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every VTU/PVD file the verbs write, read back by VTK (tests/mesh/vtu_readback.py).
# Skipped (exit 77) with a message when no python3 with VTK is installed (Debian
# python3-vtk9). Usage: test_vtu_readback.sh COROSUB_EXE   (from the repository root)
set -u
exe=$1
py=
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c "import vtk, numpy" 2>/dev/null; then py=$p; break; fi
done
if [ -z "$py" ]; then
  echo "SKIP: no python3 with VTK and numpy (install the Debian packages python3-vtk9 python3-numpy)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
S=(--set n_circ=4 --set n_axial=6 -q)
"$exe" modes models/tube.yaml "${S[@]}" -o "$tmp/modes" || fail=1
"$exe" buckle tests/cli/data/tube-axial.yaml "${S[@]}" -o "$tmp/buckle" || fail=1
"$exe" path models/tube.yaml "${S[@]}" --set max_deflection=0.05 -o "$tmp/path" || fail=1
"$exe" run models/tube.yaml "${S[@]}" --set solver.t_end=0.2 -o "$tmp/run" || fail=1
"$exe" modes models/rotating-cantilever.yaml -q --set n_axial=6 --set solver.eigen.n_modes=4 \
  -o "$tmp/beam" >/dev/null || fail=1
for k in modes buckle path run; do "$py" tests/mesh/vtu_readback.py $k "$tmp/$k" || fail=1; done
"$py" tests/mesh/vtu_readback.py modes "$tmp/beam" || fail=1
# the frequencies in the files are the table's
"$py" - "$tmp/modes" <<'PY' || fail=1
import csv, sys, vtk
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/modes.csv")))
for k in range(1, 4):
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{d}/mode_{k:02d}.vtu"); r.Update()
    f = r.GetOutput().GetFieldData().GetArray("frequency_hz").GetValue(0)
    assert abs(f - float(rows[k - 1]["frequency_hz"])) <= 1e-8 * f, (k, f, rows[k - 1])
print("ok: mode files carry the frequencies of modes.csv")
PY
exit $fail
