#!/usr/bin/env bash
# Campaign throughput (issue 12): N package deliveries (default 1000, the payload drawn in
# [0.45, 0.55] kg) flown by `arclmi campaign run` with --jobs 1 and --jobs 2, against the bare
# flight loop of bench_missions (PackageDelivery/1000: one flight's loop, the LMI design excluded).
# Prints the loop time, both campaigns' wall times, the budget 1.2 x (N x loop / jobs) and the
# 2-job speed-up. Whole-process wall times: run it on a quiet machine (no timed test does this).
#
#   bash bench/campaign_throughput.sh [BUILD_DIR] [N]
set -euo pipefail
build="$(realpath "${1:-build}")"
n="${2:-1000}"
arclmi="$build/apps/arclmi/arclmi"
work="$(mktemp -d /tmp/arclmi-throughput.XXXXXX)"
trap 'rm -rf "$work"' EXIT

loop_ms=$("$build/bench/bench_missions" --benchmark_filter='PackageDelivery/1000/' \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=json |
  python3 -c 'import json,sys; b=json.load(sys.stdin)["benchmarks"];
print(next(x["real_time"] for x in b if x.get("aggregate_name")=="median"))')

cat > "$work/c.yaml" <<CAMPAIGN
campaign:
  name: throughput
  mission: package-delivery
  seed: 1
  runs: $n
  vary:
    payload.mass_kg: {uniform: [0.45, 0.55]}
CAMPAIGN
wall() {  # seconds of wall time of "$@"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null
  t1=$(date +%s.%N)
  python3 -c "print($t1 - $t0)"
}
t1=$(wall "$arclmi" campaign run "$work/c.yaml" --out "$work/j1" --jobs 1 --keep-worst 0 --keep-failures 0)
t2=$(wall "$arclmi" campaign run "$work/c.yaml" --out "$work/j2" --jobs 2 --keep-worst 0 --keep-failures 0)
python3 - "$loop_ms" "$t1" "$t2" "$n" "$work/j2/runs.csv" <<'PY'
import csv, sys
loop_ms, t1, t2, n = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
rows = list(csv.DictReader(open(sys.argv[5])))
loop_cpu = sum(float(r["cpu_time_s"]) for r in rows)
bare1, bare2 = n * loop_ms / 1000.0, n * loop_ms / 1000.0 / 2
print(f"one flight's loop (bench_missions PackageDelivery/1000, median of 5): {loop_ms:.2f} ms")
print(f"{n} deliveries, --jobs 1: {t1:.2f} s wall = {t1 / bare1:.3f} x the bare loops ({bare1:.2f} s)")
print(f"{n} deliveries, --jobs 2: {t2:.2f} s wall = {t2 / bare2:.3f} x (N x loop / 2 = {bare2:.2f} s); "
      f"budget 1.2 x = {1.2 * bare2:.2f} s")
print(f"speed-up of 2 jobs over 1: {t1 / t2:.3f}")
print(f"the campaign's flight loops in runs.csv: {loop_cpu:.2f} s of CPU ({loop_cpu / n * 1000:.2f} ms each)")
PY
