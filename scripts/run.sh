#!/usr/bin/env bash
# The main job: set up (packages, build) and launch a scenario end to end over Fast DDS.
# Usage: scripts/run.sh [SCENARIO.yaml] [gnc launch options...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenario="${1:-$here/scenarios/mpl_nominal.yaml}"
shift || true
"$here/scripts/build.sh"
exec "$here/build/bin/gnc" launch "$scenario" "$@"
