#!/usr/bin/env bash
# The sanitized build and its tests. One clang build tree, build-fuzz/, with AddressSanitizer,
# UndefinedBehaviorSanitizer (halting at the first error) and libFuzzer's instrumentation
# (GNC_FUZZ; tests/fuzz, docs/testing.md) builds only what this run needs (target gnc_sanitized:
# the in-process unit tests and the fuzz harnesses), then runs those unit tests and every harness
# once over its seeds and reproducers (CTest labels sanitized and fuzz_regression).
# Usage: scripts/sanitize.sh [--build-only] [ctest arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-fuzz"
"$here/scripts/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# -O1 with line tables: readable sanitizer reports at a modest build cost; assertions stay on
# (no NDEBUG), so Eigen checks every index.
cmake -S "$here" -B "$build" -DGNC_FUZZ=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target gnc_sanitized
if [[ "${1:-}" == "--build-only" ]]; then
  exit 0
fi
cd "$build"
ctest --output-on-failure -j"$jobs" -L 'sanitized|fuzz_regression' --timeout 900 "$@"
