#!/usr/bin/env bash
# Writes the generated seeds of tests/fuzz/corpus (docs/testing.md) from real inputs: the builtin
# tables, the small catalog of the format tests, a short recording of scenarios/mpl_nominal.yaml,
# and the LEON2 link bytes of scenarios/mpl_leon2.yaml and of scenarios/mpl_leon2_two_dof.yaml
# (with a one-reference catalog, so that the catalog frames stay small) captured behind a
# native guest. Needs build/ (gnc, the node executables, gnc_guest_native) and build-fuzz/
# (gnc_fuzz_seeds: scripts/sanitize.sh --build-only). Works in a temporary folder it removes.
# Usage: tests/fuzz/make_seeds.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="$here/build/bin"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export GNC_CACHE_DIR="$work/cache"

"$bin/gnc" launch "$here/scenarios/mpl_nominal.yaml" --in-process --out "$work/nominal" --record "$work/nominal.mcap" >/dev/null

# The guest behind tee: what the bridge sends and what the guest answers, byte for byte.
cat >"$work/tee_guest.sh" <<TEE
#!/bin/sh
exec tee "\$GNC_SEED_CAPTURE.host_to_guest" | "$bin/gnc_guest_native" | tee "\$GNC_SEED_CAPTURE.guest_to_host"
TEE
chmod +x "$work/tee_guest.sh"
capture() {  # NAME SCENARIO
  GNC_SEED_CAPTURE="$work/$1" GNC_LEON2_LINK="native:$work/tee_guest.sh" \
    "$bin/gnc" launch "$2" --in-process --out "$work/$1.out" >/dev/null
}
capture nominal "$here/scenarios/mpl_leon2.yaml"
"$bin/gnc" prepare "$here/scenarios/mpl_leon2_two_dof.yaml" --out "$work/one_reference.gncs" \
  --points 41 --arcs 2 --references 1 --refine 1 --jobs 1 >/dev/null
sed "s|^\( *catalog:\).*|\1 $work/one_reference.gncs|" "$here/scenarios/mpl_leon2_two_dof.yaml" >"$work/two_dof.yaml"
capture two_dof "$work/two_dof.yaml"

"$here/build-fuzz/bin/gnc_fuzz_seeds" "$here/tests/fuzz/corpus" --recording "$work/nominal.mcap" \
  --link host_to_guest_nominal="$work/nominal.host_to_guest" --link guest_to_host_nominal="$work/nominal.guest_to_host" \
  --link host_to_guest_two_dof="$work/two_dof.host_to_guest" --link guest_to_host_two_dof="$work/two_dof.guest_to_host"
