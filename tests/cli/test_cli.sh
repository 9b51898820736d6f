#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The corosub program as users see it: exit codes, help, check output, bad input.
# Usage: test_cli.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() { # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/err"; fail=1
  else
    echo "ok: $what"
  fi
}
contains() { # contains FILE TEXT DESCRIPTION
  if grep -qF -- "$2" "$tmp/$1"; then echo "ok: $3"; else echo "FAIL: $3: '$2' not in $1"; cat "$tmp/$1"; fail=1; fi
}

expect 0 "--help" -- "$exe" --help
contains out "Exit codes" "help documents exit codes"
expect 2 "no arguments" -- "$exe"
expect 2 "unknown verb" -- "$exe" frobnicate models/tube.yaml
contains err "unknown verb 'frobnicate'" "unknown verb named"
expect 0 "verb help" -- "$exe" modes --help
expect 2 "unknown option" -- "$exe" check models/tube.yaml --bogus
expect 2 "--set without =" -- "$exe" check models/tube.yaml --set n_circ
expect 0 "--available for an implemented verb" -- "$exe" modes --available

expect 0 "check tube" -- "$exe" check models/tube.yaml
contains out "check: tube.elements = 800" "paper-like mesh has 800 elements"
contains out "check: tube.nodes = 861" "paper-like mesh has 21 x 41 nodes"
contains out "check: valid = true" "check reports valid"
expect 0 "check full fine tube" -- "$exe" check models/tube.yaml --set symmetry=full --set n_circ=48 --set n_axial=100
contains out "check: tube.elements = 4800" "full 48 x 100 tube"

# Bad input: exit 2, file:line:col in the message, nothing written.
printf 'parameters:\n  radius: 0.05\nmaterials:\n  al: {young: 70e9, poisson: 0.6, density: 2700}\n' > "$tmp/bad.yaml"
expect 2 "non-physical Poisson ratio" -- "$exe" modes "$tmp/bad.yaml" -o "$tmp/res"
contains err "bad.yaml:4:" "error names file and line"
[ -e "$tmp/res" ] && { echo "FAIL: output written for bad input"; fail=1; } || echo "ok: nothing written for bad input"
expect 2 "unknown parameter in --set" -- "$exe" check models/tube.yaml --set n_cric=4
contains err "n_circ" "did-you-mean for --set"
expect 0 "accuracy verb help" -- "$exe" accuracy --help
contains out "generalized-alpha" "accuracy help names the reference integrator"
expect 2 "accuracy on a bad file" -- "$exe" accuracy "$tmp/bad.yaml" -o "$tmp/acc"
[ -e "$tmp/acc" ] && { echo "FAIL: accuracy wrote output for bad input"; fail=1; } || echo "ok: accuracy wrote nothing for bad input"
expect 2 "accuracy: unknown option" -- "$exe" accuracy tests/dyn/shaft-reduced.yaml --set accuracy.tolerance=1 -o "$tmp/acc"
contains err "unknown accuracy option 'accuracy.tolerance'" "accuracy names the unknown option"
expect 2 "accuracy: bad list" -- "$exe" accuracy tests/dyn/shaft-reduced.yaml --set accuracy.rtol=1e-3,x -o "$tmp/acc"
contains err "accuracy.rtol: bad value '1e-3,x'" "accuracy names the bad value"
expect 0 "accuracy with options" -- "$exe" accuracy tests/dyn/shaft-reduced.yaml --set omega_s=6 \
  --set accuracy.controller=run --set accuracy.t_end=2 --set accuracy.samples=40 \
  --set accuracy.rtol=1e-3,1e-5 --set accuracy.ga_steps=none --set accuracy.ref_rtol=1e-9 -o "$tmp/acc"
[ "$(($(wc -l < "$tmp/acc/accuracy.csv") - 1))" = 2 ] && grep -q '"controller": "run"' "$tmp/acc/summary.json" &&
  grep -q '"samples": 40' "$tmp/acc/summary.json" && echo "ok: accuracy options reach the study" ||
  { echo "FAIL: accuracy options not applied"; fail=1; }
expect 2 "missing file" -- "$exe" check "$tmp/none.yaml"
contains err "none.yaml" "missing file named"

