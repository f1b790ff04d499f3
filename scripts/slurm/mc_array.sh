#!/bin/bash
# A Monte Carlo campaign split across a Slurm job array (docs/montecarlo.md, "Slurm"):
# 1. a prepare job flies case 0 (so that the sensitivity catalog is prepared once, into
#    GNC_CACHE_DIR, default OUTDIR/cache, which must be on a file system every node sees);
# 2. the array, after it: one shard per task (`gnc mc --shard I/N --no-plots`) into OUTDIR/shard_I;
# 3. the merge step, after the whole array: a shard with missing runs (its task failed, was
#    cancelled or lost its node) runs again, the same command, which resumes its folder and flies
#    only the runs it lacks, as a new array followed by a new merge step, at most RETRIES times;
#    then `gnc mc merge` of every shard into OUTDIR, which refuses an incomplete set and names the
#    missing cases (ALLOW_MISSING=1: merges what there is, and summary.json says what is missing).
#
#   scripts/slurm/mc_array.sh SCENARIO.yaml CASES SHARDS OUTDIR [gnc mc options]
# e.g.  scripts/slurm/mc_array.sh scenarios/mpl_montecarlo.yaml 20000 40 out/mc20k --modes two_dof
#
# gnc mc options: those of the campaign itself (--modes, --seed, --transport, --run-timeout,
# --histories), passed to every job. Environment: GNC (the gnc binary, default build/bin/gnc),
# SBATCH_ARGS (extra sbatch options, e.g. "--partition=short --time=01:00:00"), CPUS_PER_TASK
# (the cores of a task and its --jobs, default 8), RETRIES (default 2), ALLOW_MISSING (default 0).
# GNC, the scenario, this script and OUTDIR must be on a file system every node sees.
set -euo pipefail
self=$(realpath "$0")

# The command line of a job: words quoted for the shell of sbatch --wrap.
quoted() { printf '%q ' "$@"; }

submit() {  # sbatch with the common options; prints the job id
  # shellcheck disable=SC2086  # SBATCH_ARGS is a list of options
  sbatch --parsable ${SBATCH_ARGS:-} --export=ALL "$@"
}

# --shard I SCENARIO CASES SHARDS OUTDIR [options]: one shard (an array task).
if [[ ${1:-} == --shard ]]; then
  i=$2 scenario=$3 cases=$4 shards=$5 out=$6
  shift 6
  exec "$GNC" mc "$scenario" --cases "$cases" --shard "$i/$shards" --jobs "${SLURM_CPUS_PER_TASK:-$CPUS_PER_TASK}" \
    --no-plots --out "$out/shard_$i" "$@"
fi

array() {  # array() INDICES NAME LOG_SUFFIX [sbatch options]: the shards INDICES as an array job
  local indices=$1 name=$2 suffix=$3
  shift 3
  submit --job-name="$name" --array="$indices" --cpus-per-task="$CPUS_PER_TASK" \
    --output="$out/logs/shard_%a$suffix.log" "$@" \
    --wrap="$(quoted "$self" --shard)\"\$SLURM_ARRAY_TASK_ID\" $(quoted "$scenario" "$cases" "$shards" "$out" "${opts[@]}")"
}

merge_step() {  # merge_step ATTEMPT AFTER_JOB: the merge step, after AFTER_JOB ends however it ends
  submit --job-name=gnc-mc-merge --dependency=afterany:"$2" --output="$out/logs/merge_$1.log" \
    --wrap="$(quoted "$self" --merge-step "$1" "$scenario" "$cases" "$shards" "$out" "${opts[@]}")"
}

# --merge-step ATTEMPT SCENARIO CASES SHARDS OUTDIR [options]: runs incomplete shards again, or merges.
if [[ ${1:-} == --merge-step ]]; then
  attempt=$2 scenario=$3 cases=$4 shards=$5 out=$6
  shift 6
  opts=("$@")
  incomplete=()
  for ((i = 0; i < shards; ++i)); do
    rc=0
    "$GNC" mc status "$out/shard_$i" >/dev/null 2>&1 || rc=$?
    # 0: every run completed, 1: every run present, some failed; 3 runs missing, 2 no campaign yet.
    if ((rc == 2 || rc == 3)); then incomplete+=("$i"); fi
  done
  if ((${#incomplete[@]} > 0 && attempt <= RETRIES)); then
    list=$(IFS=,; echo "${incomplete[*]}")
    echo "merge step $attempt: shards $list have missing runs: running them again (retry $attempt of $RETRIES)"
    retry_id=$(array "$list" gnc-mc-retry ".retry$attempt")
    merge_id=$(merge_step $((attempt + 1)) "$retry_id")
    echo "submitted retry array $retry_id and merge step $merge_id"
    exit 0
  fi
  ((${#incomplete[@]} == 0)) || echo "merge step $attempt: shards ${incomplete[*]} still have missing runs after $RETRIES retries"
  dirs=()
  for ((i = 0; i < shards; ++i)); do dirs+=("$out/shard_$i"); done
  allow=()
  [[ ${ALLOW_MISSING:-0} == 1 ]] && allow=(--allow-missing)
  exec "$GNC" mc merge "${dirs[@]}" --out "$out" "${allow[@]}"
fi

if [ $# -lt 4 ]; then
  echo "usage: $0 SCENARIO.yaml CASES SHARDS OUTDIR [gnc mc options]" >&2
  exit 2
fi
scenario=$(realpath "$1") cases=$2 shards=$3 out=$(realpath -m "$4")
shift 4
opts=("$@")
# The jobs see these through --export=ALL.
GNC=$(realpath "${GNC:-build/bin/gnc}")
export GNC
export CPUS_PER_TASK=${CPUS_PER_TASK:-8} RETRIES=${RETRIES:-2} ALLOW_MISSING=${ALLOW_MISSING:-0}
export GNC_CACHE_DIR=${GNC_CACHE_DIR:-$out/cache}
# OUTDIR is gnc's output folder (docs/scenario.md, "Output folder"): new, empty, or holding the
# .gnc-output marker of an earlier campaign; its marker lets the merge step write into it.
if [[ -d $out && ! -e $out/.gnc-output && -n $(ls -A "$out") ]]; then
  echo "$out: holds files gnc did not write (no .gnc-output marker): give a new or empty folder," \
    "gnc replaces nothing it did not write" >&2
  exit 2
fi
mkdir -p "$out/logs" "$GNC_CACHE_DIR"
[[ -e $out/.gnc-output ]] ||
  echo "This folder was written by gnc; a later run may replace the outputs it wrote here." >"$out/.gnc-output"
prepare_id=$(submit --job-name=gnc-mc-prepare --cpus-per-task="$CPUS_PER_TASK" --output="$out/logs/prepare.log" \
  --wrap="$(quoted "$GNC" mc "$scenario" --case 0 --no-plots --out "$out/prepare" "${opts[@]}")")
# A failed prepare job (e.g. a scenario error) cancels the array instead of leaving it pending.
array_id=$(array "0-$((shards - 1))" gnc-mc "" --dependency=afterok:"$prepare_id" --kill-on-invalid-dep=yes)
merge_id=$(merge_step 1 "$array_id")
echo "submitted prepare $prepare_id, array $array_id ($shards shards) and merge step $merge_id" \
  "(runs lost shards again up to $RETRIES times) -> $out"
