#!/usr/bin/env bash
# Builds newlib (libc + libm only) from Debian's newlib-source for a pure SPARC V8 LEON2, once.
# Usage: scripts/leon2/build-newlib.sh [PREFIX]   (default build-leon2/newlib; LEON2_JOBS=2)
# Skips the build when PREFIX/.stamp matches the tarball and this script's flags.
set -euo pipefail
source "$(dirname "$0")/common.sh"
PREFIX=${1:-$LEON2_NEWLIB}
JOBS=${LEON2_JOBS:-2}
TARBALL=$(ls /usr/src/newlib/newlib-*.tar.* 2>/dev/null | head -n1 || true)
[[ -n "$TARBALL" ]] || { echo "build-newlib: no /usr/src/newlib/newlib-*.tar.*: install the Debian package newlib-source" >&2; exit 2; }
leon2_need "$LEON2_CC" g++-12-sparc64-linux-gnu

# -g0 -O2; no I/O of wide chars, no supplied syscalls (the run-time provides them), no threads.
TFLAGS="$LEON2_ARCH $LEON2_UNDEF -O2 -g0 -nostdinc -isystem $LEON2_GCC_INC"
CONF=(--target=sparc-leon-elf --prefix="$PREFIX" --disable-multilib --disable-nls
  --disable-newlib-supplied-syscalls --disable-newlib-multithread --disable-newlib-wide-orient
  --enable-newlib-global-atexit --disable-newlib-fvwrite-in-streamio --enable-lite-exit
  --disable-newlib-unbuf-stream-opt --enable-newlib-nano-malloc --disable-libgloss)
# One build at a time per prefix (parallel test runs of several build trees share the cache).
mkdir -p "$(dirname "$PREFIX")"
exec 9>"$PREFIX.lock"
flock 9
STAMP="$(basename "$TARBALL") $(stat -c %s "$TARBALL") | $TFLAGS | ${CONF[*]:2}"
if [[ -f "$PREFIX/.stamp" && "$(cat "$PREFIX/.stamp")" == "$STAMP" ]]; then
  echo "build-newlib: up to date in $PREFIX"; exit 0
fi

WORK="$PREFIX.build"
rm -rf "$WORK"; mkdir -p "$WORK/src" "$WORK/obj"
tar xf "$TARBALL" -C "$WORK/src"
SRC=$(find "$WORK/src" -mindepth 1 -maxdepth 1 -type d | head -n1)
B=$LEON2_BINPFX
cd "$WORK/obj"
echo "build-newlib: configuring (log: $WORK/obj/build.log)"
"$SRC/configure" "${CONF[@]}" \
  CC_FOR_TARGET="$LEON2_CC" CXX_FOR_TARGET="$LEON2_CXX" CFLAGS_FOR_TARGET="$TFLAGS" \
  AR_FOR_TARGET=${B}ar AS_FOR_TARGET="${B}as --32 -Av8" LD_FOR_TARGET="${B}ld -m elf32_sparc" \
  NM_FOR_TARGET=${B}nm RANLIB_FOR_TARGET=${B}ranlib OBJDUMP_FOR_TARGET=${B}objdump \
  READELF_FOR_TARGET=${B}readelf STRIP_FOR_TARGET=${B}strip >build.log 2>&1
echo "build-newlib: building libc and libm with -j$JOBS"
make -j"$JOBS" all-target-newlib >>build.log 2>&1 || { tail -n 40 build.log >&2; exit 1; }
# Staged install, then swapped in: a previous install stays usable until the new one is ready.
make install-target-newlib DESTDIR="$WORK/stage" >>build.log 2>&1 || { tail -n 40 build.log >&2; exit 1; }
rm -rf "$PREFIX"
mv "$WORK/stage$PREFIX" "$PREFIX"
# The install puts the target files in PREFIX/sparc-leon-elf/{include,lib}.
"$LEON2_DIR/check-v8.sh" "$PREFIX/sparc-leon-elf/lib/libc.a" "$PREFIX/sparc-leon-elf/lib/libm.a"
echo "$STAMP" >"$PREFIX/.stamp"
rm -rf "$WORK"
echo "build-newlib: installed in $PREFIX/sparc-leon-elf"
