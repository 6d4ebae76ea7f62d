#pragma once
/// @file
/// The ARC-LMI cascade (autopilot.hpp) as a FlightController, its design-value schema and its
/// registry entries: "arc-lmi", and the thesis's two comparison controllers as its switches,
/// "direct-adaptive" (robust term off) and "drc" (adaptation frozen).

#include <span>
#include <vector>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/controllers/controller_entry.hpp"
#include "arclmi/controllers/flight_controller.hpp"

namespace arclmi::controllers::arc_lmi {

/// The design values a mission file may set: sections roll, pitch, yaw (AttitudeChannelConfig),
/// altitude (AltitudeChannelConfig), north, east (PositionChannelConfig); defaults
/// DefaultAutopilotConfig().
[[nodiscard]] const std::vector<DesignValueSpec>& DesignValueSchema();

/// DefaultAutopilotConfig(type) with the schema's values of `values` applied (keys outside the
/// schema ignored). Throws std::invalid_argument (AutopilotConfig::Validate).
[[nodiscard]] AutopilotConfig ConfigFromDesignValues(ControllerType type,
                                                     const DesignValues& values);

/// summary.json's "design" of a cascade: ok, reason, and per channel its gain K, alpha, eps,
/// lambda_min(P) and the radius (2.40) certifies.
[[nodiscard]] DesignSummary SummarizeDesign(const DesignReport& report);

/// The cascade behind the controller seam; its typed outputs stay readable (autopilot(),
/// last_command()).
class ArcLmiController final : public FlightController {
 public:
  /// Autopilot::Build(config, model); throws as it does.
  ArcLmiController(const AutopilotConfig& config, const vehicle::QuadrotorParams& model,
                   double period_s);

  [[nodiscard]] controllers::Command Update(const Measurement& measurement,
                                            const Reference& reference) override;
  void Reset() override;
  [[nodiscard]] const DesignSummary& design() const override { return design_; }
  [[nodiscard]] const std::vector<TelemetryColumn>& telemetry_columns() const override;
  void Telemetry(std::span<double> values) const override;

  [[nodiscard]] const Autopilot& autopilot() const { return autopilot_; }
  /// The cascade's own output of the last Update() (the hover fallback before the first).
  [[nodiscard]] const arc_lmi::Command& last_command() const { return last_; }

 private:
  Autopilot autopilot_;
  DesignSummary design_;
  arc_lmi::Command last_;
};

/// "arc-lmi", "direct-adaptive", "drc", in that order.
[[nodiscard]] std::vector<ControllerEntry> RegistryEntries();

}  // namespace arclmi::controllers::arc_lmi
