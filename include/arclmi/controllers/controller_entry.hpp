#pragma once
/// @file
/// What a controller tells the registry about itself: its name, a one-line description, the
/// schema of its design values (what a mission file may set under `controller:`), and its factory.
/// A controller's folder provides its entries (e.g. controllers/arc_lmi/arc_lmi_controller.hpp);
/// controllers/registry.hpp lists them all.

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers {

/// The allowed values of a design value: min <= value <= max, either end exclusive (the
/// mission-file reader checks them, config::Range, and words its messages).
struct ValueRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
};

/// One design value a controller accepts: `section.key` of the mission file's `controller:`.
struct DesignValueSpec {
  std::string section;      ///< e.g. "altitude"
  std::string key;          ///< e.g. "gamma_c_m" (the unit in the name where it has one)
  std::string unit;         ///< for messages and docs, e.g. "1/s"; empty when dimensionless
  std::string description;  ///< one line
  double default_value = 0.0;
  ValueRange range;
  /// "section.key", the key of DesignValues.
  [[nodiscard]] std::string Path() const { return section + "." + key; }
};

/// Design values of a mission: "section.key" -> value, only those the mission sets (a controller
/// takes its defaults for the rest and ignores the keys outside its schema).
using DesignValues = std::map<std::string, double, std::less<>>;

/// The value of `spec` in `values`, or its default.
[[nodiscard]] double DesignValue(const DesignValues& values, const DesignValueSpec& spec);

/// A registered controller.
struct ControllerEntry {
  std::string name;         ///< as written in mission files and on the command line
  std::string description;  ///< one line, for `arclmi list`, --help and the docs
  std::vector<DesignValueSpec> design_values;
  /// Checks the values that are each in range but may be inconsistent together (e.g. a minimum
  /// above a maximum); throws std::invalid_argument naming field, value, allowed range and unit.
  std::function<void(const DesignValues&)> check;
  /// Builds the controller for `model` (the vehicle the controller believes it flies, with the
  /// plant's rotor limits), the mission's design values (keys outside the schema are ignored) and
  /// its period [s]. Throws std::invalid_argument for bad inputs; an infeasible design is in the
  /// controller's design(), not thrown.
  std::function<std::unique_ptr<FlightController>(const vehicle::QuadrotorParams& model,
                                                  const DesignValues& values, double period_s)>
      make;
};

}  // namespace arclmi::controllers
