#!/usr/bin/env bash
# The byte-for-byte checksum table of a build's results (issue 18's "results unchanged"): one
# `sha256  artefact` line per artefact, sorted by artefact, on stdout. Two builds whose tables
# are equal gave the same bytes.
#
# Usage: scripts/checksums.sh BUILD_DIR OUT_DIR [--cases N]
#   BUILD_DIR  a configured and built tree (BUILD_DIR/bin/gnc); the scenarios are taken from the
#              source tree it was configured from (CMAKE_HOME_DIRECTORY in its CMakeCache.txt),
#              so the script runs on a build of any commit. The scenarios that need the LEON2
#              guest want its image too (cmake --build BUILD_DIR --target gnc_leon2_guest).
#   OUT_DIR    created if missing; refused unless empty. Everything is written inside it and
#              nothing is deleted.
#   --cases N  campaign size (default 300).
#
# Artefacts (names relative to OUT_DIR):
#   runs/NAME/trajectory.csv   `gnc launch --in-process` of every scenarios/*.yaml. The
#       folder holds nothing but scenario files (a campaign's base scenario is an ordinary
#       scenario: gnc mc replaces its seed, dispersions and guidance mode per run), so every
#       file is flown once as written; a file that gnc refuses as a scenario (exit 2) is named
#       on stderr and makes the script fail.
#   mc/cases.csv               `gnc mc scenarios/mpl_montecarlo.yaml --cases N --modes
#       two_dof,fixed_reference,open_loop,predictor_corrector,hybrid --jobs 2 --no-plots`
#       (the campaign's default modes, every mode but the opt-in ones).
#   rocket_car.json            `gnc example rocket-car --json`.
#   catalogs/prepare.gnccat    `gnc prepare scenarios/mpl_montecarlo.yaml --jobs 2 --no-plots`,
#   cache/catalog-KEY.gnccat   every catalog the runs prepared into the fresh cache OUT_DIR/cache
#       (GNC_CACHE_DIR). A catalog holds no wall time (its report CATALOG.json does), so its
#       raw bytes are a function of the problem (docs/entry_ocp.md).
# Every command runs at nice 10 with 2 workers at most; its output goes to OUT_DIR/logs/ and its
# exit status to OUT_DIR/status.txt. Exit status: 0 every command succeeded, 1 otherwise (the
# table is printed either way), 2 bad arguments.
set -uo pipefail

usage() { echo "usage: scripts/checksums.sh BUILD_DIR OUT_DIR [--cases N]" >&2; exit 2; }
(($# == 2 || $# == 4)) || usage
build=$(cd "$1" 2>/dev/null && pwd) || { echo "checksums: $1: no such build folder" >&2; exit 2; }
out=$2
cases=300
if (($# == 4)); then
  [[ $3 == --cases && $4 =~ ^[1-9][0-9]*$ ]] || usage
  cases=$4
fi
gnc=$build/bin/gnc
[[ -x $gnc ]] || { echo "checksums: $gnc: not built" >&2; exit 2; }
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null)
[[ -d $src/scenarios ]] || { echo "checksums: $build/CMakeCache.txt names no source tree with scenarios/" >&2; exit 2; }
if [[ -e $out ]] && [[ ! -d $out || -n $(ls -A "$out") ]]; then
  echo "checksums: $out: exists and is not an empty folder; the script writes only into a new one" >&2
  exit 2
fi
mkdir -p "$out" && out=$(cd "$out" && pwd) || exit 2
mkdir "$out/logs" "$out/runs" "$out/catalogs" "$out/cache" || exit 2
export GNC_CACHE_DIR=$out/cache
failed=0

# run LOG CMD...: CMD at nice 10 in the source tree, stdout and stderr to logs/LOG, status noted.
run() {
  local log=$1; shift
  (cd "$src" && nice -n 10 "$@") >"$out/logs/$log" 2>&1
  local rc=$?
  echo "$log $rc" >>"$out/status.txt"
  ((rc == 0)) || { echo "checksums: $log: exit $rc (logs/$log)" >&2; failed=1; }
}

# shellcheck disable=SC2016  # $0 and $1 are the inner shell's
run rocket_car.log bash -c '"$0" example rocket-car --json >"$1"' "$gnc" "$out/rocket_car.json"
run prepare.log "$gnc" prepare scenarios/mpl_montecarlo.yaml --out "$out/catalogs/prepare.gnccat" --jobs 2 --no-plots
for s in "$src"/scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  run "run_$name.log" "$gnc" launch "$s" --in-process --out "$out/runs/$name"
done
run mc.log "$gnc" mc scenarios/mpl_montecarlo.yaml --cases "$cases" \
  --modes two_dof,fixed_reference,open_loop,predictor_corrector,hybrid --jobs 2 --no-plots --out "$out/mc"

cd "$out" || exit 2
{
  for a in rocket_car.json mc/cases.csv catalogs/prepare.gnccat cache/catalog-*.gnccat; do
    [[ -f $a ]] && sha256sum "$a" || echo "missing  $a"
  done
  for s in "$src"/scenarios/*.yaml; do
    a=runs/$(basename "$s" .yaml)/trajectory.csv
    [[ -f $a ]] && sha256sum "$a" || echo "missing  $a"
  done
} | LC_ALL=C sort -k2
exit "$failed"