# One folder rule; a folder holding results is never mixed (refused, --force, --resume).
S="--set n_circ=4 --set n_axial=4"
mkdir -p "$tmp/cwd" && cp -r models "$tmp/cwd/"
( cd "$tmp/cwd" && "$exe" modes models/tube.yaml $S >/dev/null 2>&1 ); echo $? > "$tmp/rc"
[ "$(cat "$tmp/rc")" = 0 ] && [ -f "$tmp/cwd/results/tube-4x4-modes/modes.csv" ] &&
  echo "ok: modes writes <outputs.directory>-modes/" || { echo "FAIL: default modes folder"; ls -R "$tmp/cwd/results"; fail=1; }
( cd "$tmp/cwd" && "$exe" run models/tube.yaml $S --set solver.t_end=0.02 >/dev/null 2>&1 )
[ -f "$tmp/cwd/results/tube-4x4-run/history.csv" ] &&
  echo "ok: run follows the same rule (<outputs.directory>-run/)" || { echo "FAIL: default run folder"; ls -R "$tmp/cwd/results"; fail=1; }
if command -v gnuplot >/dev/null; then
  ( cd "$tmp/cwd" && "$exe" plot models/tube.yaml $S >/dev/null 2>"$tmp/plot.err" )
  [ -f "$tmp/cwd/results/tube-4x4-modes/modes.png" ] && [ -f "$tmp/cwd/results/tube-4x4-run/history.png" ] &&
    echo "ok: plot MODEL finds the folders the verbs wrote" || { echo "FAIL: plot MODEL"; cat "$tmp/plot.err"; fail=1; }
else
  echo "skip: plot MODEL (gnuplot not installed)"
fi
expect 0 "modes into a new folder" -- "$exe" modes models/tube.yaml $S -o "$tmp/m"
contains err "modes: results" "modes reports its folder"
contains out "E I G E N V A L U E   O U T P U T" "modes prints its frequency table"
f1=$(awk -F, 'NR == 2 { print $3 }' "$tmp/m/modes.csv")
contains out "$f1" "the table shows modes.csv's first frequency"
touch "$tmp/m/notes.txt"
expect 2 "a folder with earlier results is refused" -- "$exe" modes models/tube.yaml $S -o "$tmp/m"
contains err "holds earlier results" "refusal says why"
contains err "modes.csv" "refusal names what is there"
contains err "--force" "refusal says how to replace"
expect 2 "--resume for a verb without checkpoints" -- "$exe" modes models/tube.yaml $S -o "$tmp/m" --resume
expect 2 "--resume with --force" -- "$exe" path models/tube.yaml $S -o "$tmp/m" --resume --force
expect 0 "--force replaces" -- "$exe" modes models/tube.yaml $S -o "$tmp/m" --force
[ -f "$tmp/m/notes.txt" ] && echo "ok: --force keeps what corosub did not write" || { echo "FAIL: --force removed notes.txt"; fail=1; }
[ -f "$tmp/m/modes.csv" ] && grep -q "^wrote modes.csv" "$tmp/m/.corosub-manifest" &&
  echo "ok: manifest lists what corosub wrote" || { echo "FAIL: manifest"; cat "$tmp/m/.corosub-manifest"; fail=1; }
mkdir -p "$tmp/old" && echo x > "$tmp/old/summary.json"
expect 2 "--force without a manifest" -- "$exe" modes models/tube.yaml $S -o "$tmp/old" --force
contains err "manifest" "--force without a manifest explains"
[ -f "$tmp/old/summary.json" ] && echo "ok: foreign results untouched" || { echo "FAIL: removed foreign results"; fail=1; }

