#pragma once
/// @file
/// Cascaded INDI (indi_controller.hpp) behind the controller seam: "indi". Design values:
/// sections position, attitude, filter, envelope.

#include <vector>

#include "arclmi/controllers/baseline_controller.hpp"
#include "arclmi/controllers/controller_entry.hpp"
#include "arclmi/controllers/indi/indi_controller.hpp"

namespace arclmi::controllers::indi {

[[nodiscard]] const std::vector<DesignValueSpec>& DesignValueSchema();
/// IndiConfig{} with the schema's values applied; throws std::invalid_argument (Validate).
[[nodiscard]] IndiConfig ConfigFromDesignValues(const DesignValues& values);

class IndiFlightController final : public BaselineController {
 public:
  IndiFlightController(const IndiConfig& config, const vehicle::QuadrotorParams& model,
                       double period_s);
  [[nodiscard]] const IndiController& law() const { return law_; }

 private:
  LawOutput Step(const control::VehicleState& state, const Reference& reference,
                 std::span<double> telemetry) override;
  void ResetLaw() override;

  IndiConfig config_;
  vehicle::QuadrotorParams model_;
  IndiController law_;
};

/// "indi".
[[nodiscard]] ControllerEntry RegistryEntry();

}  // namespace arclmi::controllers::indi
