#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Bad-input catalogue through the corosub program (tests/reliability/bad/):
# each case must exit 2 with a located message (file:line:col, or file:line for
# a Gmsh file) holding the key words, never crash, and write no result folder.
# Usage: test_bad_catalogue.sh COROSUB_EXE   (run from the repository root)
set -u
exe=$1
dir=tests/reliability/bad
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0 n=0

# file | extended regex the error must match | fixed words it must contain | stage
# stage L: refused while loading; B: refused while building the substructure.
# Either way no result folder may be created (the verbs validate the whole
# model before they create their -o folder).
cases=(
  "truncated_yaml.yaml|truncated_yaml\.yaml:[67]:[0-9]+: nodes\.hub\.position|YAML syntax error|L"
  "truncated_key.yaml|truncated_key\.yaml:[0-9]+:[0-9]+: substructures\.tube\.thickness: |got an empty value|L"
  "truncated_gmsh.yaml|truncated\.msh:40: |unexpected end of file|B"
  "duplicate_joint.yaml|duplicate_joint\.yaml:6:3: joints\.drive: |duplicate key 'drive'|L"
  "duplicate_field_flow.yaml|duplicate_field_flow\.yaml:7:[0-9]+: substructures\.tube\.interfaces\.tip\.node: |duplicate key 'node'|L"
  "degenerate_gmsh.yaml|degenerate_gmsh\.yaml:7:5: substructures\.plate\.mesh: |element 7 (nodes 5 2 5 9): repeated node 5|B"
  "inverted_gmsh.yaml|inverted_gmsh\.yaml:7:5: substructures\.plate\.mesh: |inverted or re-entrant corner|B"
  "unused_node_gmsh.yaml|unused_node_gmsh\.yaml:8:5: substructures\.plate\.mesh: |node 5 is used by no element|B"
  "unconnected_gmsh.yaml|unconnected_gmsh\.yaml:8:5: substructures\.plate\.mesh: |2 unconnected parts|B"
  "unconnected_tube.yaml|_tube_base\.yaml:7:3: substructures\.tube: |6 free rigid-body motions|B"
  "under_spherical.yaml|_tube_base\.yaml:7:3: substructures\.tube: |under-constrained for a static or eigen study|B"
  "under_revolute.yaml|_tube_base\.yaml:7:3: substructures\.tube: |1 free rigid-body motion, e.g. rotation about the axis (0, 0, |B"
  "over_two_joints.yaml|over_two_joints\.yaml:9:3: joints\.hold\.node: |node 'hub' is over-constrained|B"
  "over_clamp_driven.yaml|over_clamp_driven\.yaml:8:9: substructures\.tube\.boundary\[0\]\.set: |over-constrained|B"
  "joint_unattached.yaml|joint_unattached\.yaml:8:3: joints\.bearing\.node: |which no substructure's interface attaches|B"
  "mass_unattached.yaml|mass_unattached\.yaml:9:3: point_masses\.body\.node: |its mass would be lost|B"
  "atol_zero.yaml|atol_zero\.yaml:7:9: solver\.atol: |must be > 0, got 0|L"
  "arc_step_range.yaml|arc_step_range\.yaml:7:[0-9]+: solver\.path\.arc_initial: |must lie in [arc_min, arc_max]|L"
  "mesh_missing_gmsh.yaml|mesh_missing_gmsh\.yaml:8:[0-9]+: substructures\.plate\.mesh\.file: |cannot read the mesh file|L"
  "../regress/model-hang-directive-utf8.yaml|model-hang-directive-utf8\.yaml:1:8: |is not UTF-8 text|L"
)

say() { echo "$*"; }
for entry in "${cases[@]}"; do
  IFS='|' read -r file where words stage <<<"$entry"
  n=$((n + 1))
  model=$dir/$file
  # check: exit 2, located message, not valid, -o folder untouched
  timeout 20 "$exe" check "$model" -o "$tmp/check-out" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  if [ $rc != 2 ]; then say "FAIL: $file: check exit $rc, expected 2"; cat "$tmp/err"; fail=1; continue; fi
  if grep -qE "Sanitizer|runtime error|Segmentation|Aborted" "$tmp/err"; then
    say "FAIL: $file: crash report"; cat "$tmp/err"; fail=1; continue
  fi
  if ! grep -E "^corosub: error: (tests/reliability/)?([a-z/._-]*/)?$where" "$tmp/err" | grep -qF -- "$words"; then
    say "FAIL: $file: no error matching '$where' with '$words'"; cat "$tmp/err"; fail=1; continue
  fi
  if grep -q "valid = true" "$tmp/out" || [ -e "$tmp/check-out" ]; then
    say "FAIL: $file: check claimed success or wrote output"; fail=1; continue
  fi
  # modes -o: exit 2 and no result folder
  timeout 20 "$exe" modes "$model" -o "$tmp/res" >/dev/null 2>"$tmp/err2"
  rc=$?
  if [ $rc != 2 ]; then say "FAIL: $file: modes exit $rc, expected 2"; cat "$tmp/err2"; fail=1; continue; fi
  if [ -e "$tmp/res" ]; then
    say "FAIL: $file: modes wrote a result folder for bad input"; fail=1
    rm -rf "$tmp/res"
    continue
  fi
  say "ok: $file"
done

# Control: the shared base plus a clamp joint is valid (the cases differ by one mistake).
if "$exe" check $dir/good_tube.yaml >"$tmp/out" 2>"$tmp/err" && grep -q "valid = true" "$tmp/out"; then
  say "ok: good_tube.yaml is accepted"
else
  say "FAIL: good_tube.yaml refused"; cat "$tmp/err"; fail=1
fi
echo "catalogue: cases = $n"
exit $fail
