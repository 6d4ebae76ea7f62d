// The ARC-LMI cascade behind the controller seam: schema, factory, telemetry, design summary.
#include "arclmi/controllers/arc_lmi/arc_lmi_controller.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "arclmi/controllers/design_binding.hpp"

namespace arclmi::controllers::arc_lmi {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ValueRange kPositive{0.0, kInf, true, false};
constexpr ValueRange kNonNegative{0.0, kInf, false, false};
constexpr ValueRange kFraction{0.0, 1.0, false, true};  // [0, 1)

using Binding = DesignBinding<AutopilotConfig>;

/// A field of one channel's configuration inside AutopilotConfig.
template <class Section>
std::function<double&(AutopilotConfig&)> Member(Section AutopilotConfig::*section,
                                                double Section::*field) {
  return [section, field](AutopilotConfig& c) -> double& { return (c.*section).*field; };
}

struct FieldInfo {
  const char* key;
  const char* unit;
  const char* description;
  ValueRange range;
};

template <class Section>
void AddSection(const char* section, Section AutopilotConfig::*member,
                const std::vector<std::pair<FieldInfo, double Section::*>>& fields,
                std::vector<Binding>& out) {
  for (const auto& [info, field] : fields) {
    out.push_back({{section, info.key, info.unit, info.description, 0.0, info.range},
                   Member(member, field)});
  }
}

template <class Section>
using Fields = std::vector<std::pair<FieldInfo, double Section::*>>;

// The design values of one attitude channel (roll, pitch and yaw share them).
Fields<AttitudeChannelConfig> AttitudeFields() {
  using A = AttitudeChannelConfig;
  return {
      {{"alpha_per_s", "1/s", "LMI decay rate alpha", kPositive}, &A::alpha_per_s},
      {{"epsilon", "rad^2/s^3", "eps of (3.50): bound on eta times the smoothing loss", kPositive},
       &A::epsilon},
      {{"delta_radps2", "rad/s^2", "bound on |Delta| (residuals, cross terms)", kNonNegative},
       &A::delta_radps2},
      {{"coefficient_spread", "", "relative half-width of the bounds of c1..c3", kFraction},
       &A::coefficient_spread},
      {{"input_gain_min_ratio", "", "c4_min / c4_nominal", kPositive}, &A::input_gain_min_ratio},
      {{"input_gain_max_ratio", "", "c4_max / c4_nominal", kPositive}, &A::input_gain_max_ratio},
      {{"gamma_coefficients", "", "adaptation gain Gamma of c1..c3", kNonNegative},
       &A::gamma_coefficients},
      {{"gamma_input_gain", "", "adaptation gain Gamma of c4", kNonNegative}, &A::gamma_input_gain},
  };
}

// The design values of the altitude channel.
Fields<AltitudeChannelConfig> AltitudeFields() {
  using H = AltitudeChannelConfig;
  return {
      {{"alpha_per_s", "1/s", "LMI decay rate alpha", kPositive}, &H::alpha_per_s},
      {{"epsilon", "m^2/s^3", "eps of (3.50)", kPositive}, &H::epsilon},
      {{"delta_mps2", "m/s^2", "bound on |Delta_h|", kNonNegative}, &H::delta_mps2},
      {{"mass_min_ratio", "", "lower mass bound over the model's mass: c_m <= 1/(ratio m0)",
        kPositive},
       &H::mass_min_ratio},
      {{"mass_max_ratio", "", "upper mass bound over the model's mass: c_m >= 1/(ratio m0)",
        kPositive},
       &H::mass_max_ratio},
      {{"gamma_c_m", "", "adaptation gain Gamma of c_m = 1/m", kNonNegative}, &H::gamma_c_m},
      {{"c_h_min_ratio", "", "lower bound of c_h = k_u / m over the model's", kNonNegative},
       &H::c_h_min_ratio},
      {{"c_h_max_ratio", "", "upper bound of c_h over the model's", kNonNegative},
       &H::c_h_max_ratio},
      {{"gamma_c_h", "", "adaptation gain Gamma of c_h", kNonNegative}, &H::gamma_c_h},
  };
}

// The design values of the north or east position channel.
Fields<PositionChannelConfig> PositionFields() {
  using P = PositionChannelConfig;
  return {
      {{"k_position_per_s", "1/s", "backstepping gain k1 (N) or k3 (E)", kPositive},
       &P::k_position_per_s},
      {{"k_velocity_per_s", "1/s", "backstepping gain k2 (N) or k4 (E) of (3.70), (3.71)",
        kPositive},
       &P::k_velocity_per_s},
      {{"epsilon", "m^2/s^3", "eps of the robust term", kPositive}, &P::epsilon},
      {{"delta_mps2", "m/s^2", "bound on |Delta_N| (wind drag and turbulence)", kNonNegative},
       &P::delta_mps2},
      {{"mass_min_ratio", "", "lower mass bound over the model's mass: c1 <= 1/(ratio m0)",
        kPositive},
       &P::mass_min_ratio},
      {{"mass_max_ratio", "", "upper mass bound over the model's mass: c1 >= 1/(ratio m0)",
        kPositive},
       &P::mass_max_ratio},
      {{"gamma_c1", "", "adaptation gain Gamma of c1 = 1/m", kNonNegative}, &P::gamma_c1},
      {{"c2_min_ratio", "", "lower bound of c2 = k_s / m over the model's", kNonNegative},
       &P::c2_min_ratio},
      {{"c2_max_ratio", "", "upper bound of c2 over the model's", kNonNegative}, &P::c2_max_ratio},
      {{"gamma_c2", "", "adaptation gain Gamma of c2 (without the wind estimate)", kNonNegative},
       &P::gamma_c2},
      {{"wind_max_mps", "m/s",
        "bound of the adapted steady wind along the axis (0: drag on the ground velocity, c2 "
        "adapted)",
        kNonNegative},
       &P::wind_max_mps},
      {{"gamma_wind", "", "adaptation gain Gamma of the wind estimate", kPositive}, &P::gamma_wind},
      {{"wind_error_cover_mps", "m/s", "wind-estimate error the robust term covers", kNonNegative},
       &P::wind_error_cover_mps},
      {{"wind_sensitivity_floor_mps", "m/s", "floor on the air speed in the wind's regressor",
        kPositive},
       &P::wind_sensitivity_floor_mps},
      {{"drag_coefficient_cover", "", "relative error of c2 = k_s c1_hat covered by Delta",
        kFraction},
       &P::drag_coefficient_cover},
      {{"mass_error_cover", "",
        "with the wind estimate: relative error of the altitude channel's 1/m the robust term "
        "covers (0: the channel adapts its own c1)",
        kFraction},
       &P::mass_error_cover},
  };
}

std::vector<Binding> MakeBindings() {
  const auto attitude = AttitudeFields();
  const auto position = PositionFields();
  std::vector<Binding> b;
  AddSection("roll", &AutopilotConfig::roll, attitude, b);
  AddSection("pitch", &AutopilotConfig::pitch, attitude, b);
  AddSection("yaw", &AutopilotConfig::yaw, attitude, b);
  AddSection("altitude", &AutopilotConfig::altitude, AltitudeFields(), b);
  AddSection("north", &AutopilotConfig::north, position, b);
  AddSection("east", &AutopilotConfig::east, position, b);
  return WithDefaults(std::move(b), DefaultAutopilotConfig());
}

const std::vector<Binding>& Bindings() {
  static const std::vector<Binding> kBindings = MakeBindings();
  return kBindings;
}

const std::vector<TelemetryColumn>& ArcTelemetryColumns() {
  static const std::vector<TelemetryColumn> kColumns = {
      {std::string(kMassEstimateColumn), "1 / c_m_hat of the altitude channel"},
      {"horizontal_limited", "1 when the tilt cap or altitude-first cut the horizontal demand"},
      {std::string(kHorizontalLimitedShareColumn),
       "share of recent steps (first order, 5 s) with it cut"},
  };
  return kColumns;
}

ControllerEntry Entry(ControllerType type, const char* description) {
  ControllerEntry e;
  e.name = ToString(type);
  e.description = description;
  e.design_values = DesignValueSchema();
  e.check = [type](const DesignValues& values) { (void)ConfigFromDesignValues(type, values); };
  e.make = [type](const vehicle::QuadrotorParams& model, const DesignValues& values,
                  double period_s) -> std::unique_ptr<FlightController> {
    return std::make_unique<ArcLmiController>(ConfigFromDesignValues(type, values), model,
                                              period_s);
  };
  return e;
}

}  // namespace

