#!/usr/bin/env bash
# The README's second command: installs what is needed, builds with warnings as errors, and runs
# the whole test suite with ctest. .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DDCQUAD_WERROR=ON -DDCQUAD_BUILD_TESTS=ON
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900
