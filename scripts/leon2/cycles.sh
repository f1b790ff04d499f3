#!/usr/bin/env bash
# Turns the icount plugin's per-class counts into estimated LEON2 cycles and time.
# Usage: scripts/leon2/cycles.sh ICOUNT_FILE [MODEL] [MHZ]
#   MODEL defaults to scripts/leon2/cycle-model.txt, MHZ to 80 (the thesis's LEON2 board).
# Prints per interval: call N instructions cycles microseconds; then the mean and maximum.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
IN=${1:?usage: cycles.sh ICOUNT_FILE [MODEL] [MHZ]}
MODEL=${2:-$here/cycle-model.txt}
MHZ=${3:-80}
awk -v mhz="$MHZ" -v model="$MODEL" -v input="$IN" '
  FNR == NR {
    sub(/#.*/, "")
    if (NF == 0) next
    if (NF != 2 || $2 !~ /^[0-9.]+$/) { printf "cycles.sh: %s:%d: expected CLASS CYCLES\n", model, FNR > "/dev/stderr"; bad = 1; exit 2 }
    cyc[$1] = $2; next
  }
  /^# icount/ {
    for (i = 5; i <= NF; i++) {
      name[i] = $i
      if (!($i in cyc)) { printf "cycles.sh: %s: no cycles for class %s\n", model, $i > "/dev/stderr"; bad = 1; exit 2 }
    }
    header = 1; next
  }
  /^call / {
    if (!header) { printf "cycles.sh: %s:%d: call line before the # icount header\n", input, FNR > "/dev/stderr"; bad = 1; exit 2 }
    c = 0
    for (i = 4; i <= NF; i++) c += $i * cyc[name[i + 1]]
    us = c / mhz
    printf "call %s instructions %d cycles %d time_us %.3f\n", $2, $3, c, us
    n++; sum += us; if (us > max) max = us
    next
  }
  END {
    if (bad) exit 2
    if (n == 0) { print "cycles.sh: no intervals in " input > "/dev/stderr"; exit 1 }
    printf "intervals %d mean_us %.3f max_us %.3f at %g MHz\n", n, sum / n, max, mhz
  }' "$MODEL" "$IN"
