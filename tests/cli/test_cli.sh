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
expect 2 "missing file" -- "$exe" check "$tmp/none.yaml"
contains err "none.yaml" "missing file named"
exit $fail
