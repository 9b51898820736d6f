#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Interruption of `corosub sweep`: kill -9 after the first round is journaled, --resume;
# sweep.csv and the critical value must equal an uninterrupted sweep's, and a resume with
# another parameter or other sweep options must be refused. Usage: test_kill_sweep.sh EXE
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib_kill.sh"
# the spin-up beam over its spin-up phase (tests/sweep): omega_s in [2, 10], tip bound
# 0.04 x 10 m; 14 points in 5 rounds, about 2 s with 2 workers
args=(sweep tests/sweep/spinup-short.yaml --set sweep.param=omega_s --set sweep.lo=2
      --set sweep.hi=10 --set sweep.criterion=tip --set sweep.bound=0.04 --set sweep.tol=0.1 --set sweep.workers=2 -q)
# records of a journal (lines "p K ...")
records() { if [ -f "$1" ]; then grep -c '^p ' "$1"; else echo 0; fi; }
records_ge() { [ "$(records "$1")" -ge "$2" ]; }
# sweep.csv without its wall_time_s column (8th): the only one that may differ
strip_wall() { cut -d, -f1-7,9 "$1"; }

"$exe" "${args[@]}" -o "$tmp/ref" >"$tmp/ref.out" 2>&1 || { cat "$tmp/ref.out"; exit 1; }
nref=$(($(flines "$tmp/ref/sweep.csv") - 1))
echo "uninterrupted: $nref points, critical_value $(json_value "$tmp/ref/summary.json" critical_value)"

# 1. kill -9 once round 0 (lo, hi) is in the journal, while round 1 runs
"$exe" "${args[@]}" -o "$tmp/int" >"$tmp/a.out" 2>&1 &
pid=$!
jr="$tmp/int/sweep.journal"
wait_for $pid 50 records_ge "$jr" 2
case $? in 1) say_fail "sweep ended before it could be killed"; cat "$tmp/a.out"; exit 1;;
           2) say_fail "timeout"; exit 1;; esac
kill_hard $pid
sleep 0.2 # the workers end with their parent (PR_SET_PDEATHSIG); let them go
nk=$(records "$jr")
[ "$nk" -lt "$nref" ] || say_fail "all $nk points journaled before the kill"
check_interrupted_folder "$tmp/int" sweep.csv complete
echo "ok: kill -9 with $nk of $nref points journaled, sweep.csv absent, sweep.csv.partial kept"

# 2. a resume with another model parameter or other sweep options is refused: exit 2,
#    the message names the journal, and the journal is left as it was
cp "$jr" "$tmp/journal.before"
for change in "--set max_steps=99999" "--set sweep.tol=0.2"; do
  # shellcheck disable=SC2086
  "$exe" "${args[@]}" $change --resume -o "$tmp/int" >"$tmp/bad.out" 2>&1
  st=$?
  [ $st -eq 2 ] || say_fail "resume with '$change' exited $st (expected 2)"
  grep -qF "$tmp/int/sweep.journal" "$tmp/bad.out" || say_fail "message does not name the journal: $(cat "$tmp/bad.out")"
  grep -qE "Sanitizer|runtime error|Segmentation|Aborted" "$tmp/bad.out" && say_fail "crash report"
  cmp -s "$jr" "$tmp/journal.before" || say_fail "a refused resume changed the journal"
  echo "ok: resume with '$change' refused: $(grep -F error: "$tmp/bad.out" | cut -c1-150)..."
done

# 3. resume: the recorded points are taken, the rest is run
if ! "$exe" "${args[@]}" --resume -o "$tmp/int" >"$tmp/b.out" 2>&1; then
  say_fail "--resume failed"; cat "$tmp/b.out"; exit 1
fi
[ -e "$tmp/int/sweep.csv.partial" ] && say_fail "sweep.csv.partial left after a complete sweep"
used=$(json_value "$tmp/int/summary.json" resumed_points)
[ "$used" = "$nk" ] || say_fail "resumed_points = $used, journal held $nk"
[ "$(records "$jr")" -eq "$nref" ] || say_fail "journal holds $(records "$jr") points, not $nref"
if cmp -s <(strip_wall "$tmp/ref/sweep.csv") <(strip_wall "$tmp/int/sweep.csv"); then
  echo "ok: resumed sweep.csv = uninterrupted one ($nref points, $used from the journal; all columns but wall_time_s)"
else
  say_fail "resumed sweep.csv differs"; diff <(strip_wall "$tmp/ref/sweep.csv") <(strip_wall "$tmp/int/sweep.csv")
fi
for k in critical_value bracket_lo bracket_hi stop points failed rounds complete; do
  a=$(json_value "$tmp/ref/summary.json" $k); b=$(json_value "$tmp/int/summary.json" $k)
  [ -n "$a" ] && [ "$a" = "$b" ] || say_fail "summary $k: resumed '$b' vs uninterrupted '$a'"
done
echo "ok: critical_value $(json_value "$tmp/int/summary.json" critical_value) in [$(json_value "$tmp/int/summary.json" bracket_lo), $(json_value "$tmp/int/summary.json" bracket_hi)], identical"
# the threshold itself (docs/sweep.md, Simo & Vu-Quoc's case): peak 0.4007 m at omega_s = 4
awk -v c="$(json_value "$tmp/int/summary.json" critical_value)" 'BEGIN { exit !(c > 3.8 && c < 4.0) }' ||
  say_fail "critical omega_s outside (3.8, 4.0)"

# 4. resuming the complete sweep evaluates nothing and writes the same table again
"$exe" "${args[@]}" --resume -o "$tmp/int" >"$tmp/c.out" 2>&1 || say_fail "resume of a complete sweep failed"
[ "$(json_value "$tmp/int/summary.json" resumed_points)" = "$nref" ] || say_fail "complete sweep re-evaluated points"
cmp -s <(strip_wall "$tmp/ref/sweep.csv") <(strip_wall "$tmp/int/sweep.csv") || say_fail "second resume changed sweep.csv"

# 5. --resume into a folder without a journal (stopped before its first point): the
#    sweep starts from the beginning with a notice naming the journal, and gives the
#    uninterrupted result
mkdir -p "$tmp/empty"
"$exe" "${args[@]}" --resume -o "$tmp/empty" >"$tmp/e.out" 2>&1
st=$?
[ $st -eq 0 ] || say_fail "--resume without a journal exited $st (expected 0)"
grep -qF "sweep.journal" "$tmp/e.out" || say_fail "no journal named: $(cat "$tmp/e.out")"
cmp -s <(strip_wall "$tmp/ref/sweep.csv") <(strip_wall "$tmp/empty/sweep.csv") ||
  say_fail "a sweep resumed without a journal differs from the uninterrupted one"
[ $fail -eq 0 ] && echo "ok: sweep killed with kill -9 resumes to the uninterrupted result"
exit $fail
