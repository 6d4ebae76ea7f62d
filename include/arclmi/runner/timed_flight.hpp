#pragma once
/// @file
/// A flight timed by its caller: the loop itself (scenario::FlyMission) reads no clock.

#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {

/// MakeController(config), then FlyMission(config, controller, monitor) timed: sets
/// metrics.wall_time_s (steady clock) and metrics.cpu_time_s (this thread's CPU clock) of the
/// flight, the controller's design excluded. Throws as FlyMission does.
[[nodiscard]] FlightResult FlyMissionTimed(const FlightConfig& config,
                                           const FlightMonitor& monitor = {});

}  // namespace arclmi::scenario
