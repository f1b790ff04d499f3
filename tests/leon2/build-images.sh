#!/usr/bin/env bash
# Builds the LEON2 test images into OUTDIR: demo_user.elf, demo_bare.elf, pipe_server.elf,
# pipe_server_bare.elf (the same loop over the UART).
# build.sh fails unless each image and everything linked into it is pure SPARC V8.
# Usage: tests/leon2/build-images.sh OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
B=$here/../../scripts/leon2/build.sh
OUT=${1:?usage: build-images.sh OUTDIR}
mkdir -p "$OUT"
EIGEN=(-isystem /usr/include/eigen3 -I"$here")
"$B" --user -o "$OUT/demo_user.elf" "${EIGEN[@]}" "$here/demo_main.cpp" "$here/demo_workload.cpp"
"$B" --bare -o "$OUT/demo_bare.elf" "${EIGEN[@]}" "$here/demo_main.cpp" "$here/demo_workload.cpp"
"$B" --user -o "$OUT/pipe_server.elf" "${EIGEN[@]}" "$here/pipe_server.cpp" "$here/demo_workload.cpp"
"$B" --bare -o "$OUT/pipe_server_bare.elf" "${EIGEN[@]}" "$here/pipe_server.cpp" "$here/demo_workload.cpp"