const std::vector<DesignValueSpec>& DesignValueSchema() {
  static const std::vector<DesignValueSpec> kSchema = SchemaOf(Bindings());
  return kSchema;
}

AutopilotConfig ConfigFromDesignValues(ControllerType type, const DesignValues& values) {
  const AutopilotConfig c = ApplyDesignValues(DefaultAutopilotConfig(type), Bindings(), values);
  c.Validate();
  return c;
}

DesignSummary SummarizeDesign(const DesignReport& report) {
  DesignSummary s;
  s.ok = report.ok;
  s.reason = report.reason;
  // The gain of each channel and the radius (2.40) certifies (errata 4, design notes: the flight
  // results are met empirically, not certified by that radius).
  for (const ChannelDesignReport& c : report.channels) {
    if (c.name.empty()) continue;
    if (!c.ok() && s.failed_part.empty()) s.failed_part = c.name;
    nlohmann::json ch;
    ch["uses_lmi"] = c.uses_lmi;
    if (c.uses_lmi) {
      ch["K"] = {c.config.K(0), c.config.K(1)};
      ch["alpha_per_s"] = c.config.alpha;
      ch["epsilon"] = c.config.epsilon;
      ch["lambda_min_P"] = c.config.lambda_min_P;
      ch["certified_radius"] = c.certified_radius;
    }
    if (!c.ok()) ch["reason"] = c.reason;
    s.details[c.name] = ch;
  }
  return s;
}

