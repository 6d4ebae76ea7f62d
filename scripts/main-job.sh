#!/usr/bin/env bash
# From a fresh clone: install dependencies, build, and fly the main thesis mission.
# Results land in results/ (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out=results/manipulator
./build/apps/arclmi/arclmi run manipulator --out "$out"
echo "main job: results in $out"
