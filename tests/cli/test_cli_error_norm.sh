#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The post-critical error norm of a reduced model (run.post_critical_error, docs/dynamics.md
# §4h) on the asymmetric shaft spun past its bending crossing (tests/dyn/shaft-reduced.yaml,
# omega_s = 6: the tangent loses stability at 1.70238 s, test_cli_stability checks that time
# against Euler-Bernoulli): the energy norm (default) and the per-coordinate norm
#  - leave every row before the switch unchanged (the norm acts only after it),
#  - conserve T + W - W_drive + D (the dissipated energy of the damped coordinates) to
#    1e-5 of max(T + W),
#  - agree with a tight reference (rtol 1e-10, atol 1e-12, the per-coordinate norm) to
#    100 rtol = 1e-4 of the peak tip deflection over the whole run.
# Usage: test_cli_error_norm.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
model=tests/dyn/shaft-reduced.yaml
run() { # DIR SETS...
  local d=$1
  shift
  "$exe" run $model --set omega_s=6 "$@" -o "$tmp/$d" -q >"$tmp/$d.log" 2>&1 ||
    { bad "run $d exit $?"; cat "$tmp/$d.log"; }
}
run energy
run coordinate --set run.post_critical_error=coordinate
run ref --set run.post_critical_error=coordinate --set solver.rtol=1e-10 --set solver.atol=1e-12
grep -q '"post_critical_error_norm": "energy"' "$tmp/energy/summary.json" &&
  ok "default norm: energy" || bad "summary.json: no energy norm by default"
grep -q '"post_critical_error_norm": "coordinate"' "$tmp/coordinate/summary.json" &&
  ok "run.post_critical_error=coordinate" || bad "summary.json: the coordinate norm not recorded"
switch=$(json "$tmp/energy/summary.json" dynamic_switch_s)
[ -n "$switch" ] && ok "switch at $switch s" || bad "no dynamic_switch_s"
python3 - "$tmp" "$switch" <<'PY' || fail=1
import csv, sys
tmp, ts = sys.argv[1], float(sys.argv[2])
def rows(d):
    return list(csv.DictReader(open(f"{tmp}/{d}/history.csv")))
ref = {r["time_s"]: float(r["tip_uy_m"]) for r in rows("ref")}
peak = max(abs(v) for v in ref.values())
e_rows, c_rows = rows("energy"), rows("coordinate")
bad = 0
before_e = [r for r in e_rows if float(r["time_s"]) < ts]
before_c = [r for r in c_rows if float(r["time_s"]) < ts]
if before_e == before_c and len(before_e) > 50:
    print(f"ok: {len(before_e)} rows before the switch identical")
else:
    print("FAIL: the rows before the switch differ"); bad = 1
for name, h in (("energy", e_rows), ("coordinate", c_rows)):
    err = max(abs(float(r["tip_uy_m"]) - ref[r["time_s"]]) for r in h if r["time_s"] in ref)
    tw = max(float(r["kinetic_J"]) + float(r["strain_J"]) for r in h)
    bal = max(abs(float(r["kinetic_J"]) + float(r["strain_J"]) - float(r["work_external_J"])
                  + float(r["dissipated_J"])) for r in h)
    d_end = float(h[-1]["dissipated_J"])
    msg = f"{name}: tip error {err / peak:.2e} of the peak, balance {bal / tw:.2e} of max(T+W), D {d_end:.3g} J"
    if err <= 1e-4 * peak and bal <= 1e-5 * tw and d_end > 0:
        print("ok: " + msg)
    else:
        print("FAIL: " + msg); bad = 1
sys.exit(bad)
PY
"$exe" run $model --set run.post_critical_error=spectral -o "$tmp/bad" -q >"$tmp/bad.out" 2>&1
rc=$?
[ $rc = 2 ] && grep -q "expected energy or coordinate" "$tmp/bad.out" &&
  ok "bad norm refused (exit 2)" || { bad "bad norm: exit $rc"; cat "$tmp/bad.out"; }
exit $fail
