#!/usr/bin/env bash
# Runs a fuzz harness once over every file of the given folders (seeds and reproducers), as a
# regression test: it fails if any input crashes, leaks or trips a sanitizer. Writes nothing.
# Usage: run_inputs.sh HARNESS DIR...
set -euo pipefail
harness="$1"
shift
inputs=()
for dir in "$@"; do
  [[ -d "$dir" ]] || continue
  while IFS= read -r -d '' f; do inputs+=("$f"); done < <(find "$dir" -type f -print0 | sort -z)
done
if ((${#inputs[@]} == 0)); then
  echo "run_inputs.sh: no inputs in $*" >&2
  exit 1
fi
exec "$harness" "${inputs[@]}"
