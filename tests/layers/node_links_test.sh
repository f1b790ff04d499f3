#!/usr/bin/env bash
# A node executable links only what it runs: none of the given executables loads Ipopt or ADOL-C
# (ldd) or carries code of an offline or tools library (nm: no symbol of their namespaces);
# with --no-sundials, none loads SUNDIALS either (the nodes that run no truth simulation).
# Usage: tests/layers/node_links_test.sh [--no-sundials] EXECUTABLE...
set -euo pipefail
forbidden='ipopt|adolc|coinmumps'
if [[ "${1:-}" == "--no-sundials" ]]; then
  forbidden+='|sundials'
  shift
fi
offline='gnc::(ocp|entry_ocp|feedback_analysis|rocket_car|catalog_cache|campaign|replay|plot|bench)::'
status=0
for exe in "$@"; do
  name=$(basename "$exe")
  libs=$(ldd "$exe" | grep -Eo "lib($forbidden)[^ ]*" | sort -u | tr '\n' ' ' || true)
  if [[ -n "$libs" ]]; then
    echo "FAIL: $name loads $libs(ldd $exe)" >&2
    status=1
  fi
  syms=$(nm -C "$exe" | grep -Eo "$offline[A-Za-z_]+" | sort -u | head -n 5 | tr '\n' ' ' || true)
  if [[ -n "$syms" ]]; then
    echo "FAIL: $name carries offline or tools code: $syms(nm -C $exe)" >&2
    status=1
  fi
done
[[ $status -eq 0 ]] && echo "node_links: $# node executables load none of $forbidden and carry no offline or tools code"
exit $status
