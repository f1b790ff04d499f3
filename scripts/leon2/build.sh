#!/usr/bin/env bash
# Builds a LEON2 (pure SPARC V8) ELF image from sources, objects and archives.
# Usage: scripts/leon2/build.sh [--bare|--user] [-o OUT.elf] [-IDIR|-DDEF|-O...] FILE...
#   --bare  (default) bare metal for qemu-system-sparc -M leon3_generic -cpu LEON2 (also writes
#           the boot ROM next to the run-time: build-leon2/rt-bare/rom.bin)
#   --user  Linux user mode for qemu-sparc -cpu LEON2 (stdin/stdout)
#   --objects DIR  only compile the sources into DIR (NAME.o each); link them later into both
#           variants (the same objects run bare metal and in user mode)
#   --whole-archive  link every member of the archives (no section GC): finds every undefined
#           symbol of a library, used by scripts/check-portable.sh
#   -Wl,... linker options, kept in their place among the inputs (e.g. --start-group)
#   FILE    .c .cpp .cc .S sources (compiled here), .o objects, .a archives (e.g. from the
#           build-sparc CMake tree configured with scripts/leon2/sparc-leon.cmake)
# Fails unless the image and everything linked is pure V8 (readelf -h: Machine "Sparc").
set -euo pipefail
source "$(dirname "$0")/common.sh"
leon2_need "$LEON2_CXX" g++-12-sparc64-linux-gnu
VARIANT=bare OUT=a.elf WHOLE=0 OBJONLY=""
EXTRA=() INPUTS=()
while (($#)); do
  case "$1" in
    --bare) VARIANT=bare ;;
    --user) VARIANT=user ;;
    --whole-archive) WHOLE=1 ;;
    --objects) OBJONLY=$2; shift ;;
    -Wl,*) INPUTS+=("$1") ;; # linker options stay in place among the inputs
    -o) OUT=$2; shift ;;
    -isystem) EXTRA+=("$1" "$2"); shift ;;
    -*) EXTRA+=("$1") ;;
    *) INPUTS+=("$1") ;;
  esac
  shift
done
((${#INPUTS[@]})) || { echo "build.sh: no input files (see the usage at the top of $0)" >&2; exit 2; }
"$LEON2_DIR/build-newlib.sh" >/dev/null
RT=$LEON2_DIR/rt
RTB=$LEON2_BUILD/rt-$VARIANT
"$LEON2_DIR/build-rt.sh" "$VARIANT"

if [[ -n "$OBJONLY" ]]; then
  OBJDIR=$OBJONLY
  mkdir -p "$OBJDIR"
else
  OBJDIR=$(mktemp -d "${TMPDIR:-/tmp}/leon2-build.XXXXXX")
  trap 'rm -rf "$OBJDIR"' EXIT
fi
LINK=()
i=0
for f in "${INPUTS[@]}"; do
  if [[ $f == -Wl,* ]]; then LINK+=("$f"); continue; fi
  [[ -f "$f" ]] || { echo "build.sh: $f: no such file" >&2; exit 2; }
  if [[ -n "$OBJONLY" ]]; then o=$OBJDIR/$(basename "${f%.*}").o; else o=$OBJDIR/$i-$(basename "${f%.*}").o; fi
  i=$((i + 1))
  case "$f" in
    *.c|*.S) $LEON2_CC $LEON2_CFLAGS -I"$RT" "${EXTRA[@]}" -c "$f" -o "$o" ;;
    *.cpp|*.cc|*.cxx) $LEON2_CXX $LEON2_CXXFLAGS -I"$RT" "${EXTRA[@]}" -c "$f" -o "$o" ;;
    *.o) o=$f ;;
    *.a) o=$f
      if ((WHOLE)); then LINK+=(-Wl,--whole-archive "$f" -Wl,--no-whole-archive); continue; fi ;;
    *) echo "build.sh: $f: unknown file type" >&2; exit 2 ;;
  esac
  LINK+=("$o")
done
# Pure-V8 check of every input before linking, so the offender is named.
INFILES=()
for f in "${LINK[@]}"; do [[ $f == -Wl,* ]] || INFILES+=("$f"); done
"$LEON2_DIR/check-v8.sh" "${INFILES[@]}" >/dev/null
if [[ -n "$OBJONLY" ]]; then
  echo "build.sh: objects in $OBJDIR (pure V8)"
  exit 0
fi
GC=-Wl,--gc-sections
((WHOLE)) && GC=-Wl,--no-gc-sections
NL=$LEON2_NEWLIB/sparc-leon-elf/lib
if [[ $VARIANT == bare ]]; then
  # The linker script discards .note sections: no build id to ask for.
  LDARGS=(-T "$RT/leon2-bare.ld" -Wl,--build-id=none "$RTB/start.o")
else
  LDARGS=(-Wl,-e,_start "$RTB/start.o")
fi
# The run-time archive holds the V8 helpers, so they resolve before Debian's V9 libgcc.a.
$LEON2_CXX -m32 -mcpu=leon -mlong-double-64 -static -nostdlib -no-pie $GC -Wl,-Map,"$OUT.map" \
  "${LDARGS[@]}" "${LINK[@]}" \
  -Wl,--start-group "$RTB/libleon2rt.a" "$NL/libm.a" "$NL/libc.a" -Wl,--end-group "$LEON2_LIBGCC" -o "$OUT"
"$LEON2_DIR/check-v8.sh" "$OUT" >/dev/null
echo "build.sh: $OUT ($VARIANT, pure V8)"