CertifiedBoundCheck::CertifiedBoundCheck(const DesignReport& design) {
  for (int ch = 0; ch < kChannels; ++ch) {
    const ChannelDesignReport& r = design.channels[ch];
    // Without its robust term (direct-adaptive) the channel certifies no bound.
    channels_[ch].checked = r.uses_lmi && r.ok() && r.config.robust_term;
    if (!channels_[ch].checked) continue;
    const control::ArcChannelConfig& c = r.config;
    constants_[ch].level = c.epsilon / (c.lambda_min_P * c.alpha);
    constants_[ch].two_alpha = 2.0 * c.alpha;
    // expm1(-x) rounds to -1 for x >= 40 (exp(-40) = 4e-18 < half an ulp of 1).
    constants_[ch].settled_s = 40.0 / constants_[ch].two_alpha;
  }
}

void CertifiedBoundCheck::Reset() {
  for (Channel& c : channels_) {
    c.max_error_to_bound = 0.0;
    c.first_outside_s = std::numeric_limits<double>::quiet_NaN();
  }
  max_ratio_sq_.fill(0.0);
  t0_s_ = std::numeric_limits<double>::quiet_NaN();
}

void CertifiedBoundCheck::Observe(double t_s,
                                  const std::array<ChannelTelemetry, kChannelCount>& channels) {
  if (std::isnan(t0_s_)) t0_s_ = t_s;
  const double t = t_s - t0_s_;
  // The first step is the bound's premise z(0) = 0 (the bound is 0 there): an error there shows
  // at the next step, against a bound of sqrt(2 eps dt / lambda_min(P)).
  if (!(t > 0.0)) return;
  for (int ch = 0; ch < kChannels; ++ch) {
    Channel& out = channels_[ch];
    if (!out.checked) continue;
    const Constants& k = constants_[ch];
    const double e_sq = channels[ch].z1 * channels[ch].z1 + channels[ch].z2 * channels[ch].z2;
    if (!std::isfinite(e_sq)) continue;
    // The bound squared: ErrorBound(config, t)^2 (the same expression, no square root).
    const double bound_sq = t >= k.settled_s ? k.level : k.level * -std::expm1(-k.two_alpha * t);
    if (!(e_sq > max_ratio_sq_[ch] * bound_sq)) continue;
    max_ratio_sq_[ch] = e_sq / bound_sq;
    out.max_error_to_bound = std::sqrt(max_ratio_sq_[ch]);
    if (std::isnan(out.first_outside_s) && e_sq > bound_sq) out.first_outside_s = t_s;
  }
}

