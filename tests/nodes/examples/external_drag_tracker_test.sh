#!/usr/bin/env bash
# An example external drag tracker (nodes/examples) flies a launch started with
# `gnc launch SCENARIO --external drag_tracking`, from what the launcher prints, and the run's
# trajectory.csv equals byte for byte that of the same open-loop law flown in process by the
# built-in drag tracker (guidance.trajectory_update.mode open_loop); summary.json names the
# external node. Cases (docs/topics.md, "Writing your own node"):
#   fastdds-secured   the C++ Fast DDS example with the DDS-Security identity the launcher printed
#   fastdds-off       the same, transport.security: off, a bank schedule
#   cyclone-off       the C Cyclone DDS example, transport.security: off, a bank schedule; in a
#                     private network namespace (Cyclone DDS 0.10 binds 0.0.0.0)
#   foreign-claimant  secured run: a second participant claims the external role with an
#                     identity of another keystore; DDS-Security refuses it, the run is unchanged
#   claimant-only     secured run: only that foreign claimant; the launch fails, naming drag_tracking
#
#   external_drag_tracker_test.sh CASE BIN_DIR SOURCE_DIR WORK_DIR
# Exit 0 pass, 1 fail, 77 skipped (no network namespace here). Bounded: every process runs under
# timeout(1).
set -euo pipefail
case_name=$1 bin=$2 src=$3 work=$4

if [[ $case_name == cyclone-* && ${GNC_IN_NETNS:-} != 1 ]]; then
  # Only loopback exists in here: Cyclone's 0.0.0.0 sockets reach nothing else.
  unshare -n true 2>/dev/null || { echo "skipped: cannot create a network namespace (unshare -n; root needed)"; exit 77; }
  exec unshare -n env GNC_IN_NETNS=1 bash -c 'ip link set lo up && exec "$0" "$@"' "$0" "$@"
fi

