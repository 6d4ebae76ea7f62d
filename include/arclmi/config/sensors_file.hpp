#pragma once
/// @file
/// The `sensors:` section of a mission file (docs/missions.md "Mission files", docs/sensors.md):
/// which sensors the flight measures with and how the navigation filter is set, as an
/// estimation::NavigationSpec.
///
///   sensors:
///     profile: rtk                 # ideal (the default: the true state) | rtk | gps
///     seed: 1                      # the sensors' noise
///     imu: {rate_hz: 1000, latency_s: 0, bias_update_period_s: 0.01,
///           gyro: {range_radps, resolution_radps, noise_density_radps_per_rthz,
///                  bias_random_walk_radps2_per_rthz, bias_instability_radps,
///                  bias_correlation_time_s, turn_on_bias_radps: [x, y, z] or one value},
///           accel: {the same with mps2, mps3: range_mps2, ..., turn_on_bias_mps2}}
///     baro: {rate_hz, latency_s, noise_pa, resolution_pa, range_min_pa, range_max_pa,
///            turn_on_offset_sigma_pa, offset_random_walk_pa_per_sqrt_s, home_altitude_msl_m}
///     mag: {rate_hz, latency_s, noise_gauss, resolution_gauss, range_gauss,
///           hard_iron_sigma_gauss, field_ned_gauss: [N, E, D]}
///     gps: {rate_hz, latency_s, horizontal_white_m, vertical_white_m, horizontal_gm_sigma_m,
///           vertical_gm_sigma_m, gm_correlation_time_s, horizontal_velocity_sigma_mps,
///           vertical_velocity_sigma_mps, north_resolution_m, east_resolution_m,
///           down_resolution_m, velocity_resolution_mps, outages_s: [[start, end], ...]}
///     estimator: {predict_period_s, gps_delay_s, alignment_s, coarse_alignment_s,
///                 gps_position_gate_sd, gps_velocity_gate_sd, baro_gate_sd, mag_gate_sd,
///                 output_velocity_tau_s, output_position_tau_s}
///
/// Every value overrides the profile's (sensors::SensorProfile) inside its allowed range
/// (sensors::LimitOf, estimation::EstimatorLimitOf; docs/sensors.md "Allowed values"); with
/// `profile: ideal` no other key is allowed (there are no sensors to set).

#include "arclmi/config/yaml_view.hpp"
#include "arclmi/estimation/navigation_system.hpp"

namespace arclmi::config {

/// Reads a `sensors:` section. Throws ConfigError located at the offending key (also for a
/// combination the sensor or filter validation rejects, located at the section).
[[nodiscard]] estimation::NavigationSpec ParseSensorsSection(const YamlView& sensors);

/// The error of a rule the sensors or the filter check in code, whose message reads
/// "sensors.KEY = VALUE: allowed ..." (sensors::ThrowNotAllowed): located at KEY if the section
/// sets it ("sensors.gps.rate_hz: value 5000: allowed ..."), else at the section ("sensors:
/// imu.rate_hz = 1000: allowed ..."), the key named once. Any other message at the section.
[[nodiscard]] ConfigError SensorsRuleError(const YamlView& sensors, const std::string& message);

}  // namespace arclmi::config
