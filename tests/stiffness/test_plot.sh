#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# corosub plot on a synthetic result folder: the expected PNG files appear, are PNG
# images and non-empty, each with its SVG and the gnuplot script that drew both, nothing
# else is left behind; the scripts hold what docs/plots.md promises (parsed below:
# folders in their own colour and dash type, participation factors named by mode kind,
# the sweep's parameter, critical value and bracket, log axes with 1e-06 ticks, the
# lowest frequency in its own panel) and gnuplot reruns each without an error or a
# warning; a run that lost stability: its crossing marked, its buckled shape (the map's data
# against the VTU read back and numpy's SVD fit); exit 2 naming gnuplot-nox when gnuplot
# is missing. Skips (passes with a message) only if gnuplot is absent.
set -u
corosub="$1"
py="${2:-python3}" # with numpy (python3-numpy): the buckled shape's reference values
fail=0
check() { if ! eval "$1"; then echo "FAIL: $1"; fail=1; fi; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
d="$tmp/full"; r="$tmp/reduced"
mkdir -p "$d" "$r"

# gnuplot missing: a clear error, exit 2 (checked whether or not gnuplot is installed)
msg=$(env PATH=/nonexistent "$corosub" plot "$d" 2>&1); rc=$?
check "[ $rc -eq 2 ]"
check "grep -q gnuplot-nox <<< \"\$msg\""

if ! command -v gnuplot > /dev/null 2>&1; then
  echo "test_plot: gnuplot is not installed (Debian package gnuplot-nox): figures not checked"
  exit $fail
fi

# synthetic tables in the result-file formats of the studies
awk 'BEGIN { print "step,branch,load_factor,load_N,arc_length,tip_ux_m,tip_uy_m,tip_uz_m,deflection_m,point_type";
  for (i = 0; i <= 40; i++) { w = i / 100; p = 800 * sin(3.1416 * w / 0.3);
    t = (i == 15) ? "limit_max" : "regular"; printf "%d,0,%g,%g,%g,0,%g,0,%g,%s\n", i, p, p, i, -w, w, t } }' > "$d/path.csv"
awk 'BEGIN { print "step,branch,load_factor,load_N,arc_length,tip_ux_m,tip_uy_m,tip_uz_m,deflection_m,point_type";
  for (i = 0; i <= 40; i++) { w = i / 100; p = 820 * sin(3.1416 * w / 0.3);
    printf "%d,0,%g,%g,%g,0,%g,0,%g,regular\n", i, p, p, i, -w, w } }' > "$r/path.csv"
awk 'BEGIN { print "time_s,tip_ux_m,tip_uy_m,tip_uz_m,hub_angle_rad,kinetic_J,strain_J,work_external_J,eta_1,eta_2";
  for (i = 0; i <= 300; i++) { t = i / 100; printf "%g,%g,%g,0,%g,%g,%g,%g,%g,%g\n", t, -1e-3 * t, 0.02 * sin(6 * t), t * t, t, 0.5 * t, 1.5 * t, cos(t), sin(t) } }' > "$d/history.csv"
printf 'point,round,value,verdict,indicator,tip_max_m,t_instability_s,wall_time_s,steps\n1,0,1,stable,0.1,0.05,nan,2,300\n2,0,1.5,unstable,2,0.5,1.7,3,500\n3,1,1.25,"failed",nan,0.2,nan,1,100\n' > "$d/sweep.csv"
printf 'hub_rate_rad_per_s,hub_rate_rpm,f01_hz,class01,f02_hz,class02,flapwise1_hz,chordwise1_hz\n0,0,1,flapwise,1,chordwise,1,1\n10,95.5,1.5,chordwise,2,flapwise,2,1.5\n' > "$d/stiffness_rotating.csv"
printf 'substructure,mode,frequency_hz,omega_rad_per_s,class,wave_number,class_share\ntube,1,1.5,9.4,bending_xy,1,0.99\ntube,2,50,314,axial,0,0.9\n' > "$d/modes.csv"
printf 'integrator,rtol,wall_time_s,steps,tip_error_m\nida,1e-2,0.1,50,1e-2\nida,1e-4,0.3,150,1e-4\ngenalpha,0,0.2,100,1e-3\ngenalpha,0,0.8,400,6e-5\n' > "$d/accuracy.csv"
# what run and sweep write into summary.json (one folder holds both here)
printf '{\n  "parameter": "accel_scale",\n  "critical_value": 1.3125,\n  "bracket_lo": 1.25,\n  "bracket_hi": 1.375,\n  "participation_modes": {"eta_1": "natural 1 f=41.2Hz", "eta_2": "static +C lambda=812.5"}\n}\n' > "$d/summary.json"

