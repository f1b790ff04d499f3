#!/usr/bin/env bash
# Compiles every flight library (libs/flight/*) with the LEON2 flight configuration:
# SPARC cross compiler -mcpu=leon, newlib, -fno-exceptions -fno-rtti (scripts/leon2/sparc-leon.cmake),
# configured with -DGNC_PORTABLE_ONLY=ON, then checks that every archive is pure SPARC V8 and
# that all of their members link into a LEON2 image (no undefined symbols).
# Usage: scripts/check-portable.sh [BUILD_DIR]   (default build-sparc; LEON2_JOBS=2)
# Exit status 77 (CTest: skipped) when the cross compiler is missing, naming the package.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build-sparc}
if ! command -v sparc64-linux-gnu-g++-12 >/dev/null 2>&1; then
  echo "check-portable: sparc64-linux-gnu-g++-12 not found: install the Debian packages g++-12-sparc64-linux-gnu lib32stdc++-12-dev-sparc64-cross (scripts/install-deps.sh --leon2)" >&2
  exit 77
fi
if ! ls /usr/src/newlib/newlib-*.tar.* >/dev/null 2>&1; then
  echo "check-portable: /usr/src/newlib has no newlib source: install the Debian package newlib-source" >&2
  exit 77
fi
"$root/scripts/leon2/build-newlib.sh" >/dev/null
cmake -S "$root" -B "$out" -DGNC_PORTABLE_ONLY=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_TOOLCHAIN_FILE="$root/scripts/leon2/sparc-leon.cmake" >"$out.configure.log" 2>&1 ||
  { cat "$out.configure.log" >&2; echo "check-portable: configure failed" >&2; exit 1; }
cmake --build "$out" -j"${LEON2_JOBS:-2}" >"$out.build.log" 2>&1 ||
  { grep -E -B2 -A6 'error|Error' "$out.build.log" | head -n 80 >&2
    echo "check-portable: FAILED: a flight library does not compile for LEON2 (log: $out.build.log)" >&2; exit 1; }
libs=$(find "$out" -name '*.a' | sort)
[[ -n "$libs" ]] || { echo "check-portable: no libraries built in $out" >&2; exit 1; }
"$root/scripts/leon2/check-v8.sh" $libs >/dev/null
# Every member of every library must also link against the LEON2 run-time (newlib, the V8
# helpers, no libstdc++.a): an undefined symbol here would break the flight image.
echo 'int main(void) { return 0; }' >"$out/link_main.c"
"$root/scripts/leon2/build.sh" --user --whole-archive -o "$out/link_check.elf" "$out/link_main.c" $libs >"$out.link.log" 2>&1 ||
  { grep -E 'undefined reference|multiple definition|error' "$out.link.log" | sort -u | head -n 40 >&2
    echo "check-portable: FAILED: the flight libraries do not link against the LEON2 run-time (log: $out.link.log)" >&2; exit 1; }
echo "check-portable: $(echo "$libs" | wc -l) flight libraries compile and link for LEON2 (pure V8):" $(basename -a $libs)