dir="$work/$case_name"
rm -rf "$dir"
mkdir -p "$dir"
export GNC_CACHE_DIR="$dir/cache"
fail() { echo "FAIL ($case_name): $*"; for f in "$dir"/*.out "$dir"/*.err; do [[ -s $f ]] && { echo "--- $f"; tail -n 30 "$f"; }; done; exit 1; }

# The scenario: the shipped open-loop scenario, optionally with a bank schedule and security off.
scenario="$dir/scenario.yaml"
cp "$src/scenarios/mpl_open_loop.yaml" "$scenario"
schedule="0:40,60:80,150:20"
law=(--bank-deg 40)
if [[ $case_name == *-off ]]; then
  sed -i 's/^    bank_deg: 40 .*/    bank_deg: [[0, 40], [60, 80], [150, 20]]/' "$scenario"
  printf 'transport:\n  security: off\n' >>"$scenario"
  law=(--schedule "$schedule")
fi
grep -q "bank_deg: 40\|bank_deg: \[\[0, 40\]" "$scenario" || fail "scenario edit did not apply"

# The reference: the same law flown in process by the built-in drag tracker.
timeout 300 "$bin/gnc" launch "$scenario" --in-process --out "$dir/in_process" >"$dir/in_process.out" 2>"$dir/in_process.err" ||
  fail "in-process run failed"

# The launch with the drag-tracking role left to us.
timeout 300 "$bin/gnc" launch "$scenario" --external drag_tracking --out "$dir/external" \
  >"$dir/launch.out" 2>"$dir/launch.err" &
launch_pid=$!
for _ in $(seq 1 1200); do
  grep -q "^    user_data " "$dir/launch.out" 2>/dev/null && { [[ $case_name == *-off ]] || grep -q "^    permissions " "$dir/launch.out"; } && break
  kill -0 "$launch_pid" 2>/dev/null || break
  sleep 0.05
done
printed() { awk -v k="$1" '$1 == k { print $2; exit }' "$dir/launch.out"; }
domain=$(sed -n 's/^  external   drag_tracking: domain \([0-9]*\), launch id .*/\1/p' "$dir/launch.out")
user_data=$(printed user_data)
[[ -n $domain && -n $user_data ]] || { wait "$launch_pid" || true; fail "the launcher printed no domain and user_data"; }
identity=()
if [[ $case_name != *-off ]]; then
  identity=(--ca "$(printed ca)" --certificate "$(printed certificate)" --private-key "$(printed private_key)"
    --governance "$(printed governance)" --permissions "$(printed permissions)")
fi

node_status=0
case $case_name in
  fastdds-*)
    timeout 300 "$bin/gnc-example-drag-tracker-fastdds" --domain "$domain" --user-data "$user_data" "${law[@]}" \
      "${identity[@]}" >"$dir/node.out" 2>"$dir/node.err" || node_status=$? ;;
  cyclone-*)
    export CYCLONEDDS_URI='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>31</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
    timeout 300 "$bin/gnc-example-drag-tracker-cyclone" --domain "$domain" --user-data "$user_data" "${law[@]}" \
      >"$dir/node.out" 2>"$dir/node.err" || node_status=$? ;;
  foreign-claimant | claimant-only)
    # Another keystore's drag_tracking identity (another CA), claiming the same role.
    "$bin/gnc" security init "$dir/other-keystore" --domains "$domain-$domain" >"$dir/keystore.out" 2>&1 ||
      fail "gnc security init failed"
    other=(--ca "$dir/other-keystore/ca.cert.pem" --certificate "$dir/other-keystore/identities/drag_tracking/cert.pem"
      --private-key "$dir/other-keystore/identities/drag_tracking/key.pem"
      --governance "$dir/other-keystore/governance.p7s"
      --permissions "$dir/other-keystore/identities/drag_tracking/permissions.p7s")
    timeout 60 "$bin/gnc-example-drag-tracker-fastdds" --domain "$domain" --user-data "$user_data" "${law[@]}" \
      --timeout 10 "${other[@]}" >"$dir/claimant.out" 2>"$dir/claimant.err" &
    claimant_pid=$!
    if [[ $case_name == foreign-claimant ]]; then
      sleep 1  # the claimant is on the domain first
      timeout 300 "$bin/gnc-example-drag-tracker-fastdds" --domain "$domain" --user-data "$user_data" "${law[@]}" \
        "${identity[@]}" >"$dir/node.out" 2>"$dir/node.err" || node_status=$?
    fi
    claimant_status=0
    wait "$claimant_pid" || claimant_status=$?
    [[ $claimant_status -ne 0 ]] || fail "the foreign claimant flew a whole run (exit 0)" ;;
esac
launch_status=0
wait "$launch_pid" || launch_status=$?

if [[ $case_name == claimant-only ]]; then
  [[ $launch_status -eq 1 ]] || fail "the launch with only a foreign claimant exited $launch_status, not 1"
  grep -q "external   drag_tracking: participant none admitted" "$dir/launch.err" ||
    fail "the failed launch does not say that no participant was admitted to drag_tracking"
  echo "PASS ($case_name): refused; the launch failed: $(grep -m1 "run failed" "$dir/launch.err")"
  exit 0
fi
[[ $node_status -eq 0 ]] || fail "the example node exited $node_status"
[[ $launch_status -eq 0 ]] || fail "the launch exited $launch_status"
cmp "$dir/in_process/trajectory.csv" "$dir/external/trajectory.csv" ||
  fail "trajectory.csv differs from the in-process run's"
[[ $(wc -l <"$dir/external/trajectory.csv") -gt 100 ]] || fail "trajectory.csv is too short"
python3 - "$dir/external/summary.json" "$case_name" <<'PY' || fail "summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
ext = [n for n in s["nodes"] if n.get("external")]
assert len(ext) == 1 and ext[0]["name"] == "drag_tracking", s["nodes"]
assert ext[0]["participant"].startswith("gnc-example-drag-tracker"), ext
assert "guid" in ext[0], ext
assert not any(n["name"] == "drag_tracking" and not n.get("external") for n in s["nodes"]), s["nodes"]
if sys.argv[2] == "foreign-claimant":
    assert s["security"]["refused_participants"], s["security"]
PY
grep -q "^  external   drag_tracking: participant " "$dir/launch.out" || fail "the result table does not name the external node"
echo "PASS ($case_name): trajectory.csv equal to the in-process run's ($(wc -l <"$dir/external/trajectory.csv") lines)"
