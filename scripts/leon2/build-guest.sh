#!/usr/bin/env bash
# Builds the LEON2 guidance guest images (pure V8) from one set of objects:
#   OUTDIR/gnc_guest_bare.elf  bare metal, UART link (gnc launch, guidance.target: leon2-qemu)
#   OUTDIR/gnc_guest_user.elf  Linux user mode, stdin/stdout link (qemu-sparc: the fast tests)
#   OUTDIR/rom.bin             the boot ROM of the bare-metal image (scripts/leon2/rt/rom.S)
# Sources: scripts/leon2/guest/main.cpp and the flight libraries it needs (libs/flight: msg,
# models, guidance, wire, sensitivity, entry, feedback_law, trajectory_update, guest), compiled
# directly (independent of the other flight libraries);
# host-only sources of those folders (HOST_ONLY, common.sh) are left out.
# Usage: scripts/leon2/build-guest.sh OUTDIR   (the CMake target gnc_leon2_guest runs it into
# BUILD/leon2). Skipped (exit 0) when the images are newer than every source.
set -euo pipefail
source "$(dirname "$0")/common.sh"
OUT=${1:?usage: build-guest.sh OUTDIR}
R=$LEON2_ROOT
LIBS=(msg models guidance wire sensitivity entry feedback_law trajectory_update guest)
mkdir -p "$OUT"
exec 9>"$OUT/.build.lock"
flock 9
srcs=("$LEON2_DIR/guest/main.cpp")
incs=(-isystem /usr/include/eigen3)
for l in "${LIBS[@]}"; do
  incs+=(-I"$R/libs/flight/$l/include")
  while IFS= read -r f; do srcs+=("$f"); done < <(lib_sources "$l")
done
newest=$(find "${srcs[@]}" "${LIBS[@]/#/$R/libs/flight/}" "$LEON2_DIR/rt" "$LEON2_DIR"/*.sh \
  -type f -printf '%T@\n' | sort -n | tail -1)
up_to_date() { [[ -f "$1" ]] && [[ $(stat -c %Y "$1") -ge ${newest%.*} ]]; }
if up_to_date "$OUT/gnc_guest_bare.elf" && up_to_date "$OUT/gnc_guest_user.elf" && [[ -f "$OUT/rom.bin" ]]; then
  echo "build-guest: up to date: $OUT/gnc_guest_bare.elf $OUT/gnc_guest_user.elf"
  exit 0
fi
OBJ=$OUT/obj
rm -rf "$OBJ"
objs=()
compile_guest "$OBJ" "$LEON2_DIR/guest/main.cpp" "${LIBS[@]}"
"$LEON2_DIR/build.sh" --bare -o "$OUT/gnc_guest_bare.elf" "${objs[@]}"
"$LEON2_DIR/build.sh" --user -o "$OUT/gnc_guest_user.elf" "${objs[@]}"
cp "$LEON2_BUILD/rt-bare/rom.bin" "$OUT/rom.bin"
