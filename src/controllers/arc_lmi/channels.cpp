// Pure pieces of the autopilot: configuration checks, channel coefficients (errata 16), the
// channel polytopes (errata 15, 16) and the angle-command inversion (errata 19).

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"

namespace arclmi::controllers::arc_lmi {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void Fail(const std::string& field, double value, const std::string& allowed,
                       const std::string& unit) {
  std::ostringstream s;
  s << "AutopilotConfig." << field << " = " << value << ": allowed " << allowed << " [" << unit
    << "]";
  throw std::invalid_argument(s.str());
}

/// lo < value <= hi (open below) when open_low, else lo <= value <= hi.
void CheckRange(const std::string& field, double value, double lo, double hi, bool open_low,
                const std::string& unit) {
  const bool ok = std::isfinite(value) && (open_low ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    std::ostringstream r;
    r << lo << (open_low ? " < value <= " : " <= value <= ") << hi;
    Fail(field, value, r.str(), unit);
  }
}

// The closed form of rho (errata 9) needs (max - min) / min below the channel law's cap (0.9):
// r = (theta_u_max - theta_u_min) / theta_u_hat must stay < 1 for every estimate in the box.
constexpr double kMaxInputGainSpread = 0.9;

void CheckAttitude(const std::string& name, const AttitudeChannelConfig& c) {
  CheckRange(name + ".alpha_per_s", c.alpha_per_s, 0.0, 200.0, true, "1/s");
  CheckRange(name + ".epsilon", c.epsilon, 0.0, 1e3, true, "rad^2/s^3");
  CheckRange(name + ".delta_radps2", c.delta_radps2, 0.0, 1e4, false, "rad/s^2");
  CheckRange(name + ".coefficient_spread", c.coefficient_spread, 0.0, 0.99, false, "-");
  CheckRange(name + ".input_gain_min_ratio", c.input_gain_min_ratio, 0.0, 1.0, true, "-");
  CheckRange(name + ".input_gain_max_ratio", c.input_gain_max_ratio, 1.0, 10.0, false, "-");
  const double spread = (c.input_gain_max_ratio - c.input_gain_min_ratio) / c.input_gain_min_ratio;
  if (!(spread < kMaxInputGainSpread)) {
    std::ostringstream r;
    r << "(input_gain_max_ratio - input_gain_min_ratio) / input_gain_min_ratio < "
      << kMaxInputGainSpread << " (closed form of rho, errata 9; here " << spread << ")";
    Fail(name + ".input_gain_max_ratio", c.input_gain_max_ratio, r.str(), "-");
  }
  CheckRange(name + ".gamma_coefficients", c.gamma_coefficients, 0.0, 1e9, true, "-");
  CheckRange(name + ".gamma_input_gain", c.gamma_input_gain, 0.0, 1e9, false, "-");
}

// The bounds are ratios of the model's value: the model's own lies inside (1 in [min, max]).
void CheckRatioRange(const std::string& min_name, double min_ratio, const std::string& max_name,
                     double max_ratio) {
  CheckRange(min_name, min_ratio, 0.0, 1.0, false, "-");
  CheckRange(max_name, max_ratio, 1.0, 1e3, false, "-");
}

// Any box around the model: one wider than errata 9's closed form of rho holds for
// (max / min - 1 >= 0.9) takes the channel law's general form (control/arc_channel.hpp).
void CheckMassRange(const std::string& name, double mass_min_ratio, double mass_max_ratio) {
  CheckRange(name + ".mass_min_ratio", mass_min_ratio, 0.0, 1.0, true, "-");
  CheckRange(name + ".mass_max_ratio", mass_max_ratio, 1.0, 1e3, false, "-");
}

void CheckPosition(const std::string& name, const PositionChannelConfig& c) {
  CheckRange(name + ".k_position_per_s", c.k_position_per_s, 0.0, 100.0, true, "1/s");
  CheckRange(name + ".k_velocity_per_s", c.k_velocity_per_s, 0.0, 100.0, true, "1/s");
  if (!c.backstepping_z1_term && !(c.k_position_per_s * c.k_velocity_per_s > 0.25)) {
    Fail(name + ".k_velocity_per_s", c.k_velocity_per_s,
         "> 0.25 / k_position_per_s without the -z1 term (V = (z1^2 + z2^2)/2 must decay)", "1/s");
  }
  CheckRange(name + ".epsilon", c.epsilon, 0.0, 1e3, true, "m^2/s^3");
  CheckRange(name + ".delta_mps2", c.delta_mps2, 0.0, 1e3, false, "m/s^2");
  CheckMassRange(name, c.mass_min_ratio, c.mass_max_ratio);
  CheckRange(name + ".gamma_c1", c.gamma_c1, 0.0, 1e9, false, "-");
  CheckRatioRange(name + ".c2_min_ratio", c.c2_min_ratio, name + ".c2_max_ratio", c.c2_max_ratio);
  CheckRange(name + ".gamma_c2", c.gamma_c2, 0.0, 1e9, true, "-");
  CheckRange(name + ".wind_max_mps", c.wind_max_mps, 0.0, 100.0, false, "m/s");
  CheckRange(name + ".gamma_wind", c.gamma_wind, 0.0, 1e9, true, "-");
  CheckRange(name + ".wind_error_cover_mps", c.wind_error_cover_mps, 0.0, 100.0, false, "m/s");
  CheckRange(name + ".wind_sensitivity_floor_mps", c.wind_sensitivity_floor_mps, 0.0, 100.0, true,
             "m/s");
  CheckRange(name + ".drag_coefficient_cover", c.drag_coefficient_cover, 0.0, 1.0, false, "-");
  CheckRange(name + ".mass_error_cover", c.mass_error_cover, 0.0, 0.9, false, "-");
}

}  // namespace

