#!/usr/bin/env bash
# A campaign on a real Slurm cluster: a one-node cluster on this host
# (scripts/slurm/local_cluster.sh: munge, slurmctld, slurmd), the campaign submitted through
# scripts/slurm/mc_array.sh in 2 shards, array task 1 cancelled (scancel) while it flies; the
# merge step runs its missing runs again, and the merged rows equal a local run of the same cases.
# Exit 77 (skipped, with the reason) where the cluster cannot run (not root, no packages).
#
#   tests/tools/campaign/slurm_cluster_test.sh GNC SOURCE_DIR
set -euo pipefail

if [[ ${1:-} != --inside ]]; then
  gnc=$(realpath "$1") src=$(realpath "$2")
  "$src/scripts/slurm/local_cluster.sh" --check || exit 77
  work=$(mktemp -d "${TMPDIR:-/tmp}/gnc_slurm_test.XXXXXX")
  trap 'rm -rf "$work"' EXIT
  rc=0
  "$src/scripts/slurm/local_cluster.sh" --timeout 60 "$work/cluster" "$(realpath "$0")" --inside "$gnc" "$src" "$work" ||
    rc=$?
  exit $rc
fi

# Inside the cluster (SLURM_CONF set).
gnc=$2 src=$3 work=$4
scenario=$src/scenarios/mpl_montecarlo.yaml
cases=16
options=(--modes open_loop,predictor_corrector --histories 3)
out=$work/slurm
fail() {
  echo "FAIL: $*" >&2
  squeue >&2 || true
  for f in "$out"/logs/*.log; do [[ -e $f ]] && { echo "== $f" >&2; tail -n 8 "$f" >&2; }; done
  exit 1
}
wait_for() {  # wait_for SECONDS WHAT COMMAND...: until COMMAND succeeds
  local deadline=$(($(date +%s) + $1)) what=$2
  shift 2
  until "$@"; do
    (($(date +%s) < deadline)) || fail "$what: not within the time limit"
    sleep 0.1
  done
}
rows() { local n=0; [[ -f $1/cases.csv ]] && n=$(($(wc -l <"$1/cases.csv") - 1)); echo "$n"; }
queue_empty() { [[ -z $(squeue -h -o %i) ]]; }
shard_1_flying() { (($(rows "$out/shard_1") >= 1)); }
task_1_cancelled() { scontrol -o show job "${array}_1" | grep -q JobState=CANCELLED; }

"$gnc" mc "$scenario" --cases "$cases" "${options[@]}" --jobs 2 --no-plots --out "$work/local" >"$work/local.log" 2>&1 ||
  fail "the local campaign failed: $(tail -n 3 "$work/local.log")"

# One CPU per task: shard 1 flies its 16 runs one after the other.
submitted=$(GNC=$gnc CPUS_PER_TASK=1 RETRIES=2 "$src/scripts/slurm/mc_array.sh" "$scenario" "$cases" 2 "$out" "${options[@]}")
echo "$submitted"
array=$(sed -n 's/.*, array \([0-9]*\) .*/\1/p' <<<"$submitted")
[[ -n $array ]] || fail "no array job id in: $submitted"
wait_for 120 "shard 1 writing its first row" shard_1_flying
scancel "${array}_1"
wait_for 60 "array task 1 cancelled" task_1_cancelled
echo "cancelled array task ${array}_1 after $(rows "$out/shard_1") of 16 runs"
wait_for 240 "the campaign (retry and merge)" queue_empty

ls "$out"/logs/shard_1.retry1.log >/dev/null 2>&1 || fail "shard 1 was not run again"
grep -q "resuming $out/shard_1: [1-9][0-9]* runs done" "$out/logs/shard_1.retry1.log" ||
  fail "the retry of shard 1 did not resume its folder: $(head -n 3 "$out/logs/shard_1.retry1.log")"
[[ ! -e $out/logs/shard_0.retry1.log ]] || fail "shard 0, which was complete, was run again"
cmp "$work/local/cases.csv" "$out/cases.csv" || fail "merged cases.csv differs from the local run's"
cmp "$work/local/histories.csv" "$out/histories.csv" || fail "merged histories.csv differs from the local run's"
"$gnc" mc status "$out" || fail "gnc mc status of the merged folder: exit $?"
echo "PASS: cancelled shard re-run, merged rows equal the local run's"
