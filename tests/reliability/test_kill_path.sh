#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Interruption of `corosub path`: kill -9 twice during the path, resume each time; points and
# limit loads must match an uninterrupted path. Usage: test_kill_path.sh COROSUB_EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib_kill.sh"
args=(models/tube.yaml --set n_circ=8 --set n_axial=10 -q)   # 32 points, 835 unknowns

"$exe" path "${args[@]}" -o "$tmp/ref" >"$tmp/ref.out" 2>&1 || { cat "$tmp/ref.out"; exit 1; }
nref=$(flines "$tmp/ref/path.csv")

part="$tmp/int/path.csv.partial"
for round in 1 2; do   # kill after 8 points (round 1), then after 20 (round 2, resumed run)
  rows=$((round == 1 ? 9 : 21))   # header + points 0..rows-2
  extra=(); [ $round -eq 2 ] && extra=(--resume)
  "$exe" path "${args[@]}" "${extra[@]}" -o "$tmp/int" >"$tmp/k$round.out" 2>&1 &
  pid=$!
  wait_for $pid 50 lines_gt "$part" $rows
  case $? in 1) say_fail "path ended before it could be killed (round $round)"; cat "$tmp/k$round.out"; exit 1;;
             2) say_fail "timeout (round $round)"; exit 1;; esac
  kill_hard $pid
  [ -s "$tmp/int/path.ckpt" ] || say_fail "no path.ckpt after kill -9 (round $round)"
  check_interrupted_folder "$tmp/int" path.csv complete
  echo "ok: kill -9 (round $round) with $(($(flines "$part") - 1)) points in path.csv.partial, no path.csv, summary: $( [ -f "$tmp/int/summary.json" ] && echo present || echo absent)"
done
if ! "$exe" path "${args[@]}" --resume -o "$tmp/int" >"$tmp/c.out" 2>&1; then
  say_fail "final --resume failed"; cat "$tmp/c.out"; exit 1
fi
[ -e "$part" ] && say_fail "path.csv.partial left after a complete path"
[ "$(json_value "$tmp/int/summary.json" complete)" = true ] || say_fail "summary complete != true"

# the point lists: same number of points, same type, load factor and tip deflection
nint=$(flines "$tmp/int/path.csv")
[ "$nint" -eq "$nref" ] || say_fail "points: $((nint - 1)) resumed vs $((nref - 1)) uninterrupted"
res=$(paste -d, "$tmp/ref/path.csv" "$tmp/int/path.csv" | awk -F, '
  NR == 1 { n = NF / 2; for (c = 1; c <= n; c++) col[$c] = c; next }
  { L = col["load_factor"]; D = col["deflection_m"]; T = col["point_type"]
    if ($(T + n) == "start" && $T == "regular" && NR > 2) restarts++   # the restored point
    else if ($T != $(T + n)) badt++
    for (k = 0; k < 2; k++) { c = k ? D : L; d = $c - $(c + n); if (d < 0) d = -d
      a = $c < 0 ? -$c : $c; if (a > 0 && d / a > w) w = d / a } }
  END { printf "%d %.3g %d\n", badt, w, restarts }')
set -- $res
[ "$1" -eq 0 ] || say_fail "$1 points of another type (limit/regular) after the resume"
# known: the point restored from path.ckpt is written as `start`, not as its old type
[ "$3" -le 2 ] || say_fail "$3 points marked start after 2 resumes"
echo "points marked 'start' where the path resumed: $3 (the uninterrupted path says 'regular')"
echo "largest relative difference of load factor and deflection over the points: $2"
awk -v w="$2" 'BEGIN { exit !(w < 1e-8) }' || say_fail "resumed points differ by $2 (> 1e-8)"
# limit loads and the stop of the summaries
for k in stop points max_load max_ovalization; do
  a=$(json_value "$tmp/ref/summary.json" $k); b=$(json_value "$tmp/int/summary.json" $k)
  if [ "$a" = "$b" ] || close_rel "$a" "$b" 1e-8 0; then echo "ok: $k $b"
  else say_fail "$k: resumed $b vs uninterrupted $a"; fi
done
la=$(grep -A3 '"type"' "$tmp/ref/summary.json" | sed -n 's/.*"load_N": *\([^,]*\),*/\1/p' | tr '\n' ' ')
lb=$(grep -A3 '"type"' "$tmp/int/summary.json" | sed -n 's/.*"load_N": *\([^,]*\),*/\1/p' | tr '\n' ' ')
set -- $la; na=$#; set -- $lb
[ "$na" -eq $# ] && [ $# -gt 0 ] || say_fail "limit points: $# resumed vs $na uninterrupted"
i=0
for b in $lb; do
  i=$((i + 1)); a=$(echo $la | cut -d' ' -f$i)
  close_rel "$a" "$b" 1e-8 0 || say_fail "limit point $i: $b N resumed vs $a N"
done
echo "limit loads [N]: uninterrupted $la, resumed $lb"
[ $fail -eq 0 ] && echo "ok: path killed twice gives the uninterrupted path"
exit $fail