# A study refused for bad input creates no folder and prints no summary; check refuses it too.
expect 2 "check: load on a missing node set (Gmsh mesh)" -- "$exe" check tests/cli/data/plate-missing-set.yaml
contains err "plate-missing-set.yaml:18:" "check names file:line of the load"
contains err "loaded edge" "check lists the node sets"
expect 2 "path: load on a missing node set" -- "$exe" path tests/cli/data/plate-missing-set.yaml -o "$tmp/p1"
[ -e "$tmp/p1" ] && { echo "FAIL: path created a folder for bad input"; fail=1; } || echo "ok: path created no folder"
grep -q "path:" "$tmp/out" && { echo "FAIL: path printed a summary for bad input"; cat "$tmp/out"; fail=1; } || echo "ok: no junk summary"
expect 2 "sweep: unknown sweep.param" -- "$exe" sweep models/tube.yaml $S --set sweep.param=acel_scale -o "$tmp/s1"
contains err "acel_scale" "sweep names the unknown parameter"
[ -e "$tmp/s1" ] && { echo "FAIL: sweep created a folder for bad input"; fail=1; } || echo "ok: sweep created no folder"
expect 2 "sweep: lo >= hi" -- "$exe" sweep models/tube.yaml $S --set sweep.lo=2 --set sweep.hi=1 -o "$tmp/s2"
[ -e "$tmp/s2" ] && { echo "FAIL: sweep created a folder for lo >= hi"; fail=1; } || echo "ok: no folder for lo >= hi"

expect 0 "check -v lists the node sets" -- "$exe" check models/tube.yaml -v
contains out "check: tube.node_set = 'root', nodes = 21" "check -v: the root ring's 21 nodes"

# --set reaches the model file's keys.
expect 0 "--set solver.rtol" -- "$exe" check models/tube.yaml --set solver.rtol=1e-8
h1=$(grep "check: hash" "$tmp/out")
"$exe" check models/tube.yaml > "$tmp/out0"
grep -qF "$h1" "$tmp/out0" && { echo "FAIL: solver.rtol did not change the model"; fail=1; } || echo "ok: solver.rtol changes the model"
expect 2 "--set solver.rtl (typo)" -- "$exe" check models/tube.yaml --set solver.rtl=1e-8
contains err "did you mean 'rtol'" "did-you-mean for a model-file key"
expect 2 "--set rtol (not a parameter)" -- "$exe" check models/tube.yaml --set rtol=1e-8
contains err "solver.rtol=1e-8" "the error says how to set solver keys"

# Exit codes: unwritable output (2, path named); Ctrl-C (130, resumable); resume without checkpoint.
echo file > "$tmp/afile"
expect 2 "output path is a file" -- "$exe" modes models/tube.yaml $S -o "$tmp/afile/sub"
contains err "afile" "unwritable path named"
expect 0 "--resume before any checkpoint starts afresh" -- "$exe" run models/tube.yaml $S --set solver.t_end=0.02 -o "$tmp/r0" --resume
contains err "starting from the beginning" "notice for a missing checkpoint"
grep -q '"linear_solver": "klu"' "$tmp/r0/summary.json" && grep -q '"refactorizations": ' "$tmp/r0/summary.json" &&
  echo "ok: summary.json names the Newton matrix's solver and counts its factorizations" ||
  { echo "FAIL: no linear_solver / refactorizations in summary.json"; fail=1; }
expect 0 "a run on MUMPS" -- "$exe" run models/tube.yaml $S --set solver.t_end=0.02 \
  --set solver.dynamic_linear_solver=mumps -o "$tmp/r0m"
grep -q '"linear_solver": "mumps"' "$tmp/r0m/summary.json" && echo "ok: summary.json says mumps" ||
  { echo "FAIL: summary.json does not name mumps"; fail=1; }
"$exe" run models/tube.yaml --set n_circ=8 --set n_axial=16 -o "$tmp/r1" >"$tmp/out" 2>"$tmp/err" &
pid=$!
for _ in $(seq 100); do grep -q "run: t = " "$tmp/err" && break; sleep 0.1; done
kill -INT $pid; wait $pid; got=$?
[ $got = 130 ] && echo "ok: Ctrl-C exits 130" || { echo "FAIL: Ctrl-C exit $got"; cat "$tmp/err"; fail=1; }
[ -f "$tmp/r1/checkpoint.bin" ] && echo "ok: Ctrl-C leaves a checkpoint" || { echo "FAIL: no checkpoint after Ctrl-C"; fail=1; }

