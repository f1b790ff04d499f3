#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (idempotent; sudo when not root).
# Usage: scripts/install-deps.sh [--leon2]   (--leon2 adds the SPARC cross tools and QEMU)
set -euo pipefail

PKGS=(build-essential cmake pkg-config openssl libssl-dev default-jre-headless
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev coinor-libipopt-dev libsundials-dev libyaml-cpp-dev
  libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev libzstd-dev liblz4-dev
  libgtest-dev libbenchmark-dev libadolc-dev libboost-system-dev gnuplot-nox
  slurm-wlm munge iproute2   # the one-node Slurm cluster of the tests (scripts/slurm/local_cluster.sh)
  cyclonedds-dev cyclonedds-tools  # a second DDS vendor: idl/ with idlc, the C example node (nodes/examples)
  clang libclang-rt-dev      # the sanitized build and the fuzz harnesses (scripts/sanitize.sh, scripts/fuzz.sh)
  g++-12-sparc64-linux-gnu g++-12-multilib-sparc64-linux-gnu
  lib32stdc++-12-dev-sparc64-cross libc6-dev-sparc-sparc64-cross
  )
# Node.js/npm (independent test readers) come from Debian unless a Node.js is already present.
command -v npm >/dev/null 2>&1 || PKGS+=(nodejs npm)
if [[ "${1:-}" == "--leon2" ]]; then
  PKGS+=(qemu-user qemu-system-sparc newlib-source)
fi

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
