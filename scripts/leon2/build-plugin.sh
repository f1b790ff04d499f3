#!/usr/bin/env bash
# Builds the instruction-counting QEMU plugin with the host C compiler.
# Usage: scripts/leon2/build-plugin.sh [OUT.so]   (default build-leon2/plugin/libleon2icount.so)
set -euo pipefail
source "$(dirname "$0")/common.sh"
OUT=${1:-$LEON2_BUILD/plugin/libleon2icount.so}
SRC=$LEON2_DIR/plugin
if [[ -f "$OUT" && "$OUT" -nt "$SRC/icount.c" && "$OUT" -nt "$SRC/sparc_class.h" && "$OUT" -nt "$SRC/qemu-plugin.h" ]]; then
  echo "$OUT"; exit 0
fi
leon2_need "${CC:-cc}" build-essential
mkdir -p "$(dirname "$OUT")"
# Built under a temporary name and renamed: parallel runs never load a half-written plugin.
"${CC:-cc}" -O2 -Wall -Wextra -std=gnu11 -fPIC -shared -fvisibility=hidden -I"$SRC" "$SRC/icount.c" -o "$OUT.$$"
mv -f "$OUT.$$" "$OUT"
echo "$OUT"
