#pragma once
/// @file
/// Mission files (scenarios/*.yaml, docs/missions.md "Mission files"): everything one run needs.
/// Read with YamlView, so every error names file:line:column, the key path, what was found and
/// what is allowed; unknown keys suggest the nearest valid key. Sections:
///
///   name: package-delivery            description: "one line"
///   vehicle: iris                     # the built-in Table 3.1 IRIS, or a mapping with the keys of
///                                     # vehicles/iris.yaml (config/vehicle_file.hpp)
///   payload: {mass_kg: 0.5, release_time_s: 10}   # optional; no time: released by a waypoint
///   wind: {...}                       # the wind: section of config/wind_file.hpp
///   controller: {type: arc-lmi, altitude: {gamma_c_m: 5}}   # type: one name or a list (a
///                                     # comparison); roll/pitch/yaw/altitude/north/east override
///                                     # the design values of controllers::arc_lmi::DefaultAutopilotConfig
///   guidance: {a_per_s: 0.5, heading_a_per_s: 0.5, reached_radius_m: 0.25,
///              heading_min_horizontal_m: 0.5}
///   waypoints: [{n_m: 5, e_m: 0, h_m: 7.5, hold_s: 0, action: release-payload,
///                action_delay_s: 0}, ...]               # or
///   reference: {type: sinusoidal-altitude, n_m: 0, e_m: 0, mean_h_m: 10, amplitude_m: 1,
///               omega_radps: 0.5, psi_deg: 0}
///   start: {n_m: 0, e_m: 0, h_m: 10, v_ned_mps: [0, 0, 0], psi_deg: 0}
///   simulation: {duration_s: 60, plant_dt_s: 0.001, controller_rate_hz: 1000,
///                log_period_s: 0.01, max_tilt_deg: 90, ground_altitude_m: 0}
///   metrics: {thesis_max_position_error_m: 0.1, gust_window_s: [5, 12], late_window_start_s: 15}
///   buildings: [{min_m: [N, E, 0], max_m: [N, E, height]}]
///
/// The parser lives in arclmi_scenario (it builds scenario::FlightConfig), its header here with the
/// other user-file readers.

#include <filesystem>
#include <string>
#include <vector>

#include "arclmi/config/yaml_view.hpp"
#include "arclmi/scenario/flight.hpp"

namespace arclmi::config {

/// [-] most log rows a mission file may ask for (duration_s / log_period_s): the runner reserves
/// them up front, 35 columns of 8 bytes each (280 MB at this limit).
inline constexpr double kMaxLogRows = 1e6;

/// A mission read from a file: one flight per controller type listed (one for a single type).
struct MissionFile {
  std::string name;
  std::string description;
  std::vector<scenario::FlightConfig> flights;  ///< each validated (FlightConfig::Validate)
};

/// Reads a mission from the document's root mapping. Throws ConfigError (also when the
/// assembled flight is inconsistent, located at the root).
[[nodiscard]] MissionFile ReadMissionFile(const YamlView& root);

/// A mission's `controller:` section as flown by `controller` instead of the controller(s) it
/// was written for: `type: controller`, the design values its schema accepts (kept as written),
/// without the design values that only other registered controllers accept (an ARC-LMI
/// `altitude: {gamma_c_m: 5}` flown by px4), and every other key kept, so that the reader still
/// refuses a misspelt one. A section left empty is dropped. `section` may be undefined (none).
/// `controller` must be registered (std::invalid_argument otherwise).
[[nodiscard]] YAML::Node ControllerSectionFor(const YAML::Node& section,
                                              const std::string& controller);

/// Loads and reads a mission file; the name defaults to the file's stem. Throws ConfigError
/// (also for a missing or unreadable file).
[[nodiscard]] MissionFile LoadMissionFile(const std::filesystem::path& path);

}  // namespace arclmi::config
