#!/usr/bin/env bash
# scripts/leon2/cycles.sh against hand-computed cycle counts, and its error on a bad model.
# Usage: tests/leon2/cycles_test.sh WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
C=$here/../../scripts/leon2/cycles.sh
W=${1:?usage: cycles_test.sh WORKDIR}
mkdir -p "$W"
fail() { echo "FAIL: $*" >&2; exit 1; }
cat >"$W/model.txt" <<'M'
# test model
load 2
fdiv_d 20
other 1
M
cat >"$W/counts.txt" <<'I'
# icount call total load fdiv_d other
call 0 32 10 2 20
call 1 3 0 0 3
I
# call 0: 10*2 + 2*20 + 20*1 = 80 cycles = 1 us at 80 MHz; call 1: 3 cycles = 0.0375 us.
out=$("$C" "$W/counts.txt" "$W/model.txt" 80)
grep -qx 'call 0 instructions 32 cycles 80 time_us 1.000' <<<"$out" || fail "call 0: $out"
grep -qx 'call 1 instructions 3 cycles 3 time_us 0.037' <<<"$out" || grep -qx 'call 1 instructions 3 cycles 3 time_us 0.038' <<<"$out" || fail "call 1: $out"
out=$("$C" "$W/counts.txt" "$W/model.txt" 40)
grep -q 'call 0 instructions 32 cycles 80 time_us 2.000' <<<"$out" || fail "40 MHz: $out"
# The default model covers every class the plugin emits.
"$C" "$W/counts.txt" >/dev/null || fail "default model"
printf 'load two\n' >"$W/bad.txt"
if out=$("$C" "$W/counts.txt" "$W/bad.txt" 2>&1); then fail "bad model accepted"; fi
grep -q 'bad.txt:1: expected CLASS CYCLES' <<<"$out" || fail "bad model message: $out"
printf 'load 2\n' >"$W/short.txt"
if out=$("$C" "$W/counts.txt" "$W/short.txt" 2>&1); then fail "model without fdiv_d accepted"; fi
grep -q 'no cycles for class fdiv_d' <<<"$out" || fail "missing class message: $out"
echo "cycles_test: ok"
