#!/usr/bin/env bash
# The README's first command: installs what is needed, builds (Release), and remeshes the bundled
# real model data/fandisk.off into build/fandisk_quads.obj, printing the quality report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DDCQUAD_BUILD_TESTS=OFF
./build/bin/dcquad remesh data/fandisk.off build/fandisk_quads.obj --report build/fandisk_report.json
echo "report: build/fandisk_report.json"
