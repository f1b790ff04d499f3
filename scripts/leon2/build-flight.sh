#!/usr/bin/env bash
# Builds a LEON2 image of the given sources against all the project's flight libraries:
# compiles libs/flight/* with scripts/check-portable.sh (incremental) and links the
# archives (one group: any order) with their include directories and Eigen.
# Usage: scripts/leon2/build-flight.sh [--bare|--user] -o OUT.elf [flags] SOURCES...
#   LEON2_PORTABLE_BUILD: the portable build tree (default build-sparc in the source tree)
set -euo pipefail
source "$(dirname "$0")/common.sh"
PB=${LEON2_PORTABLE_BUILD:-$LEON2_ROOT/build-sparc}
"$LEON2_ROOT/scripts/check-portable.sh" "$PB" >/dev/null
INCS=(-isystem /usr/include/eigen3)
for d in "$LEON2_ROOT"/libs/flight/*/; do
  [[ -d "$d/include" ]] && INCS+=(-I"${d%/}/include")
done
mapfile -t LIBS < <(find "$PB" -name '*.a' -not -path '*/CMakeFiles/*' | sort)
exec "$LEON2_DIR/build.sh" "${INCS[@]}" "$@" -Wl,--start-group "${LIBS[@]}" -Wl,--end-group
