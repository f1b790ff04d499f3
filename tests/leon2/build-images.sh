#!/usr/bin/env bash
# Builds the LEON2 test images into OUTDIR from one set of objects: demo_user.elf,
# demo_bare.elf, pipe_server.elf, pipe_server_bare.elf (the same loop over the UART) and
# count_probe.elf (a loop with a known instruction mix, for the plugin).
# build.sh fails unless each image and everything linked into it is pure SPARC V8.
# Usage: tests/leon2/build-images.sh OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
B=$here/../../scripts/leon2/build.sh
OUT=${1:?usage: build-images.sh OUTDIR}
O=$OUT/obj
mkdir -p "$OUT"
W=$here/../../libs/flight/wire
"$B" --objects "$O" -isystem /usr/include/eigen3 -I"$here" -I"$W/include" \
  "$here/demo_main.cpp" "$here/demo_workload.cpp" "$here/pipe_server.cpp" \
  "$here/count_probe_main.cpp" "$here/count_probe.S" "$W/src/frame.cpp" "$W/src/crc32.cpp"
"$B" --user -o "$OUT/demo_user.elf" "$O/demo_main.o" "$O/demo_workload.o"
"$B" --bare -o "$OUT/demo_bare.elf" "$O/demo_main.o" "$O/demo_workload.o"
"$B" --user -o "$OUT/pipe_server.elf" "$O/pipe_server.o" "$O/demo_workload.o" "$O/frame.o" "$O/crc32.o"
"$B" --bare -o "$OUT/pipe_server_bare.elf" "$O/pipe_server.o" "$O/demo_workload.o" "$O/frame.o" "$O/crc32.o"
"$B" --user -o "$OUT/count_probe.elf" "$O/count_probe_main.o" "$O/count_probe.o"
