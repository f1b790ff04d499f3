#!/usr/bin/env bash
# Builds the LEON2 run-time of one variant into build-leon2/rt-VARIANT (start.o, libleon2rt.a,
# and for bare metal the boot ROM rom.bin). Rebuilds only when a source is newer.
# Usage: scripts/leon2/build-rt.sh bare|user
set -euo pipefail
source "$(dirname "$0")/common.sh"
VARIANT=${1:?usage: build-rt.sh bare|user}
RT=$LEON2_DIR/rt
OUT=$LEON2_BUILD/rt-$VARIANT
COMMON=(markers.c sys_common.c v8_helpers.c cxx_support.cpp)
case "$VARIANT" in
  bare) SRCS=("${COMMON[@]}" sys_bare.c apbuart.c) START=start_bare.S ;;
  user) SRCS=("${COMMON[@]}" sys_user.c) START=start_user.S ;;
  *) echo "build-rt.sh: unknown variant '$VARIANT' (bare|user)" >&2; exit 2 ;;
esac
mkdir -p "$LEON2_BUILD"
exec 9>"$OUT.lock"
flock 9 # concurrent builds (parallel tests) wait for the first one
newest=$(ls -t "$RT"/* "$LEON2_DIR"/common.sh "$LEON2_DIR"/shim/*/* "$0" 2>/dev/null | head -n1)
if [[ -f "$OUT/libleon2rt.a" && "$OUT/libleon2rt.a" -nt "$newest" && "$OUT/libleon2rt.a" -nt "$LEON2_NEWLIB/.stamp" ]]; then
  exit 0
fi
rm -rf "$OUT"; mkdir -p "$OUT"
objs=()
for s in "${SRCS[@]}"; do
  o=$OUT/${s%.*}.o
  case "$s" in
    *.c) $LEON2_CC $LEON2_CFLAGS -Wall -Wextra -c "$RT/$s" -o "$o" ;;
    *.cpp) $LEON2_CXX $LEON2_CXXFLAGS -Wall -Wextra -c "$RT/$s" -o "$o" ;;
  esac
  objs+=("$o")
done
$LEON2_CC $LEON2_CFLAGS -c "$RT/$START" -o "$OUT/start.o"
# The helpers must not call libgcc (they would call themselves or V9 code).
if ${LEON2_BINPFX}nm -u "$OUT/v8_helpers.o" | grep -q .; then
  echo "build-rt.sh: v8_helpers.o calls out: $(${LEON2_BINPFX}nm -u "$OUT/v8_helpers.o" | tr '\n' ' ')" >&2; exit 1
fi
${LEON2_BINPFX}ar rcs "$OUT/libleon2rt.a" "${objs[@]}"
if [[ $VARIANT == bare ]]; then
  $LEON2_CC $LEON2_CFLAGS -c "$RT/rom.S" -o "$OUT/rom.o"
  ${LEON2_BINPFX}ld -m elf32_sparc -Ttext=0 -e _start "$OUT/rom.o" -o "$OUT/rom.elf"
  ${LEON2_BINPFX}objcopy -O binary "$OUT/rom.elf" "$OUT/rom.bin"
fi
"$LEON2_DIR/check-v8.sh" "$OUT/start.o" "$OUT/libleon2rt.a" >/dev/null
