# Shared settings of the LEON2 scripts (sourced, not run).
# LEON2 is a 32-bit SPARC V8 core: -mcpu=leon (not leon3: that emits CASA), no PIC, no SSP.
LEON2_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
LEON2_ROOT=$(cd "$LEON2_DIR/../.." && pwd)
LEON2_BUILD=${LEON2_BUILD:-$LEON2_ROOT/build-leon2}
LEON2_NEWLIB=${LEON2_NEWLIB:-$LEON2_BUILD/newlib}
LEON2_CC=${LEON2_CC:-sparc64-linux-gnu-gcc-12}
LEON2_CXX=${LEON2_CXX:-sparc64-linux-gnu-g++-12}
LEON2_BINPFX=sparc64-linux-gnu-
# The cross compiler targets Linux: drop the Linux/Unix predefines so that newlib and the
# libstdc++ headers take their bare-metal paths.
LEON2_UNDEF="-U__linux__ -U__linux -Ulinux -U__gnu_linux__ -U__unix__ -U__unix -Uunix"
LEON2_ARCH="-m32 -mcpu=leon -mlong-double-64 -fno-pie -fno-pic -fno-stack-protector -ffp-contract=off"
LEON2_GCC_INC=$($LEON2_CC -m32 -print-file-name=include 2>/dev/null || true)

# Exits with a message naming the Debian package when a tool is missing.
leon2_need() { # tool package
  command -v "$1" >/dev/null 2>&1 || { echo "leon2: '$1' not found: install the Debian package $2" >&2; exit 2; }
}

# Compiler flags of everything in a LEON2 image: newlib headers and the shim headers instead of
# glibc's, Debian's libstdc++ headers (headers only: no libstdc++.a is linked), no exceptions or
# RTTI, no vectorisation (bit-identical results with the host build), NDEBUG as in the host's
# Release build (Eigen's index checks off; scripts/sanitize.sh keeps them on the host).
LEON2_CXXINC=/usr/sparc64-linux-gnu/include/c++/12
LEON2_INCS="-nostdinc -isystem $LEON2_DIR/shim -isystem $LEON2_CXXINC -isystem $LEON2_CXXINC/sparc64-linux-gnu/32 -isystem $LEON2_CXXINC/backward -isystem $LEON2_GCC_INC -isystem $LEON2_NEWLIB/sparc-leon-elf/include"
LEON2_CFLAGS="$LEON2_ARCH $LEON2_UNDEF $LEON2_INCS -O2 -fno-asynchronous-unwind-tables -DNDEBUG -DEIGEN_NO_IO -DEIGEN_DONT_VECTORIZE"
LEON2_CXXFLAGS="$LEON2_CFLAGS -nostdinc++ -std=c++17 -fno-exceptions -fno-rtti -fno-threadsafe-statics"
LEON2_LIBGCC=$($LEON2_CC -m32 -print-libgcc-file-name 2>/dev/null || true)

# The flight library sources a guest compiles: every .cpp of libs/flight/NAME/src except the
# host-only file I/O (exceptions; gnc_models_io, gnc_catalog_file).
HOST_ONLY='/(csv_loaders|catalog_file)\.cpp$'
lib_sources() { find "$LEON2_ROOT/libs/flight/$1/src" -name '*.cpp' | grep -Ev "$HOST_ONLY" | sort; }

# Compiles the guest program MAIN and the sources of the flight libraries LIBS into OBJ (one
# subfolder each) with the caller's include flags `incs` and source lister `lib_sources`;
# appends the objects to the caller's array `objs` (build-guest.sh, build-guest-bench.sh).
compile_guest() { # OBJ MAIN LIBS...
  local obj=$1 main=$2 l
  shift 2
  compile_into() { # subfolder sources...
    local d=$1 f
    shift
    "$LEON2_DIR/build.sh" --objects "$obj/$d" "${incs[@]}" "$@" >/dev/null
    for f in "$@"; do objs+=("$obj/$d/$(basename "${f%.*}").o"); done
  }
  compile_into guest "$main"
  for l in "$@"; do
    mapfile -t ls < <(lib_sources "$l")
    compile_into "$l" "${ls[@]}"
  done
}
