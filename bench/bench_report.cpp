// The result files of a run: log.csv of the package delivery (6,000 rows at 100 Hz), written by
// TimeSeriesLog::WriteCsv, per row and per byte. Whole-process figure: `arclmi run
// package-delivery --no-plots --no-report` (README "Benchmarks").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "arclmi/scenario/missions.hpp"

namespace {

void BM_WriteDeliveryLogCsv(benchmark::State& state) {
  const arclmi::scenario::FlightResult f =
      arclmi::scenario::FlyMission(arclmi::scenario::PackageDeliveryConfig());
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("arclmi_bench_log_" + std::to_string(::getpid()) + ".csv");
  for (auto _ : state) f.log.WriteCsv(path);
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() * bytes);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.log.rows()));
  state.counters["columns"] = static_cast<double>(f.log.columns().size());
}
BENCHMARK(BM_WriteDeliveryLogCsv)->Unit(benchmark::kMillisecond);

}  // namespace
