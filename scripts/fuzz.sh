#!/usr/bin/env bash
# Fuzzes the mission-file parser with libFuzzer for a bounded time (fuzz/mission_file_fuzzer.cpp).
#   scripts/fuzz.sh [SECONDS]        (default 60)
# Configures build-fuzz with clang++ (ASan + UBSan + libFuzzer instrumentation, only the fuzzer and
# the libraries it links are built), runs the fuzzer for SECONDS on a scratch copy of the seed
# corpus (fuzz/corpus/mission_file) and the regression inputs (fuzz/regressions/mission_file),
# with the dictionary fuzz/mission_file.dict, a per-input timeout and a memory limit.
# Exit status 0: no finding; 1: a finding (crash, sanitizer report, non-ConfigError exception,
# unlocated message, timeout, out of memory), its input left in build-fuzz/fuzz-findings/ (replay
# with: build-fuzz/fuzz/mission_file_fuzzer FILE); 2: usage; other: the build failed.
# Environment: ARCLMI_FUZZ_BUILD_DIR (default build-fuzz), ARCLMI_FUZZ_JOBS (build jobs, nproc),
# ARCLMI_FUZZ_TIMEOUT_S (per input, 10), ARCLMI_FUZZ_RSS_MB (2048).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]   (a whole number >= 1, default 60)" >&2
  exit 2
fi
build="${ARCLMI_FUZZ_BUILD_DIR:-$repo/build-fuzz}"
jobs="${ARCLMI_FUZZ_JOBS:-$(nproc)}"
timeout_s="${ARCLMI_FUZZ_TIMEOUT_S:-10}"
rss_mb="${ARCLMI_FUZZ_RSS_MB:-2048}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DARCLMI_BUILD_FUZZERS=ON -DARCLMI_BUILD_TESTS=OFF -DARCLMI_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" --target mission_file_fuzzer -j "$jobs"

fuzzer="$build/fuzz/mission_file_fuzzer"
run="$build/fuzz-run/mission_file"          # scratch: the corpus grows here, not in the repo
findings="$build/fuzz-findings/mission_file"
rm -rf "$run"
mkdir -p "$run/corpus" "$findings"
cp "$repo"/fuzz/corpus/mission_file/* "$run/corpus/"
cp "$repo"/fuzz/regressions/mission_file/* "$run/corpus/" 2>/dev/null || true

echo "fuzz: mission_file_fuzzer for ${seconds} s (timeout ${timeout_s} s, rss ${rss_mb} MB)"
set +e
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}" \
  "$fuzzer" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" \
  -max_len=8192 -dict="$repo/fuzz/mission_file.dict" -print_final_stats=1 \
  -artifact_prefix="$findings/" "$run/corpus" 2>&1 | tee "$run/fuzz.log"
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  echo "fuzz: FINDING (libFuzzer exit status $status); input(s) in $findings:" >&2
  ls -l "$findings" >&2
  echo "fuzz: replay with $fuzzer <file>; add it to fuzz/regressions/mission_file/" >&2
  exit 1
fi
echo "fuzz: no finding in ${seconds} s ($(grep -o 'stat::number_of_executed_units: [0-9]*' "$run/fuzz.log" | grep -o '[0-9]*$') inputs)"
