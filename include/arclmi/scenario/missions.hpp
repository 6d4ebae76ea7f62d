#pragma once
/// @file
/// The thesis missions of Section 3.3 as built-in flight configurations. Every value the thesis
/// does not give is chosen in missions.cpp next to the definition, with its reason, and listed in
/// docs/missions.md. Their runners (`arclmi run NAME --out DIR`) are runner/mission_runs.hpp.
///
///   package-delivery       Section 3.3.1, Figures 3.9-3.15
///   controller-comparison  Figures 3.16-3.17, flown by arc-lmi, direct-adaptive and drc
///   building-inspection    Section 3.3.2, Figures 3.18-3.23 (Dryden seed selectable)

#include <cstdint>
#include <string>
#include <vector>

#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {

/// Default Dryden seed of the building inspection.
inline constexpr std::uint64_t kDefaultInspectionSeed = 42;

/// Section 3.3.1: 10 m -> 5 m, release 0.5 kg, back to 10 m, 1 m/s wind from the north-west.
[[nodiscard]] FlightConfig PackageDeliveryConfig();
/// Figures 3.16-3.17 for one controller: h_d = 10 + sin(0.5 t), 1 m/s NW wind, 7 m/s downward
/// gust 5-12 s, 0.5 kg released at 10 s, 30 s.
[[nodiscard]] FlightConfig ControllerComparisonConfig(const std::string& controller);
/// Section 3.3.2: 0.25 kg on board, around a right-angle corner at 10 m, Dryden turbulence (seed)
/// and a 7 m/s downward gust 6-12 s, 45 s.
[[nodiscard]] FlightConfig BuildingInspectionConfig(std::uint64_t seed = kDefaultInspectionSeed);

/// The three controllers of the comparison in report order.
[[nodiscard]] std::vector<std::string> ComparisonControllers();

}  // namespace arclmi::scenario