int CertifiedBoundCheck::ChannelsOutside() const {
  int n = 0;
  for (const Channel& c : channels_) n += c.checked && !std::isnan(c.first_outside_s) ? 1 : 0;
  return n;
}

nlohmann::json CertifiedBoundCheck::Json() const {
  nlohmann::json j;
  j["channels_outside"] = ChannelsOutside();
  for (int ch = 0; ch < kChannels; ++ch) {
    const Channel& c = channels_[ch];
    if (!c.checked) continue;
    j[ChannelName(ch)] = {
        {"inside", std::isnan(c.first_outside_s)},
        {"max_error_to_bound", c.max_error_to_bound},
        {"first_outside_s", std::isnan(c.first_outside_s) ? nlohmann::json(nullptr)
                                                          : nlohmann::json(c.first_outside_s)}};
  }
  return j;
}

ArcLmiController::ArcLmiController(const AutopilotConfig& config,
                                   const vehicle::QuadrotorParams& model, double period_s)
    : FlightController(period_s),
      autopilot_(Autopilot::Build(config, model)),
      design_(SummarizeDesign(autopilot_.design())),
      bound_check_(autopilot_.design()) {
  const bool adapts = SwitchesFor(config.type).adaptation;
  design_.details["told"] = {
      {"mass_kg", model.mass_kg},
      {"mass_bounds_kg",
       {config.altitude.mass_min_ratio * model.mass_kg,
        config.altitude.mass_max_ratio * model.mass_kg}},
      {"mass",
       adapts ? "the nominal mass as the initial estimate of c_m = 1/m, adapted within the bounds"
              : "the nominal mass, frozen (no adaptation); the robust term covers the bounds"}};
}

controllers::Command ArcLmiController::Update(const Measurement& measurement,
                                              const Reference& reference) {
  const arc_lmi::Command& out = autopilot_.Update(measurement, reference, period_s());
  if (out.valid) bound_check_.Observe(measurement.t_s, out.channels);
  controllers::Command c;
  c.thrust_newton = out.thrust_newton;
  c.torque_B_Nm = out.torque_B_Nm;
  c.allocation = out.allocation;
  c.euler_cmd_rad = out.euler_cmd_rad;
  c.valid = out.valid;
  return c;
}

void ArcLmiController::Reset() {
  autopilot_.Reset();
  bound_check_.Reset();
}

bool CertifiedBoundCheck::AnyChecked() const {
  for (const Channel& c : channels_) {
    if (c.checked) return true;
  }
  return false;
}

nlohmann::json ArcLmiController::FlightChecks() const {
  if (!bound_check_.AnyChecked()) return nlohmann::json::object();
  return {{"certified_bound", bound_check_.Json()}};
}

const std::vector<TelemetryColumn>& ArcLmiController::telemetry_columns() const {
  return ArcTelemetryColumns();
}

void ArcLmiController::Telemetry(std::span<double> values) const {
  if (values.size() != ArcTelemetryColumns().size()) {
    throw std::invalid_argument("ArcLmiController::Telemetry: " + std::to_string(values.size()) +
                                " values for " + std::to_string(ArcTelemetryColumns().size()) +
                                " columns");
  }
  const arc_lmi::Command& last = autopilot_.last_output();
  values[0] = last.mass_estimate_kg;
  values[1] = last.horizontal_limited ? 1.0 : 0.0;
  values[2] = last.horizontal_limited_share;
}

std::vector<ControllerEntry> RegistryEntries() {
  return {
      Entry(ControllerType::kArcLmi,
            "ARC-LMI cascade of thesis Section 3.2: adaptive robust channels, LMI gains"),
      Entry(ControllerType::kDirectAdaptive,
            "the ARC-LMI cascade without its robust term (u_r = 0), Section 3.3.1"),
      Entry(ControllerType::kDeterministicRobust,
            "the ARC-LMI cascade with its estimates frozen (deterministic robust), Section 3.3.1"),
  };
}

}  // namespace arclmi::controllers::arc_lmi
