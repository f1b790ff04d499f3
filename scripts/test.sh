#!/usr/bin/env bash
# The tests: set up (packages incl. the LEON2 cross tools and QEMU, build) and run the whole
# suite with ctest; then the sanitized build (scripts/sanitize.sh: the in-process unit tests
# under AddressSanitizer and UndefinedBehaviorSanitizer, and every fuzz harness over its seeds and
# reproducers) and each fuzz harness for 10 s, two at a time (scripts/fuzz.sh, corpus in a
# temporary folder).
# Extra arguments go to ctest (e.g. -R models) and run only that part of the suite, without the
# sanitized build and the fuzzing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" --leon2
cd "$here/build"
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900 "$@"
if (($#)); then
  exit 0
fi
"$here/scripts/sanitize.sh"
corpus="$(mktemp -d)"
trap 'rm -rf "$corpus"' EXIT
"$here/scripts/fuzz.sh" --no-build --time 10 --parallel 2 --seed 1 --corpus "$corpus"
