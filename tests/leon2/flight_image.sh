#!/usr/bin/env bash
# A LEON2 user-mode image linked with the CMake-built flight libraries runs and prints what
# libs/flight/msg computes. Usage: tests/leon2/flight_image.sh OUTDIR  (LEON2_PORTABLE_BUILD: the
# portable build tree). Exit 77 (skip) without qemu-sparc.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
S=$here/../../scripts/leon2
OUT=${1:?usage: flight_image.sh OUTDIR}
mkdir -p "$OUT"
"$S/build-flight.sh" --user -o "$OUT/flight.elf" "$here/flight_main.cpp"
out=$("$S/run.sh" --user "$OUT/flight.elf") || exit $?
[[ "$out" == "topic gnc/tick node bridge" ]] || { echo "FAIL: unexpected output: $out" >&2; exit 1; }
echo "flight_image: ok ($out)"
