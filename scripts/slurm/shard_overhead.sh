#!/usr/bin/env bash
# What splitting a campaign into shards costs (docs/montecarlo.md, "Scale"): on a one-node Slurm
# cluster of this machine (local_cluster.sh), CASES cases of one MODE through mc_array.sh, first as
# 1 shard using every CPU, then as SHARDS shards of one CPU each, one campaign after the other.
# Prints the wall time of each (submission to merged folder), their ratio, the cost of a case,
# the shards' start-up (scenario, modes, catalog), the workers' peak memory and each job's run
# time, and checks that both merged cases.csv are equal. The catalog is resolved (prepared if missing) before the clock
# starts, in GNC_CACHE_DIR (default ~/.cache/gnc).
#
#   scripts/slurm/shard_overhead.sh OUTDIR [CASES=2000] [SHARDS=8] [MODE=two_dof]
set -euo pipefail
here=$(dirname "$(realpath "$0")")
if [[ ${1:-} != --inside ]]; then
  if [[ $# -lt 1 ]]; then
    echo "usage: $0 OUTDIR [CASES=2000] [SHARDS=8] [MODE=two_dof]" >&2
    exit 2
  fi
  out=$(realpath -m "$1")
  mkdir -p "$out"
  exec "$here/local_cluster.sh" --timeout 600 "$out/cluster" "$(realpath "$0")" --inside "$out" "${2:-2000}" "${3:-8}" \
    "${4:-two_dof}"
fi
out=$2 cases=$3 shards=$4 mode=$5
gnc=$(realpath "${GNC:-build/bin/gnc}")
scenario=$(realpath scenarios/mpl_montecarlo.yaml)
export GNC=$gnc
export GNC_CACHE_DIR=${GNC_CACHE_DIR:-$HOME/.cache/gnc}
cpus=$(nproc)
now() { date +%s.%N; }
minus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a - b }'; }

"$gnc" mc "$scenario" --case 0 --modes "$mode" --no-plots --out "$out/warm_up" >/dev/null 2>&1

campaign() {  # campaign NAME SHARDS CPUS_PER_TASK: submits, waits until merged; prints the wall time
  local t0
  t0=$(now)
  CPUS_PER_TASK=$3 "$here/mc_array.sh" "$scenario" "$cases" "$2" "$out/$1" --modes "$mode" >&2
  while [[ -n $(squeue -h -o %i) ]]; do sleep 0.2; done
  [[ -f $out/$1/summary.json ]] || { echo "$1: no merged summary.json (logs in $out/$1/logs)" >&2; exit 1; }
  minus "$(now)" "$t0"
}
one=$(campaign one_shard 1 "$cpus")
many=$(campaign "${shards}_shards" "$shards" 1)
cmp -s "$out/one_shard/cases.csv" "$out/${shards}_shards/cases.csv" || { echo "the merged cases.csv differ" >&2; exit 1; }

# The shard's own line: "N runs of N cases in T s (...)" and "ready after S s", "peak M MB each".
shard_log=$out/one_shard/logs/shard_0.log
run_s=$(sed -n 's/.* runs of [0-9]* cases in \([0-9.]*\) s.*/\1/p' "$shard_log")
ready=$(cat "$out/${shards}_shards"/logs/shard_*.log | sed -n 's/.*ready after \([0-9.]*\) s.*/\1/p' |
  awk '{ s += $1; n++ } END { printf "%.2f", s / n }')
peak=$(cat "$out"/*/logs/shard_*.log | sed -n 's/.*peak \([0-9]*\) MB each.*/\1/p' | sort -n | tail -n 1)
echo "shard_overhead: $cases cases of $mode on $cpus CPUs"
echo "  1 shard x $cpus CPUs:   $one s (submission to merged; the shard's runs $run_s s)"
echo "  $shards shards x 1 CPU:   $many s"
awk -v a="$many" -v b="$one" -v s="$shards" 'BEGIN { printf "  ratio %s shards / 1 shard: %.3f\n", s, a / b }'
awk -v t="$run_s" -v c="$cpus" -v n="$cases" 'BEGIN { printf "  cost of a case: %.4f core-s (%d workers, %.1f s for %d cases)\n", t * c / n, c, t, n }'
echo "  shard start-up (scenario, modes, catalog; mean of the $shards shards): $ready s"
echo "  peak memory of a worker: $peak MB"
echo "  the two merged cases.csv are equal"
echo "  jobs (name, run time, 1 s resolution):"
scontrol -o show job | sed -n 's/^JobId=\([0-9]*\) .*JobName=\([^ ]*\) .* RunTime=\([^ ]*\) .*/    \1 \2 \3/p' | sort -n
