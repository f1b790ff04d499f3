#!/usr/bin/env bash
# The tests: set up (packages incl. the LEON2 cross tools and QEMU, build) and run the whole
# suite with ctest. Extra arguments go to ctest (e.g. -R models).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" --leon2
cd "$here/build"
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900 "$@"