const char* ToString(ControllerType type) {
  switch (type) {
    case ControllerType::kArcLmi:
      return "arc-lmi";
    case ControllerType::kDirectAdaptive:
      return "direct-adaptive";
    case ControllerType::kDeterministicRobust:
      return "drc";
  }
  return "unknown";
}

ControllerType ParseControllerType(std::string_view name) {
  for (auto t : {ControllerType::kArcLmi, ControllerType::kDirectAdaptive,
                 ControllerType::kDeterministicRobust}) {
    if (name == ToString(t)) return t;
  }
  throw std::invalid_argument("controller type \"" + std::string(name) +
                              "\": allowed \"arc-lmi\", \"direct-adaptive\", \"drc\"");
}

ChannelSwitches SwitchesFor(ControllerType type) {
  switch (type) {
    case ControllerType::kArcLmi:
      return {true, true};
    case ControllerType::kDirectAdaptive:
      return {false, true};  // u_r = 0
    case ControllerType::kDeterministicRobust:
      return {true, false};  // estimates frozen
  }
  return {true, true};
}

const char* ChannelName(int channel) {
  switch (channel) {
    case kRoll:
      return "roll";
    case kPitch:
      return "pitch";
    case kYaw:
      return "yaw";
    case kAltitude:
      return "altitude";
    case kNorth:
      return "north";
    case kEast:
      return "east";
    default:
      return "unknown";
  }
}

void AutopilotConfig::Validate() const {
  const int t = static_cast<int>(type);
  if (t < 0 || t > 2) Fail("type", t, "arc-lmi, direct-adaptive or drc", "-");
  CheckAttitude("roll", roll);
  CheckAttitude("pitch", pitch);
  CheckAttitude("yaw", yaw);
  CheckRange("altitude.alpha_per_s", altitude.alpha_per_s, 0.0, 200.0, true, "1/s");
  CheckRange("altitude.epsilon", altitude.epsilon, 0.0, 1e3, true, "m^2/s^3");
  CheckRange("altitude.delta_mps2", altitude.delta_mps2, 0.0, 1e3, false, "m/s^2");
  CheckMassRange("altitude", altitude.mass_min_ratio, altitude.mass_max_ratio);
  CheckRange("altitude.gamma_c_m", altitude.gamma_c_m, 0.0, 1e9, false, "-");
  CheckRatioRange("altitude.c_h_min_ratio", altitude.c_h_min_ratio, "altitude.c_h_max_ratio",
                  altitude.c_h_max_ratio);
  CheckRange("altitude.gamma_c_h", altitude.gamma_c_h, 0.0, 1e9, true, "-");
  CheckPosition("north", north);
  CheckPosition("east", east);
  if (command_filter.enabled) {
    CheckRange("command_filter.omega_roll_pitch_radps", command_filter.omega_roll_pitch_radps, 0.0,
               1e4, true, "rad/s");
    CheckRange("command_filter.omega_yaw_radps", command_filter.omega_yaw_radps, 0.0, 1e4, true,
               "rad/s");
  }
  CheckRange("q_max_radps", q_max_radps, 0.0, 100.0, true, "rad/s");
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < kPi / 2.0)) {
    Fail("max_tilt_rad", max_tilt_rad, "0 < value < pi/2", "rad");
  }
  CheckRange("min_thrust_direction", min_thrust_direction, 0.0, 1.0, true, "-");
  CheckRange("lmi_verify_tolerance", lmi_verify_tolerance, 0.0, 1e-2, true, "-");
}

AutopilotConfig DefaultAutopilotConfig(ControllerType type) {
  AutopilotConfig c;
  c.type = type;
  return c;
}

