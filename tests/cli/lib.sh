# SPDX-License-Identifier: GPL-3.0-or-later
# Helpers of the CLI tests (sourced): a temporary folder removed on exit, ok/bad lines and
# the failure flag, a key of our own summary.json, a relative comparison.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok: $1"; }
bad() { echo "FAIL: $1"; fail=1; }
# json FILE KEY: the value of "KEY" in our own summary.json
json() { sed -n "s/^ *\"$2\": \(.*\),\{0,1\}$/\1/p" "$1" | sed 's/,$//' | head -1; }
# close A B RELTOL: |A - B| <= RELTOL |B| (an empty or non-numeric A or B fails)
close() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { if (a !~ /^[-+0-9.eE]+$/ || b !~ /^[-+0-9.eE]+$/) exit 1
  d = a - b; if (d < 0) d = -d; exit !(d <= r * (b < 0 ? -b : b)) }'; }
