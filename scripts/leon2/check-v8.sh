#!/usr/bin/env bash
# Fails unless every given ELF file (image, object or archive member) is pure SPARC V8:
# readelf -h must say Machine "Sparc" (a V9 object makes it "Sparc v8+") and e_flags must carry
# none of the V8+ bits (EF_SPARC_32PLUS 0x100, SUN_US1 0x200, HAL_R1 0x400, SUN_US3 0x800).
# Usage: scripts/leon2/check-v8.sh FILE...
set -euo pipefail
source "$(dirname "$0")/common.sh"
leon2_need ${LEON2_BINPFX}readelf binutils-sparc64-linux-gnu
bad=0
for f in "$@"; do
  [[ -f "$f" ]] || { echo "check-v8: $f: no such file" >&2; bad=1; continue; }
  out=$(LC_ALL=C ${LEON2_BINPFX}readelf -h "$f" 2>&1) || { echo "check-v8: $f: readelf failed: $out" >&2; bad=1; continue; }
  # One "File:" line per archive member; a plain ELF has none, so name it after the file.
  res=$(awk -v top="$f" '
    BEGIN { cur = top; n = 0 }
    /^File: / { cur = substr($0, 7) }
    /^ *Machine:/ { m = $0; sub(/^ *Machine: */, "", m); n++ }
    /^ *Flags:/ { print cur "|" m "|" $2 }
    END { if (n == 0) print top "|none|0x0" }' <<<"$out" |
    while IFS='|' read -r name mach flags; do
      if [[ "$mach" != "Sparc" ]]; then echo "$name: Machine \"$mach\" (not pure V8)"
      elif (( (flags & 0xf00) != 0 )); then echo "$name: V8+ e_flags $flags"; fi
    done)
  if [[ -n "$res" ]]; then echo "$res" | sed 's/^/check-v8: /' >&2; bad=1; fi
done
if ((bad)); then echo "check-v8: FAILED: the image is not pure SPARC V8 (LEON2)" >&2; exit 1; fi
echo "check-v8: pure V8 (Machine \"Sparc\"): $*"
