#!/usr/bin/env bash
# From a fresh clone: install dependencies, build, and fly the thesis's package-delivery mission
# (Section 3.3.1). Results land in results/package-delivery/ (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out=results/package-delivery
./build/apps/arclmi/arclmi run package-delivery --out "$out"
echo "main job: results in $out (open $out/report.html in a browser)"
