#!/usr/bin/env bash
# Fuzzes the harnesses of tests/fuzz (built by scripts/sanitize.sh --build-only in build-fuzz/)
# one after the other, niced, each for a fixed time or number of executions, and prints one line
# per harness: executions, seconds, corpus size, and what it found. New inputs go to a corpus
# folder outside the repository (the seeds and reproducers in tests/fuzz are read, never
# written); a crash, leak, timeout or out-of-memory input is kept in CORPUS/artifacts/ and makes
# the script exit 1 (docs/testing.md: how to turn it into a regression test).
# Usage: scripts/fuzz.sh [--time SECONDS] [--runs N] [--corpus DIR] [--seed N] [--parallel 1|2]
#                        [--no-build] [HARNESS...]
#   --time 600 by default; with --runs too, a harness stops at whichever limit comes first;
#   --corpus ${XDG_CACHE_HOME:-$HOME/.cache}/gnc-fuzz by default;
#   --seed: libFuzzer's random seed (default: a new one each run); --parallel: harnesses at once.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-fuzz"
time_limit=600
run_limit=()
corpus="${XDG_CACHE_HOME:-$HOME/.cache}/gnc-fuzz"
seed=()
parallel=1
do_build=1
only=()
while (($#)); do
  case "$1" in
    --time) time_limit="$2"; shift 2 ;;
    --runs) run_limit=(-runs="$2"); shift 2 ;;
    --corpus) corpus="$2"; shift 2 ;;
    --seed) seed=(-seed="$2"); shift 2 ;;
    --parallel) parallel="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) only+=("$1"); shift ;;
  esac
done
if ((do_build)); then
  "$here/scripts/sanitize.sh" --build-only
fi
manifest="$build/fuzz_harnesses.txt"
[[ -f "$manifest" ]] || { echo "fuzz.sh: $manifest missing: run scripts/sanitize.sh --build-only" >&2; exit 2; }
# shellcheck disable=SC1091
source "$build/sanitizer_env.sh"
mkdir -p "$corpus"
corpus="$(cd "$corpus" && pwd)"
case "$corpus/" in
  "$here"/*) echo "fuzz.sh: the corpus folder must be outside the repository: $corpus" >&2; exit 2 ;;
esac
scratch="$(mktemp -d "$( [[ -w /dev/shm ]] && echo /dev/shm || echo "${TMPDIR:-/tmp}")/gnc-fuzz.XXXXXX")"
pids=()
# Interrupted: stop the harnesses this script started (children of its jobs), then clean up.
stop_harnesses() {
  local p
  for p in "${pids[@]}"; do
    pkill -TERM -P "$p" 2>/dev/null || true
    kill "$p" 2>/dev/null || true
  done
}
trap 'rm -rf "$scratch"' EXIT
trap 'stop_harnesses; exit 130' INT TERM
export GNC_FUZZ_TMPDIR="$scratch"

# One harness, from a manifest line: NAME BINARY DICT MAX_LEN REGRESSIONS SEEDS... Prints its
# summary line; returns 1 if it found something.
fuzz_one() {
  local name="$1" binary="$2" dict="$3" max_len="$4"
  shift 4
  local work="$corpus/$name" artifacts="$corpus/artifacts/$name" log="$corpus/logs/$name.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  local dirs=("$work") d
  for d in "$@"; do [[ -d "$d" ]] && dirs+=("$d"); done
  local listed="$scratch/$name.artifacts" status=0
  find "$artifacts" -type f | sort >"$listed"
  nice -n 10 "$binary" -max_total_time="$time_limit" "${run_limit[@]}" "${seed[@]}" -dict="$dict" \
    -max_len="$max_len" -timeout=20 -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$artifacts/" "${dirs[@]}" >"$log" 2>&1 || status=$?
  local runs secs new
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  secs="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)"
  new="$(find "$artifacts" -type f | sort | comm -13 "$listed" -)"
  if ((status != 0)) || [[ -n "$new" ]]; then
    printf '%-16s FAILED (exit %d) after %s executions: %s (log %s)\n' "$name" "$status" "${runs:-?}" \
      "$(echo $new)" "$log"
    grep -m3 -E 'ERROR|runtime error|property violated' "$log" | sed 's/^/    /' || true
    return 1
  fi
  printf '%-16s %12s executions %6s s %7s corpus files\n' "$name" "${runs:-?}" "${secs:-?}" \
    "$(find "$work" -type f | wc -l)"
}

failed=0
while read -r name binary dict max_len rest; do
  if ((${#only[@]})) && [[ " ${only[*]} " != *" $name "* ]]; then continue; fi
  # shellcheck disable=SC2086
  fuzz_one "$name" "$binary" "$dict" "$max_len" $rest &
  pids+=($!)
  if ((${#pids[@]} >= parallel)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done <"$manifest"
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit "$failed"
