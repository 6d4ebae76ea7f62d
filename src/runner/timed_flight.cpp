#include "arclmi/runner/timed_flight.hpp"

#include <chrono>
#include <ctime>
#include <memory>

namespace arclmi::scenario {
namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

FlightResult FlyMissionTimed(const FlightConfig& config, const FlightMonitor& monitor) {
  config.Validate();
  const std::unique_ptr<controllers::FlightController> controller = MakeController(config);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  FlightResult result = FlyMission(config, *controller, monitor);
  result.metrics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics.cpu_time_s = ThreadCpuSeconds() - cpu_start;
  return result;
}

}  // namespace arclmi::scenario
