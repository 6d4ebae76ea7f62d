#!/usr/bin/env bash
# The flight-envelope sweeps of docs/autopilot.md "Flight envelope": every campaign below flown
# on one core by build/bench/envelope_sweep (no files written), a Markdown table each on stdout.
# About 1,100 flights, ~1-2 min of CPU. Run from a configured build:
#   nice -n 10 scripts/envelope-sweeps.sh [BUILD_DIR] > sweeps.md
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
sweep="$build/bench/envelope_sweep"
[[ -x "$sweep" ]] || { echo "envelope-sweeps.sh: $sweep not built (cmake --build $build --target envelope_sweep)" >&2; exit 2; }
c="$root/campaigns"
"$sweep" "$c/inspection-200-seeds.yaml"
echo
"$sweep" "$c/delivery-wind-envelope.yaml" --by wind.turbulence.model --by wind.constant.speed_mps
echo
"$sweep" "$c/comparison-gust-9.yaml" --by 'wind.gusts[0].peak_ned_mps'
echo
"$sweep" "$c/delivery-payloads.yaml" --by payload.mass_kg
echo
"$sweep" "$c/inspection-100hz.yaml"
echo
"$sweep" "$c/survey-100-seeds.yaml"
echo
"$sweep" "$c/model-mismatch-delivery.yaml" --by wind.turbulence.model --by controller.model.mass_factor
