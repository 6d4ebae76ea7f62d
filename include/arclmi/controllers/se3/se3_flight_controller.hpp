#pragma once
/// @file
/// The geometric SE(3) controller (se3_controller.hpp) behind the controller seam: "se3" (Lee et
/// al. as published, with the common tilt envelope) and "se3-i" (with the position integral of
/// Goodarzi et al.). Design values: sections position, attitude, integral, envelope.

#include <vector>

#include "arclmi/controllers/baseline_controller.hpp"
#include "arclmi/controllers/controller_entry.hpp"
#include "arclmi/controllers/se3/se3_controller.hpp"

namespace arclmi::controllers::se3 {

/// The design values of "se3" (integral = false) or "se3-i" (true), defaults from
/// DefaultSe3Config() / DefaultSe3IntegralConfig().
[[nodiscard]] const std::vector<DesignValueSpec>& DesignValueSchema(bool integral);
/// The default configuration with the schema's values of `values` applied; throws
/// std::invalid_argument (Se3Config::Validate).
[[nodiscard]] Se3Config ConfigFromDesignValues(bool integral, const DesignValues& values);

class Se3FlightController final : public BaselineController {
 public:
  Se3FlightController(const Se3Config& config, const vehicle::QuadrotorParams& model,
                      double period_s);
  [[nodiscard]] const Se3Controller& law() const { return law_; }

 private:
  LawOutput Step(const control::VehicleState& state, const Reference& reference,
                 std::span<double> telemetry) override;
  void ResetLaw() override;

  Se3Config config_;
  vehicle::QuadrotorParams model_;
  Se3Controller law_;
};

/// "se3", "se3-i".
[[nodiscard]] std::vector<ControllerEntry> RegistryEntries();

}  // namespace arclmi::controllers::se3