ChannelCoefficients ComputeChannelCoefficients(const vehicle::QuadrotorParams& m) {
  const double ixx = m.ixx_kgm2, iyy = m.iyy_kgm2, izz = m.izz_kgm2, ixz = m.ixz_kgm2;
  const double ir = m.i_r_kgm2;
  const double gamma = ixx * izz - ixz * ixz;  // (3.9)
  ChannelCoefficients c;
  // (3.38): row 1 of I^-1 = [Izz, 0, Ixz] / gamma applied to -w x I w (errata 11) + gyro + tau.
  c.roll << ixz * (ixx - iyy + izz) / gamma, (iyy * izz - izz * izz - ixz * ixz) / gamma,
      izz * ir / gamma, izz / gamma;
  // (3.54)
  c.pitch << (izz - ixx) / iyy, ixz / iyy, ir / iyy, 1.0 / iyy;
  // (3.55) with c1r = (Ixx^2 - Ixx Iyy + Ixz^2) / gamma (errata 11, as Appendix B).
  c.yaw << (ixx * ixx - ixx * iyy + ixz * ixz) / gamma, ixz * (-ixx + iyy - izz) / gamma,
      ixz * ir / gamma, ixx / gamma;
  c.cross_per_kgm2 = ixz / gamma;
  return c;
}

Eigen::Vector2d ThrustDirectionFromAngles(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  return {cp * st * cf + sp * sf, sp * st * cf - cp * sf};
}

AngleCommand InvertAngleCommands(double u2, double u4, double psi, double max_tilt_rad) {
  return InvertAngleCommandsWithHeading(u2, u4, std::cos(psi), std::sin(psi), max_tilt_rad);
}

AngleCommand InvertAngleCommandsWithHeading(double u2, double u4, double cos_psi, double sin_psi,
                                            double max_tilt_rad) {
  AngleCommand out;
  // cos and sin of a non-finite heading are NaN: the same test as on psi itself.
  if (!std::isfinite(u2) || !std::isfinite(u4) || !std::isfinite(cos_psi) ||
      !std::isfinite(sin_psi)) {
    out.saturated = true;  // level command; the caller flags the step
    return out;
  }
  const double cp = cos_psi, sp = sin_psi;
  // (3.77): sin(phi) = s psi u2 - c psi u4.
  const double s_phi = sp * u2 - cp * u4;
  const double s_phi_c = std::clamp(s_phi, -1.0, 1.0);
  double phi = std::asin(s_phi_c);
  bool sat = s_phi_c != s_phi;
  // cos(phi_d) >= 0 on |phi_d| <= pi/2: from its sine, without a cos call, unless clipped.
  double cos_phi = std::sqrt((1.0 - s_phi_c) * (1.0 + s_phi_c));
  if (std::abs(phi) > max_tilt_rad) {
    phi = std::copysign(max_tilt_rad, phi);
    cos_phi = std::cos(phi);
    sat = true;
  }
  // (3.78) corrected (errata 19): sin(theta) cos(phi_d) = c psi u2 + s psi u4, phi_d saturated.
  const double s_theta = (cp * u2 + sp * u4) / cos_phi;
  const double s_theta_c = std::clamp(s_theta, -1.0, 1.0);
  double theta = std::asin(s_theta_c);
  sat = sat || s_theta_c != s_theta;
  if (std::abs(theta) > max_tilt_rad) {
    theta = std::copysign(max_tilt_rad, theta);
    sat = true;
  }
  out.phi_d_rad = phi;
  out.theta_d_rad = theta;
  out.saturated = sat;
  return out;
}

lmi::PolytopicSystem ChannelPolytope(int channel, const AutopilotConfig& config,
                                     const vehicle::QuadrotorParams& model) {
  lmi::PolytopicSystem sys;
  sys.A0 = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  sys.B0 = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  const ChannelCoefficients c = ComputeChannelCoefficients(model);
  auto add_rate_direction = [&](double coefficient, double spread) {
    // psi1 = c_tilde q multiplies z2 (~ the body rate): dA1 = [[0, 0], [0, 1]] (errata 15, 16).
    // The polytopic coefficient is not adapted: c_hat stays at the nominal value, and c lies in
    // nominal (1 -+ spread), so |c_tilde| <= spread |c_nominal| and |psi1| <= that times q_max.
    const double bound = spread * std::abs(coefficient) * config.q_max_radps;
    lmi::UncertainDirection d;
    d.dA = (Eigen::MatrixXd(2, 2) << 0.0, 0.0, 0.0, 1.0).finished();
    d.dB = Eigen::MatrixXd::Zero(2, 1);
    d.min = -bound;
    d.max = bound;
    sys.uncertain.push_back(d);
  };
  switch (channel) {
    case kRoll:
      add_rate_direction(c.roll(0), config.roll.coefficient_spread);
      break;
    case kYaw:
      add_rate_direction(c.yaw(1), config.yaw.coefficient_spread);
      break;
    case kPitch:     // no term of (3.54) is q times a bounded function (errata 16)
    case kAltitude:  // (3.61)
      break;
    default:
      throw std::invalid_argument("ChannelPolytope: channel " + std::to_string(channel) + " (" +
                                  ChannelName(channel) +
                                  "): allowed roll, pitch, yaw, altitude (the position channels "
                                  "are backstepping designs without an LMI)");
  }
  return sys;
}

}  // namespace arclmi::controllers::arc_lmi
