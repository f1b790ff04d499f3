#!/bin/bash
# A Monte Carlo campaign split across a Slurm job array (docs/montecarlo.md): one job prepares
# the sensitivity catalog (case 0 of two_dof, into GNC_CACHE_DIR=OUTDIR/cache, which must be on a
# file system every node sees), then one shard per array task (`gnc mc --shard I/N --no-plots`),
# then one dependent job merges the shards and draws the figures.
#
#   scripts/slurm/mc_array.sh SCENARIO.yaml CASES SHARDS OUTDIR
# e.g.  scripts/slurm/mc_array.sh scenarios/mpl_montecarlo.yaml 2000 20 out/mc2000
#
# Environment: GNC (the gnc binary, default build/bin/gnc), SBATCH_ARGS (extra sbatch options,
# e.g. "--partition=short --time=01:00:00"). Each task uses all cores Slurm gives it
# (--cpus-per-task, default 8) through --jobs.
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 SCENARIO.yaml CASES SHARDS OUTDIR" >&2
  exit 2
fi
scenario=$(realpath "$1"); cases=$2; shards=$3; out=$(realpath -m "$4")
gnc=$(realpath "${GNC:-build/bin/gnc}")
cpus=${CPUS_PER_TASK:-8}
mkdir -p "$out/logs" "$out/cache"
export GNC_CACHE_DIR="$out/cache"
prepare_id=$(sbatch --parsable ${SBATCH_ARGS:-} --export=ALL --job-name=gnc-mc-prepare --cpus-per-task="$cpus" \
  --output="$out/logs/prepare.log" \
  --wrap="$gnc mc $scenario --case 0 --modes two_dof --no-plots --out $out/prepare")
array_id=$(sbatch --parsable ${SBATCH_ARGS:-} --export=ALL --job-name=gnc-mc --array=0-$((shards - 1)) \
  --dependency=afterok:"$prepare_id" --cpus-per-task="$cpus" --output="$out/logs/shard_%a.log" \
  --wrap="$gnc mc $scenario --cases $cases --shard \${SLURM_ARRAY_TASK_ID}/$shards --jobs \${SLURM_CPUS_PER_TASK:-$cpus} --no-plots --out $out/shard_\${SLURM_ARRAY_TASK_ID}")
dirs=""
for ((i = 0; i < shards; ++i)); do dirs="$dirs $out/shard_$i"; done
# afterany: merge also when a shard had failing cases (exit 1); a missing shard makes merge fail.
merge_id=$(sbatch --parsable ${SBATCH_ARGS:-} --export=ALL --job-name=gnc-mc-merge --dependency=afterany:"$array_id" \
  --output="$out/logs/merge.log" --wrap="$gnc mc merge $dirs --out $out")
echo "submitted prepare $prepare_id, array $array_id ($shards shards) and merge $merge_id -> $out"
