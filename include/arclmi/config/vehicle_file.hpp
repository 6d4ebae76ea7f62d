#pragma once
/// @file
/// Vehicle files (e.g. vehicles/iris.yaml): the quadrotor parameters of Table 3.1 with the unit
/// in every key. Every physical key and both rotor speed limits are required (a forgotten key
/// must not silently become an IRIS value); drag_frame, rotor_reaction_torque and payload are
/// optional (defaults: inertial, false, none).
///
///   name: iris
///   mass_kg: 1.282            g_mps2: 9.81
///   ixx_kgm2, iyy_kgm2, izz_kgm2, ixz_kgm2, i_r_kgm2
///   k_t_ns2, b_nms2, k_s_kg_per_m, k_u_kg_per_m, k_m_per_s
///   l_phi_f_m, l_phi_b_m, l_theta_f_m, l_theta_b_m
///   omega_min_radps, omega_max_radps
///   drag_frame: inertial | body          rotor_reaction_torque: false
///   payload: {mass_kg: 0.5, release_time_s: 20.0,
///             release_factors: {ixx: 0.95, iyy: 0.95, izz: 0.90, ixz: 0.90, k_s: 0.90, k_u: 0.90}}
/// Unknown keys are errors with the nearest valid key suggested; values outside their range are
/// errors naming file:line:column, key, value, range and unit.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arclmi/config/yaml_view.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::config {

struct VehicleFile {
  std::string name;                         ///< free-form vehicle name
  vehicle::QuadrotorParams params;          ///< validated
  std::optional<vehicle::Payload> payload;  ///< present if the file has a payload section
};

/// Reads a vehicle from a mapping node (e.g. the `vehicle:` section of a scenario).
/// Throws ConfigError.
[[nodiscard]] VehicleFile ReadVehicle(const YamlView& node);
/// Reads a controller's model (a mission file's `controller.model:` mapping): the keys of a
/// vehicle file, every one optional, over `base` (the flown vehicle without its payload), and
/// the factors `mass_factor` (mass_kg), `inertia_factor` (ixx, iyy, izz, ixz: the body's, not the
/// rotors' i_r) and `drag_factor` (k_s, k_u), each in (0, 10], applied after the keys. No
/// payload, no name required. Validated like a vehicle. Throws ConfigError.
[[nodiscard]] vehicle::QuadrotorParams ReadVehicleOver(const YamlView& node,
                                                       const vehicle::QuadrotorParams& base);
/// Loads and reads a vehicle file. Throws ConfigError (also for a missing or unreadable file).
[[nodiscard]] VehicleFile LoadVehicleFile(const std::filesystem::path& path);

/// The vehicles a mission file may name instead of giving a mapping (`vehicle: iris`: Table 3.1
/// with the documented rotor limits, vehicle::IrisTable31()); nullopt for another name.
[[nodiscard]] std::optional<vehicle::QuadrotorParams> NamedVehicle(std::string_view name);
/// Their names ("iris"); a mission without `vehicle:` flies the first.
[[nodiscard]] std::vector<std::string> NamedVehicleNames();

/// The mapping of a vehicle file for `params` (every key ReadVehicle reads except payload;
/// numbers in their shortest exact form): ReadVehicle of it gives `params` back bit for bit.
[[nodiscard]] YAML::Node VehicleYaml(const std::string& name,
                                     const vehicle::QuadrotorParams& params);

}  // namespace arclmi::config