"$corosub" plot "$d" > "$tmp/out.txt" 2>&1; rc=$?
check "[ $rc -eq 0 ]"
svg=0
gnuplot -e 'set terminal' 2>&1 | grep -q '^ *svg ' && svg=1
for f in path history energy participation sweep stiffness_rotating modes work_precision; do
  check "[ -s '$d/$f.png' ]"
  check "[ \"\$(head -c 8 '$d/$f.png' | od -An -tx1 | tr -d ' \n')\" = 89504e470d0a1a0a ]"
  check "[ -s '$d/$f.gp' ]"
  [ $svg -eq 1 ] && check "grep -q '<svg' '$d/$f.svg'"
  # the saved script redraws the figure, in its folder, without an error or a warning
  check "[ -z \"\$(cd '$d' && gnuplot '$f.gp' 2>&1)\" ]"
done
# nothing but the tables, the figures and their scripts in the folder
check "[ -z \"\$(ls -A '$d' | grep -v -e '\.csv$' -e '\.png$' -e '\.svg$' -e '\.gp$' -e '^summary.json$')\" ]"
# the scripts say what the figures show
g=$d
check "grep -q \"title 'eta_1 (natural 1)'\" '$g/participation.gp'"
check "grep -q \"title 'eta_2 (static +C)'\" '$g/participation.gp'"
check "grep -q \"set xlabel 'accel_scale'\" '$g/sweep.gp'"
check "grep -q 'set arrow 1 from 1.3125, graph 0 to 1.3125, graph 1' '$g/sweep.gp'"
check "grep -q \"set label 1 'critical accel_scale = 1.3125'\" '$g/sweep.gp'"
check "grep -q 'set object 1 rect from 1.25, graph 0 to 1.375, graph 1' '$g/sweep.gp'"
check "grep -q 'set logscale x' '$g/work_precision.gp' && grep -q \"set format x '%.0e'\" '$g/work_precision.gp'"
check "grep -q 'set logscale y' '$g/work_precision.gp' && grep -q \"set format y '%.0e'\" '$g/work_precision.gp'"
for f in "$g"/*.gp; do check "! grep -q \"set xlabel ''\" '$f'"; check "! grep -q \"set ylabel ''\" '$f'"; done
check "grep -q 'set multiplot layout 2,1' '$g/stiffness_rotating.gp'"
check "grep -q \"set ylabel 'lowest frequency \[Hz\]'\" '$g/stiffness_rotating.gp'"
# several folders: curves overlaid into the first one, or into -o
"$corosub" plot "$d,$r" -o "$tmp/cmp" > "$tmp/out2.txt" 2>&1; rc=$?
check "[ $rc -eq 0 ]"
check "[ -s '$tmp/cmp/path.png' ]"
# overlaid folders: each in its own colour and dash type, labelled by its folder
check "grep -q \"lc rgb '#1f77b4' dt 1 title 'full'\" '$tmp/cmp/path.gp'"
check "grep -q \"lc rgb '#d62728' dt 2 title 'reduced'\" '$tmp/cmp/path.gp'"
# a run that lost stability (seed Figs. 9-11): its crossing marked in the history and the
# participation figures, and its buckled shape from the VTU series. The series: a half tube
# (R = 0.05 m, 5 sections of 7 nodes) whose sections move rigidly (rotation about z by
# 0.4 x rad and about x by 0.2 rad, a translation) and carry a radial bump of amplitude A:
# A = 9 mm at t = 1 s (before the crossing: not chosen), 3 and 6 mm at 1.5 and 2 s (2 s
# chosen). The expected w is recomputed here by another method: numpy's SVD fit (Kabsch)
# of each section's rigid motion to the deformed nodes read back from the VTU.
u="$tmp/run15"
mkdir -p "$u/vtu"
cp "$d/history.csv" "$u/history.csv"
printf '{\n  "stable": false,\n  "instability_s": 1.2,\n  "participation_modes": {"eta_1": "natural 1 f=1.5Hz"}\n}\n' > "$u/summary.json"
"$py" - "$u" <<'PY'
import math, sys
import numpy as np
u = sys.argv[1]
R, nr, per = 0.05, 5, 7
X = np.array([[2.0 * j / (nr - 1), R * math.cos(math.pi * i / (per - 1)), R * math.sin(math.pi * i / (per - 1))]
              for j in range(nr) for i in range(per)])
def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    return {"z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]), "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]])}[axis]
pvd = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', '  <Collection>']
for k, (t, A) in enumerate([(1.0, 9e-3), (1.5, 3e-3), (2.0, 6e-3)]):
    disp = np.zeros_like(X)
    for j in range(nr):
        Q = rot("z", 0.4 * X[j * per, 0]) @ rot("x", 0.2)
        for i in range(per):
            n = j * per + i
            th = math.pi * i / (per - 1)
            er = np.array([0, math.cos(th), math.sin(th)])
            w = A * math.cos(2 * th) * math.sin(math.pi * X[n, 0] / 2.0)
            p = Q @ (X[n] - [X[n, 0], 0, 0] + w * er) + [X[n, 0] + 0.01 * j, 0.02 * j, 0.003]
            disp[n] = p - X[n]
    rows = lambda a: "\n".join(" ".join("%.17g" % v for v in r) for r in a)
    open("%s/vtu/state_%05d.vtu" % (u, k), "w").write(
        '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0">\n <UnstructuredGrid>\n'
        '  <Piece NumberOfPoints="%d" NumberOfCells="0">\n   <PointData>\n'
        '    <DataArray type="Float64" Name="displacement" NumberOfComponents="3" format="ascii">\n%s\n'
        '    </DataArray>\n   </PointData>\n   <Points>\n'
        '    <DataArray type="Float64" NumberOfComponents="3" format="ascii">\n%s\n    </DataArray>\n'
        '   </Points>\n  </Piece>\n </UnstructuredGrid>\n</VTKFile>\n' % (len(X), rows(disp), rows(X)))
    pvd.append('    <DataSet timestep="%g" group="" part="0" file="vtu/state_%05d.vtu"/>' % (t, k))
open(u + "/run.pvd", "w").write("\n".join(pvd + ["  </Collection>", "</VTKFile>", ""]))
PY
"$corosub" plot "$u" > "$tmp/out3.txt" 2>&1; rc=$?
check "[ $rc -eq 0 ]"
for f in history participation buckled_shape; do
  check "[ -s '$u/$f.png' ] && [ -s '$u/$f.gp' ]"
  [ $svg -eq 1 ] && check "grep -q '<svg' '$u/$f.svg'"
  check "[ -z \"\$(cd '$u' && gnuplot '$f.gp' 2>&1)\" ]"
done
check "grep -q 'set arrow 1 from 1.2, graph 0 to 1.2, graph 1' '$u/history.gp'"
check "grep -q \"set label 1 'instability 1.2 s'\" '$u/history.gp'"
check "grep -q \"set label 1 'instability 1.2 s'\" '$u/participation.gp'"
check "grep -q 'buckled shape = vtu/state_00002.vtu at t = 2 s' '$tmp/out3.txt'"
check "grep -q 'set pm3d map' '$u/buckled_shape.gp'"
# the map's data against the VTU read back and the SVD fit
"$py" - "$u" <<'PY'
import math, re, sys
import numpy as np
u = sys.argv[1]
xml = open(u + "/vtu/state_00002.vtu").read()
arr = lambda key: np.array(xml.split(key, 1)[1].split(">", 1)[1].split("<", 1)[0].split(), float).reshape(-1, 3)
D, X = arr('Name="displacement"'), arr("<Points>\n    <DataArray")
gp = open(u + "/buckled_shape.gp").read()
rows = np.array([l.split() for l in gp.split("$d0 << EOD\n", 1)[1].split("EOD", 1)[0].splitlines() if l.strip()], float)
assert rows.shape == (35, 3), rows.shape
per, err = 7, 0.0
for j in range(5):
    a = X[j * per:(j + 1) * per]; b = a + D[j * per:(j + 1) * per]
    a0, b0 = a - a.mean(0), b - b.mean(0)
    U, S, Vt = np.linalg.svd(b0.T @ a0)
    Q = U @ np.diag([1, 1, np.linalg.det(U @ Vt)]) @ Vt   # b0 ~ Q a0
    for i in range(per):
        n = j * per + i
        er = np.array([0, X[n, 1], X[n, 2]]) / math.hypot(X[n, 1], X[n, 2])
        w = (Q.T @ b0[i] - a0[i]) @ er
        r = rows[n]
        assert abs(r[0] - X[n, 0]) < 1e-9 and abs(r[1] - math.degrees(math.atan2(X[n, 2], X[n, 1]))) < 1e-6, (r, X[n])
        err = max(err, abs(r[2] - 1e3 * w))
assert err < 1e-6, err                 # mm
assert 1.0 < np.abs(rows[:, 2]).max() <= 6.0 + 1e-6, np.abs(rows[:, 2]).max()  # the 6 mm bump
PY
check "[ $? -eq 0 ]"
# a folder without tables: input error
mkdir "$tmp/empty"
"$corosub" plot "$tmp/empty" > /dev/null 2>&1; rc=$?
check "[ $rc -eq 2 ]"
[ $fail -ne 0 ] && cat "$tmp/out.txt" "$tmp/out2.txt" "$tmp/out3.txt"
echo "test_plot: failures = $fail"
exit $fail
