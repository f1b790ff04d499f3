#!/usr/bin/env bash
# Builds the LEON2 bench guest of the online feedback law (user mode, pure V8):
#   OUTDIR/gnc_bench_guest_user.elf  (scripts/leon2/guest_bench/main.cpp; gnc bench leon2 CATALOG)
# Sources: the guest and the flight libraries it needs (libs/flight: msg, models, guidance, wire,
# sensitivity, entry, feedback_law; the header-only rocket-car problem of
# libs/offline/rocket_car), compiled directly; host-only
# sources of those folders (HOST_ONLY) are left out.
# Usage: scripts/leon2/build-guest-bench.sh OUTDIR (the CMake target gnc_leon2_guest runs it into
# BUILD/leon2). Skipped when the image is newer than every source.
set -euo pipefail
source "$(dirname "$0")/common.sh"
OUT=${1:?usage: build-guest-bench.sh OUTDIR}
R=$LEON2_ROOT
LIBS=(msg models guidance wire sensitivity entry feedback_law)
mkdir -p "$OUT"
exec 9>"$OUT/.build-bench.lock"
flock 9
srcs=("$LEON2_DIR/guest_bench/main.cpp")
incs=(-isystem /usr/include/eigen3 -I"$R/libs/offline/rocket_car/include")
dirs=("$R/libs/offline/rocket_car/include")
for l in "${LIBS[@]}"; do
  incs+=(-I"$R/libs/flight/$l/include")
  dirs+=("$R/libs/flight/$l")
  while IFS= read -r f; do srcs+=("$f"); done < <(lib_sources "$l")
done
IMG=$OUT/gnc_bench_guest_user.elf
newest=$(find "${srcs[@]}" "${dirs[@]}" "$LEON2_DIR/rt" "$LEON2_DIR"/*.sh -type f -printf '%T@\n' | sort -n | tail -1)
if [[ -f "$IMG" ]] && [[ $(stat -c %Y "$IMG") -ge ${newest%.*} ]]; then
  echo "build-guest-bench: up to date: $IMG"
  exit 0
fi
OBJ=$OUT/obj-bench
rm -rf "$OBJ"
objs=()
compile_guest "$OBJ" "$LEON2_DIR/guest_bench/main.cpp" "${LIBS[@]}"
"$LEON2_DIR/build.sh" --user -o "$IMG" "${objs[@]}"
