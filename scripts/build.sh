#!/usr/bin/env bash
# Installs what is missing (Debian packages) and builds the project into build/; with --leon2
# also QEMU and newlib-source, and the LEON2 guest images into build/leon2 (target gnc_leon2_guest).
# Usage: scripts/build.sh [--leon2]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh" "$@"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" -j"$jobs"
if [[ "${1:-}" == "--leon2" ]]; then
  cmake --build "$here/build" --target gnc_leon2_guest
fi
