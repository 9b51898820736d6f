#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `mpirun -n 2 corosub path` (the parallel MUMPS of a CSUB_MPI build, every rank through the
# same study) gives the one-process path of the same program: the 8×16 half tube's −P path
# (1 363 unknowns, MUMPS LDLᵀ, its first 60 points with three limit points) point by point
# — the same steps and point types, load and tip deflection to 1e-10 relative (path.csv
# holds 10 significant digits: to its last digit there), the same det signs and exact
# unstable counts at every regular point, the critical points of summary.json (12 digits)
# and the full states C (and D when reached) from the binary files to 1e-10 relative; rank
# 0 alone prints the summary. At a located critical point an eigenvalue of the tangent is
# zero to the location's tolerance, so its sign there is rounding (the two ranks' pivot
# order and MUMPS' dynamic scheduling differ from one process's): the count may differ by
# one at those points only. So may the work counts (Newton iterations, factorizations):
# the modified corrector's refresh decisions see the residuals' last digits.
# Skips (exit 77) without mpirun or python3, and in a build with the sequential MUMPS.
set -u
cli=$1
if ! command -v mpirun > /dev/null || ! command -v python3 > /dev/null; then
  echo "test_path_mpi: SKIPPED: no mpirun or python3 on PATH"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/csub_path_mpi_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
args=(path models/tube.yaml --set n_circ=8 --set n_axial=16 --set solver.factorization=mumps
      --set solver.path.max_points=56)
# yield_when_idle: a waiting rank gives its core up (CI and this test run on 2 busy cores)
mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -n 2 "$cli" "${args[@]}" \
  -o "$tmp/mpi" > "$tmp/mpi.log" 2>&1
rc=$?
if grep -q "built with the sequential MUMPS" "$tmp/mpi.log"; then
  echo "test_path_mpi: SKIPPED: corosub built with the sequential MUMPS (CSUB_MPI=OFF)"
  exit 77
fi
[ $rc = 0 ] && grep -q "path: mpi_ranks = 2" "$tmp/mpi.log" ||
  { echo "FAIL: mpirun path (exit $rc)"; cat "$tmp/mpi.log"; exit 1; }
"$cli" "${args[@]}" -q -o "$tmp/serial" > "$tmp/serial.log" 2>&1 ||
  { echo "FAIL: serial path"; cat "$tmp/serial.log"; exit 1; }
fail=0
[ "$(grep -c '^path: points' "$tmp/mpi.log")" = 1 ] ||
  { echo "FAIL: the summary must be printed once (rank 0)"; fail=1; }
python3 - "$tmp/serial" "$tmp/mpi" << 'PY' || fail=1
import csv, json, math, struct, sys
a_dir, b_dir = sys.argv[1], sys.argv[2]
bad = []
def rel(x, y):
    return abs(x - y) / max(abs(x), abs(y), 1e-300)
def csv_close(x, y):
    # 1e-10 relative, or the last of the 10 significant digits path.csv prints
    x, y = float(x), float(y)
    if x == y: return True
    digit = 10.0 ** (math.floor(math.log10(max(abs(x), abs(y)))) - 9)
    return abs(x - y) <= max(1e-10 * max(abs(x), abs(y)), 1.001 * digit)
A = list(csv.DictReader(open(a_dir + "/path.csv")))
B = list(csv.DictReader(open(b_dir + "/path.csv")))
if len(A) != len(B) or len(A) < 20: bad.append("path.csv: %d rows serial, %d mpi" % (len(A), len(B)))
for r, s in zip(A, B):
    for k in ("step", "branch", "point_type"):
        if r[k] != s[k]: bad.append("point %s: %s %s serial, %s mpi" % (r["step"], k, r[k], s[k]))
    critical = r["point_type"] not in ("regular", "start")
    if not critical and (r["det_sign"] != s["det_sign"] or r["n_unstable"] != s["n_unstable"]):
        bad.append("point %s: det_sign %s, n_unstable %s serial; %s, %s mpi"
                   % (r["step"], r["det_sign"], r["n_unstable"], s["det_sign"], s["n_unstable"]))
    if critical and abs(int(r["n_unstable"]) - int(s["n_unstable"])) > 1:
        bad.append("critical point %s: n_unstable %s serial, %s mpi" % (r["step"], r["n_unstable"], s["n_unstable"]))
    for k in ("load_N", "deflection_m", "tip_uy_m", "tip_rz_rad", "arc_length"):
        if not csv_close(r[k], s[k]):
            bad.append("point %s: %s %s serial, %s mpi" % (r["step"], k, r[k], s[k]))
if not any(int(r["n_unstable"]) > 0 for r in A): bad.append("no unstable point: the test sees no inertia")
ja, jb = json.load(open(a_dir + "/summary.json")), json.load(open(b_dir + "/summary.json"))
for k in ("points", "stop", "unstable_count_exact", "factorization"):
    if ja[k] != jb[k]: bad.append("summary.json %s: %s serial, %s mpi" % (k, ja[k], jb[k]))
if not ja["unstable_count_exact"] or ja["factorization"] != "mumps": bad.append("not on MUMPS' inertia")
for kind in ("limit_points", "bifurcation_points"):
    if len(ja[kind]) != len(jb[kind]): bad.append("%s: %d serial, %d mpi" % (kind, len(ja[kind]), len(jb[kind])))
    for p, q in zip(ja[kind], jb[kind]):
        if p.get("type") != q.get("type") or p["step"] != q["step"]: bad.append("%s differ: %s, %s" % (kind, p, q))
        for k in ("load_N", "tip_deflection_m"):
            if rel(p[k], q[k]) > 1e-10: bad.append("%s %s: %r serial, %r mpi" % (kind, k, p[k], q[k]))
if len(ja["limit_points"]) < 2: bad.append("fewer than two limit points: %s" % ja["limit_points"])
def state(f):
    d = open(f, "rb").read()
    n = struct.unpack_from("<q", d, 8)[0]
    return struct.unpack_from("<3d", d, 16), struct.unpack_from("<%dd" % n, d, 40)
if ("state_C" in ja, "state_D" in ja) != ("state_C" in jb, "state_D" in jb) or "state_C" not in ja:
    bad.append("states C and D: serial %s, mpi %s" % (sorted(k for k in ja if k.startswith("state_")),
                                                      sorted(k for k in jb if k.startswith("state_"))))
for name in [ja[k]["file"] for k in ("state_C", "state_D") if k in ja and k in jb]:
    (ha, za), (hb, zb) = state(a_dir + "/" + name), state(b_dir + "/" + name)
    zmax = max(abs(v) for v in za)
    dz = max(abs(u - v) for u, v in zip(za, zb)) / zmax if len(za) == len(zb) else math.inf
    if rel(ha[1], hb[1]) > 1e-10 or rel(ha[2], hb[2]) > 1e-10 or dz > 1e-10:
        bad.append("%s: load %r/%r, tip %r/%r, |dz|/|z| = %.3g" % (name, ha[1], hb[1], ha[2], hb[2], dz))
    print("test_path_mpi: %s |dz|/|z| = %.2g" % (name, dz))
for b in bad: print("FAIL:", b)
print("test_path_mpi: %d points, %d limit points" % (len(A), len(ja["limit_points"])))
sys.exit(1 if bad else 0)
PY
[ $fail = 0 ] && echo "test_path_mpi: serial = mpirun -n 2: ok"
exit $fail
