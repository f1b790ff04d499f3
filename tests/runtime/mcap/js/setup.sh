#!/bin/sh
# Installs the independent reader's npm packages (pinned by package-lock.json) into DIR, which
# holds copies of package.json and package-lock.json. Skips the install when DIR already holds
# exactly this lock file's packages.
set -u
dir="$1"
cd "$dir" || exit 1
if [ -f node_modules/.gnc-lock ] && cmp -s package-lock.json node_modules/.gnc-lock; then
  exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "mcap js setup: npm is not installed (scripts/install-deps.sh installs nodejs and npm)" >&2
  exit 1
fi
if ! npm ci --no-audit --no-fund --fetch-retries=1 --fetch-timeout=30000; then
  echo "mcap js setup: 'npm ci' failed in $dir: the npm registry may be unreachable;" \
       "the independent-reader tests need @mcap/core, lz4js and fzstd from it" >&2
  exit 1
fi
cp package-lock.json node_modules/.gnc-lock
