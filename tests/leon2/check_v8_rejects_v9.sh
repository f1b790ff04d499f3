#!/usr/bin/env bash
# The pure-V8 check must reject a V9 (V8+) object, alone and inside an archive, and name it;
# build.sh must refuse to link it. Usage: tests/leon2/check_v8_rejects_v9.sh WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
S=$here/../../scripts/leon2
W=${1:?usage: check_v8_rejects_v9.sh WORKDIR}
mkdir -p "$W"
# A 64-bit multiply compiled V8+ uses the V9 mulx instruction: the object is marked "Sparc v8+".
echo 'long long f(long long a, long long b) { return a * b; }' >"$W/v9.c"
sparc64-linux-gnu-gcc-12 -m32 -mcpu=ultrasparc -mv8plus -O2 -c "$W/v9.c" -o "$W/v9.o"
echo 'int g(int a) { return a + 1; }' >"$W/v8.c"
sparc64-linux-gnu-gcc-12 -m32 -mcpu=leon -O2 -c "$W/v8.c" -o "$W/v8.o"
rm -f "$W/mixed.a"
sparc64-linux-gnu-ar rcs "$W/mixed.a" "$W/v8.o" "$W/v9.o"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$S/check-v8.sh" "$W/v8.o" >/dev/null || fail "a pure V8 object was rejected"
if out=$("$S/check-v8.sh" "$W/v9.o" 2>&1); then fail "a V8+ object passed: $out"; fi
grep -q 'v9.o: Machine "Sparc v8+"' <<<"$out" || fail "the offender is not named: $out"
if out=$("$S/check-v8.sh" "$W/mixed.a" 2>&1); then fail "an archive with a V8+ member passed"; fi
grep -q 'mixed.a(v9.o)' <<<"$out" || fail "the archive member is not named: $out"
grep -q 'v8.o)' <<<"$out" && fail "the V8 member was reported: $out"
if out=$("$S/build.sh" --user -o "$W/bad.elf" "$W/v9.o" 2>&1); then fail "build.sh linked a V8+ object"; fi
grep -q 'v9.o' <<<"$out" || fail "build.sh did not name the offender: $out"
echo "check_v8_rejects_v9: ok"
