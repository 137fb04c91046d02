#!/usr/bin/env bash
# Runs the whole test suite: installs/builds what is missing, then ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --no-run
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
