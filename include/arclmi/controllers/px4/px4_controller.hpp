#pragma once
/// @file
/// PX4's cascade (px4_cascade.hpp) behind the controller seam: "px4". Its design values are PX4's
/// parameters (sections position, attitude, rate, hover_thrust, sensors; keys PX4's names in
/// lower case with units), defaults PX4's (docs/baselines.md).

#include <vector>

#include "arclmi/controllers/baseline_controller.hpp"
#include "arclmi/controllers/controller_entry.hpp"
#include "arclmi/controllers/px4/px4_cascade.hpp"

namespace arclmi::controllers::px4 {

/// The design values a mission file may set, with PX4's defaults and ranges.
[[nodiscard]] const std::vector<DesignValueSpec>& DesignValueSchema();
/// Px4Params{} with the schema's values of `values` applied; throws std::invalid_argument
/// (Px4Params::Validate).
[[nodiscard]] Px4Params ParamsFromDesignValues(const DesignValues& values);

class Px4Controller final : public BaselineController {
 public:
  Px4Controller(const Px4Params& params, const vehicle::QuadrotorParams& model, double period_s);
  [[nodiscard]] const Px4Cascade& cascade() const { return cascade_; }

 private:
  LawOutput Step(const control::VehicleState& state, const Reference& reference,
                 std::span<double> telemetry) override;
  void Allocated(const allocation::Allocation& allocation) override;
  void ResetLaw() override;

  Px4Params params_;
  vehicle::QuadrotorParams model_;
  Px4Cascade cascade_;
};

/// "px4".
[[nodiscard]] ControllerEntry RegistryEntry();

}  // namespace arclmi::controllers::px4
