# SPDX-License-Identifier: GPL-3.0-or-later
# Shell helpers of the interruption tests: start in the background, poll a file, kill, compare.
# Sourced by test_kill_*.sh and test_failures.sh; expects $tmp and sets/uses $fail.

fail=0
say_fail() { echo "FAIL: $*"; fail=1; }

# size of a file in bytes (0 when absent)
fsize() { if [ -f "$1" ]; then stat -c %s "$1"; else echo 0; fi; }

# size_gt FILE N: FILE holds more than N bytes (a condition for wait_for)
size_gt() { [ "$(fsize "$1")" -gt "$2" ]; }

# lines_gt FILE N: FILE holds more than N lines
lines_gt() { [ "$(flines "$1")" -gt "$2" ]; }

# number of lines of a file (0 when absent)
flines() { if [ -f "$1" ]; then wc -l <"$1"; else echo 0; fi; }

# wait_for PID TIMEOUT_S CMD...: poll CMD every 10 ms until it succeeds (0), the process
# PID ends (1) or TIMEOUT_S passes (2). Polling, not a blind sleep: the point at which
# we interrupt is a state of the result folder, not a wall-clock guess.
wait_for() {
  local pid=$1 limit=$2
  shift 2
  local t0=$SECONDS
  while :; do
    if "$@"; then return 0; fi
    if ! kill -0 "$pid" 2>/dev/null; then return 1; fi
    if [ $((SECONDS - t0)) -ge "$limit" ]; then return 2; fi
    sleep 0.01
  done
}

# kill_hard PID: SIGKILL and reap; the exit status must be 137 (128 + 9)
kill_hard() {
  kill -9 "$1" 2>/dev/null
  wait "$1" 2>/dev/null
  local st=$?
  [ "$st" -eq 137 ] || say_fail "process $1 ended with status $st, not by SIGKILL (137)"
}

# json_value FILE KEY: the first scalar value of "KEY" in a summary.json (no quotes)
json_value() {
  sed -n "s/^ *\"$2\": *\"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" "$1" | head -1
}

# close_rel A B REL ABS: |A - B| <= REL * max(|A|, |B|) + ABS
close_rel() {
  awk -v a="$1" -v b="$2" -v r="$3" -v s="$4" 'BEGIN {
    d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); n = (b < 0 ? -b : b); if (n > m) m = n;
    exit !(d <= r * m + s) }'
}

# an interrupted folder must not hold a table that looks complete, nor a summary
# that says it is: TABLE must be absent, TABLE.partial present, summary.json absent
# or `"complete": false` (KEY_FALSE: the key that must read false when present)
check_interrupted_folder() {
  local dir=$1 table=$2 key=$3
  [ -e "$dir/$table" ] && say_fail "$dir/$table exists while the study is interrupted"
  [ -s "$dir/$table.partial" ] || say_fail "$dir/$table.partial missing after the interruption"
  if [ -f "$dir/summary.json" ]; then
    local v
    v=$(json_value "$dir/summary.json" "$key")
    [ "$v" = "false" ] || say_fail "$dir/summary.json of an interrupted study has $key = '$v'"
  fi
  return 0
}