# reduce: one progress line per stage with the elapsed time and the time left; -q: none
# (run in $tmp, so no basis cached under the repository's results/ is found)
mkdir -p "$tmp/wd"
tube=$PWD/models/tube.yaml
expect 0 "reduce prints its stages" -- bash -c "cd '$tmp/wd' && '$exe' reduce '$tube' $S --set reduction=model1 -o red"
contains err "reduce: stage 1/" "reduce: a line per stage"
contains err "left_s = about" "reduce: the time left"
contains err "stage 3/3 = operators, elapsed_s" "reduce: the last stage"
expect 0 "reduce -q" -- bash -c "cd '$tmp/wd' && rm -rf results && '$exe' reduce '$tube' $S --set reduction=model1 -o redq -q"
grep -q "reduce: stage" "$tmp/err" && { echo "FAIL: reduce -q printed stages"; fail=1; } || echo "ok: reduce -q is quiet"
# the basis cache is outputs.basis_cache (default results/<model>-reduce/): reduce writes
# it there without -o, and a second reduce finds the basis in it instead of rebuilding
expect 0 "reduce into outputs.basis_cache" -- bash -c "cd '$tmp/wd' && rm -rf results && '$exe' reduce '$tube' $S --set reduction=model1 --set outputs.basis_cache=cache2 -q"
ls "$tmp"/wd/cache2/tube.basis-*.csubred >/dev/null 2>&1 && [ -f "$tmp/wd/cache2/tube.csubred" ] && [ ! -e "$tmp/wd/results" ] \
  && echo "ok: the basis written to outputs.basis_cache only" || { echo "FAIL: basis not in cache2/"; ls -R "$tmp/wd"; fail=1; }
expect 0 "reduce again from outputs.basis_cache" -- bash -c "cd '$tmp/wd' && '$exe' reduce '$tube' $S --set reduction=model1 --set outputs.basis_cache=cache2 -o again -q"
contains out "reduce: cached = true" "the second reduce reuses the cached basis"

# outputs.ovalization: auto measures the tube's rings (finite, flattening < 0 under the
# tip load), off leaves the columns NaN (Brazier's value itself: verify_brazier.sh)
P8="--set n_circ=8 --set n_axial=8 --set solver.path.max_points=4"
expect 0 "path with ovalization auto" -- "$exe" path models/tube.yaml $P8 -q -o "$tmp/ov1"
expect 0 "path with ovalization off" -- "$exe" path models/tube.yaml $P8 --set outputs.ovalization=off -q -o "$tmp/ov0"
ov() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 3 { print $c["ovalization"] }' "$1/path.csv"; }
awk -v a="$(ov "$tmp/ov1")" -v b="$(ov "$tmp/ov0")" 'BEGIN { exit !(a + 0 < 0 && b == "nan") }' \
  && echo "ok: ovalization measured (auto), NaN (off)" || { echo "FAIL: ovalization auto '$(ov "$tmp/ov1")' off '$(ov "$tmp/ov0")'"; fail=1; }

# a beam's modes are not given the tube's classes (a beam along x: every node on the axis)
expect 0 "modes of a beam" -- "$exe" modes models/spinup-beam.yaml -o "$tmp/bm"
grep -E "^ +beam +[0-9]+ " "$tmp/out" | grep -qvE " unclassified " \
  && { echo "FAIL: beam modes given tube classes"; grep -E "^ +beam " "$tmp/out" | head -3; fail=1; } \
  || echo "ok: beam modes unclassified"

# modes of several full substructures: shapes named by substructure, none overwritten
expect 0 "modes of two substructures" -- "$exe" modes tests/cli/data/two-plates.yaml -q -o "$tmp/dp"
for sub in left right; do
  [ -f "$tmp/dp/mode_${sub}_01.vtu" ] && [ -f "$tmp/dp/mode_$sub.pvd" ] && echo "ok: mode_${sub}_01.vtu" \
    || { echo "FAIL: no mode_${sub}_01.vtu / mode_$sub.pvd"; ls "$tmp/dp"; fail=1; }
done
[ -e "$tmp/dp/mode_01.vtu" ] && { echo "FAIL: mode_01.vtu shared by both"; fail=1; } || echo "ok: no shared mode_01.vtu"
exit $fail
