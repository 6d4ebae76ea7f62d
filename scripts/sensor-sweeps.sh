#!/usr/bin/env bash
# The sweeps of docs/estimation.md "How far the tracking error grows": the package
# delivery and the building inspection flown on the true state (ideal) and on the rtk and gps
# estimates by every registered controller, one core, no files written (build/bench/envelope_sweep
# --controllers all --estimation), a Markdown table each on stdout. 707 flights, ~1 min of CPU.
# Run from a configured build:
#   nice -n 10 scripts/sensor-sweeps.sh [BUILD_DIR] > sensor-sweeps.md
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
sweep="$build/bench/envelope_sweep"
[[ -x "$sweep" ]] || { echo "sensor-sweeps.sh: $sweep not built (cmake --build $build --target envelope_sweep)" >&2; exit 2; }
c="$root/campaigns"
for campaign in sensors-delivery-ideal sensors-delivery sensors-inspection-ideal sensors-inspection; do
  by=()
  [[ "$campaign" == *-ideal ]] || by=(--by sensors.profile)
  "$sweep" "$c/$campaign.yaml" --controllers all --estimation "${by[@]}"
  echo
done
