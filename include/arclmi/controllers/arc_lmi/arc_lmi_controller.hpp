#pragma once
/// @file
/// The ARC-LMI cascade (autopilot.hpp) as a FlightController, its design-value schema and its
/// registry entries: "arc-lmi", and the thesis's two comparison controllers as its switches,
/// "direct-adaptive" (robust term off) and "drc" (adaptation frozen).

#include <array>
#include <limits>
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

/// The certified bound (2.40), errata item 4, checked over one flight: at every step, for each
/// LMI channel (roll, pitch, yaw, altitude), ||z(t)|| = ||(z1, z2)|| against
/// control::ErrorBound(config, t), t the time since the first step (the bound's premise z(0) = 0
/// is that step, not checked: the bound is 0 there). Keeps, per channel, the largest ||z|| / bound
/// and when it first exceeded 1. The position channels (backstepping) certify no bound. Cheap: no
/// exp once the bound's growth 1 - exp(-2 alpha t) is 1 in double precision.
class CertifiedBoundCheck {
 public:
  static constexpr int kChannels = kAltitude + 1;
  struct Channel {
    bool checked = false;  ///< LMI-designed with its robust term (not direct-adaptive), design ok
    double max_error_to_bound = 0;  ///< [-] max over the steps t > 0 of ||z|| / bound
    double first_outside_s = std::numeric_limits<double>::quiet_NaN();  ///< [s] NaN: never
  };

  explicit CertifiedBoundCheck(const DesignReport& design);
  /// One step at `t_s` with the channels' errors of that step (non-finite errors are skipped).
  void Observe(double t_s, const std::array<ChannelTelemetry, kChannelCount>& channels);
  /// Back to before the first step.
  void Reset();
  [[nodiscard]] const std::array<Channel, kChannels>& channels() const { return channels_; }
  /// False when no channel certifies a bound (direct-adaptive: no robust term; a failed design).
  [[nodiscard]] bool AnyChecked() const;
  /// How many checked channels left their bound.
  [[nodiscard]] int ChannelsOutside() const;
  /// {"channels_outside": n, "roll": {"inside", "max_error_to_bound", "first_outside_s"}, ...}
  /// (the unchecked channels left out).
  [[nodiscard]] nlohmann::json Json() const;

 private:
  struct Constants {
    double level = 0;      ///< eps / (lambda_min(P) alpha): the bound squared as t -> inf
    double two_alpha = 0;  ///< [1/s]
    double settled_s = 0;  ///< [s] from here on 1 - exp(-2 alpha t) == 1 exactly
  };
  std::array<Constants, kChannels> constants_{};
  std::array<Channel, kChannels> channels_{};
  std::array<double, kChannels> max_ratio_sq_{};
  double t0_s_ = std::numeric_limits<double>::quiet_NaN();
};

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
  /// {"certified_bound": CertifiedBoundCheck::Json()}; empty when no channel certifies a bound.
  [[nodiscard]] nlohmann::json FlightChecks() const override;

  [[nodiscard]] const Autopilot& autopilot() const { return autopilot_; }
  [[nodiscard]] const CertifiedBoundCheck& bound_check() const { return bound_check_; }
  /// The cascade's own output of the last Update() (the hover fallback before the first).
  [[nodiscard]] const arc_lmi::Command& last_command() const { return autopilot_.last_output(); }

 private:
  Autopilot autopilot_;
  DesignSummary design_;
  CertifiedBoundCheck bound_check_;
};

/// "arc-lmi", "direct-adaptive", "drc", in that order.
[[nodiscard]] std::vector<ControllerEntry> RegistryEntries();

}  // namespace arclmi::controllers::arc_lmi
