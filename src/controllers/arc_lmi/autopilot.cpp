// The cascaded autopilot: Build() designs the six channels, Update() runs one step.
// Equations, errata and design choices: docs/autopilot.md.

#include "arclmi/controllers/arc_lmi/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "arclmi/control/channel_design.hpp"
#include "arclmi/controllers/arc_lmi/position_wind_law.hpp"
#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::controllers::arc_lmi {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// [-] the share of the rotors' largest collective thrust (every rotor at omega_max) the outer
/// loop plans with: the tilt is limited so that holding the altitude law's vertical force needs
/// at most this thrust, which leaves the rest for the roll/pitch torques.
constexpr double kThrustReserve = 0.9;
/// [-] the horizontal share of the planned thrust kept whatever the altitude law asks (PX4's
/// MPC_THR_XY_MARG default): altitude before position, but never no position control at all.
constexpr double kHorizontalMargin = 0.3;
/// [s] time constant of the share of recent steps whose horizontal demand was limited.
constexpr double kLimitedShareTimeConstantS = 5.0;

/// (-pi, pi]
double WrapPi(double a) {
  if (a > -kPi && a <= kPi) return a;  // the usual case, without a libm call
  a = std::remainder(a, 2.0 * kPi);    // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

control::ParamVector Vec(std::initializer_list<double> v) {
  control::ParamVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x(i++) = e;
  return x;
}

/// Bounds nominal * (1 -+ spread), ordered whatever the sign of nominal.
std::pair<double, double> Spread(double nominal, double spread) {
  const double a = nominal * (1.0 - spread), b = nominal * (1.0 + spread);
  return {std::min(a, b), std::max(a, b)};
}

control::ArcChannelConfig AttitudeBase(const AttitudeChannelConfig& c, const Eigen::Vector4d& coef,
                                       ChannelSwitches sw) {
  control::ArcChannelConfig base;
  base.epsilon = c.epsilon;
  base.theta_min.resize(3);
  base.theta_max.resize(3);
  for (int i = 0; i < 3; ++i) {
    const auto [lo, hi] = Spread(coef(i), c.coefficient_spread);
    base.theta_min(i) = lo;
    base.theta_max(i) = hi;
  }
  base.gamma = control::ParamVector::Constant(3, c.gamma_coefficients);
  base.input_gain_uncertain = true;
  base.theta_u_min = coef(3) * c.input_gain_min_ratio;
  base.theta_u_max = coef(3) * c.input_gain_max_ratio;
  base.gamma_u = c.gamma_input_gain;
  base.robust_term = sw.robust_term;
  base.adaptation = sw.adaptation;
  return base;
}

/// Position channel (3.64)-(3.74) written in the channel law's coordinates z = (N - N_d,
/// Ndot - Ndot_d): the backstepping error z2_bs = Ndot - alpha_N = z2 + k1 z1 is eta of
/// P = [[1 + k1^2, k1], [k1, 1]] (V = (z1^2 + z2_bs^2) / 2 = z^T P z / 2), and (3.70) with the
/// -z1 term (errata 18) is u_s = K z, K = [-(1 + k1 k2), -(k1 + k2)] (without it -k1 k2).
control::ArcChannelConfig PositionConfig(const PositionChannelConfig& c,
                                         const vehicle::QuadrotorParams& model, ChannelSwitches sw,
                                         double* alpha_out) {
  const double m = model.mass_kg, c2 = model.k_s_kg_per_m / m;
  const double k1 = c.k_position_per_s, k2 = c.k_velocity_per_s;
  const double z1_term = c.backstepping_z1_term ? 1.0 : 0.0;
  const Eigen::RowVector2d K(-(z1_term + k1 * k2), -(k1 + k2));
  Eigen::Matrix2d P;
  P << 1.0 + k1 * k1, k1, k1, 1.0;
  // V_dot = -k1 z1^2 - k2 z2_bs^2 + (1 - z1_term) z1 z2_bs <= -2 alpha V.
  Eigen::Matrix2d Q;
  Q << k1, -(1.0 - z1_term) / 2.0, -(1.0 - z1_term) / 2.0, k2;
  const double alpha = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Q).eigenvalues()(0);
  *alpha_out = alpha;
  control::ArcChannelConfig base;
  base.epsilon = c.epsilon;
  if (c.wind_max_mps > 0.0) {
    // theta = [w], the wind along the axis (docs/autopilot.md "Wind in the model"); rho covers
    // the declared estimate error, not the box.
    base.theta_min = Vec({-c.wind_max_mps});
    base.theta_max = Vec({c.wind_max_mps});
    base.gamma = Vec({c.gamma_wind});
    base.robust_cover = Vec({std::min(c.wind_error_cover_mps, 2.0 * c.wind_max_mps)});
    base.input_gain_cover_ratio = c.mass_error_cover;
  } else {
    base.theta_min = Vec({c.c2_min_ratio * c2});
    base.theta_max = Vec({c.c2_max_ratio * c2});
    base.gamma = Vec({c.gamma_c2});
  }
  base.input_gain_uncertain = true;  // c1 = 1/m on g_u = -T (errata 18)
  base.theta_u_min = 1.0 / (c.mass_max_ratio * m);
  base.theta_u_max = 1.0 / (c.mass_min_ratio * m);
  base.gamma_u = c.gamma_c1;
  base.robust_term = sw.robust_term;
  base.adaptation = sw.adaptation;
  return control::WithFeedback(base, K, P, alpha);
}

/// kP: the channel's number of estimates (3 attitude, 1 altitude and position).
template <int kP>
void FillTelemetry(const control::ArcChannelInput& in, const control::ArcChannelOutput& out,
                   const control::ArcChannelState& st, ChannelTelemetry* t) {
  t->z1 = in.z1;
  t->z2 = in.z2;
  t->eta = out.eta;
  t->u_m = out.u_m;
  t->u_s = out.u_s;
  t->u_r = out.u_r;
  t->rho = out.rho;
  t->u = out.u;
  for (int i = 0; i < 3; ++i) t->theta_hat(i) = i < kP ? st.theta_hat(i) : 0.0;
  t->theta_u_hat = st.theta_u_hat;
  t->valid = out.valid;
}

/// One exact (zero-order-hold input) step of x'' = w^2 (u - x) - 2 w x' over dt, with
/// decay = exp(-w dt).
void AdvanceFilter(double u, double w, double dt, double decay, double* x, double* xdot) {
  const double e = *x - u, ed = *xdot;
  const double b = ed + w * e;
  *x = u + (e + b * dt) * decay;
  *xdot = (ed - w * b * dt) * decay;
}

}  // namespace

namespace {

/// The altitude channel's base configuration (3.56)-(3.61), errata 17: c_h = k_u / m and the
/// input gain c_m = 1/m on g_u = cos(theta) cos(phi), each box the model's value times the
/// declared ratios (which hold 1, so the model's values, the initial estimates, lie inside).
control::ArcChannelConfig AltitudeBase(const AltitudeChannelConfig& c,
                                       const vehicle::QuadrotorParams& model, ChannelSwitches sw) {
  const double m = model.mass_kg, c_h = model.k_u_kg_per_m / m;
  control::ArcChannelConfig a;
  a.epsilon = c.epsilon;
  a.theta_min = Vec({c.c_h_min_ratio * c_h});
  a.theta_max = Vec({c.c_h_max_ratio * c_h});
  a.gamma = Vec({c.gamma_c_h});
  a.input_gain_uncertain = true;
  a.theta_u_min = 1.0 / (c.mass_max_ratio * m);
  a.theta_u_max = 1.0 / (c.mass_min_ratio * m);
  a.gamma_u = c.gamma_c_m;
  a.robust_term = sw.robust_term;
  a.adaptation = sw.adaptation;
  return a;
}

/// One LMI channel (roll, pitch, yaw, altitude): K, P synthesised from its polytope on `base`.
ChannelDesignReport DesignLmiChannel(int ch, const AutopilotConfig& config,
                                     const vehicle::QuadrotorParams& model,
                                     const control::ArcChannelConfig& base) {
  const double alpha[4] = {config.roll.alpha_per_s, config.pitch.alpha_per_s,
                           config.yaw.alpha_per_s, config.altitude.alpha_per_s};
  ChannelDesignReport r;
  r.uses_lmi = true;
  lmi::SynthesisOptions opt;
  opt.alpha = alpha[ch];
  opt.verify_tolerance = config.lmi_verify_tolerance;
  control::ArcChannelDesign d =
      control::DesignArcChannel(ChannelPolytope(ch, config, model), opt, base);
  r.synthesis = d.synthesis;
  r.config = d.config;
  if (!d.ok()) {
    r.reason = d.reason.empty()
                   ? std::string(lmi::ToString(d.synthesis.status)) + ": " + d.synthesis.reason
                   : d.reason;
  }
  return r;
}

/// Every channel's design: the four LMI channels and the two backstepping position channels,
/// with the radius (2.40) certifies; the first failure is the report's reason.
DesignReport DesignChannels(const AutopilotConfig& config, const vehicle::QuadrotorParams& model,
                            const ChannelCoefficients& c) {
  const ChannelSwitches sw = SwitchesFor(config.type);
  // Base configurations (bounds, Gamma, switches); K, P come from the synthesis.
  const std::array<control::ArcChannelConfig, 4> base = {
      AttitudeBase(config.roll, c.roll, sw), AttitudeBase(config.pitch, c.pitch, sw),
      AttitudeBase(config.yaw, c.yaw, sw), AltitudeBase(config.altitude, model, sw)};
  DesignReport report;
  report.ok = true;
  for (int ch = 0; ch < kChannelCount; ++ch) {
    ChannelDesignReport& r = report.channels[ch];
    if (ch <= kAltitude) {
      r = DesignLmiChannel(ch, config, model, base[ch]);
    } else {
      double a = 0.0;
      r.config = PositionConfig(ch == kNorth ? config.north : config.east, model, sw, &a);
    }
    r.name = ChannelName(ch);
    if (r.ok()) {
      r.certified_radius = std::sqrt(r.config.epsilon / (r.config.lambda_min_P * r.config.alpha));
    } else if (report.ok) {
      report.ok = false;
      report.reason = r.name + " channel: " + r.reason;
    }
  }
  return report;
}

/// The state before the first step: the estimates at the model's values (Table 3.1, no
/// package: errata 23).
AutopilotState InitialState(const AutopilotConfig& config, const vehicle::QuadrotorParams& model,
                            const ChannelCoefficients& c) {
  const double m = model.mass_kg;
  AutopilotState st;
  st.estimates[kRoll].theta_hat = c.roll.head<3>();
  st.estimates[kRoll].theta_u_hat = c.roll(3);
  st.estimates[kPitch].theta_hat = c.pitch.head<3>();
  st.estimates[kPitch].theta_u_hat = c.pitch(3);
  st.estimates[kYaw].theta_hat = c.yaw.head<3>();
  st.estimates[kYaw].theta_u_hat = c.yaw(3);
  st.estimates[kAltitude].theta_hat = Vec({model.k_u_kg_per_m / m});
  st.estimates[kAltitude].theta_u_hat = 1.0 / m;
  for (int ch : {kNorth, kEast}) {
    // The wind starts unknown (0); without the wind estimate c2 starts at the nominal k_s / m.
    const bool wind = (ch == kNorth ? config.north : config.east).wind_max_mps > 0.0;
    st.estimates[ch].theta_hat = Vec({wind ? 0.0 : model.k_s_kg_per_m / m});
    st.estimates[ch].theta_u_hat = 1.0 / m;
  }
  return st;
}

/// The fallback command before the first valid step: the model's hover trim, valid false.
Command HoverTrim(const vehicle::QuadrotorParams& model,
                  const allocation::AllocationModel& allocation) {
  const double m = model.mass_kg;
  Command h;
  const allocation::Allocation rc =
      allocation::Allocate(m * model.g_mps2, Eigen::Vector3d::Zero(), allocation);
  h.allocation = rc;
  h.omega_cmd_radps = rc.omega_cmd_radps;
  h.thrust_newton = m * model.g_mps2;
  h.mass_estimate_kg = m;
  h.rotor_saturated = rc.rotor_saturated;
  h.any_rotor_saturated = rc.AnySaturated();
  h.valid = false;
  return h;
}

}  // namespace

Autopilot Autopilot::Build(const AutopilotConfig& config,
                           const vehicle::QuadrotorParams& nominal_model) {
  config.Validate();
  nominal_model.Validate();
  Autopilot ap;
  ap.config_ = config;
  ap.model_ = nominal_model;
  ap.coefficients_ = ComputeChannelCoefficients(nominal_model);
  ap.allocation_ = allocation::MakeAllocationModel(nominal_model);
  // Row 1 of M (3.18) applied to omega_max^2 on every rotor.
  ap.max_thrust_newton_ = ap.allocation_.mixing.row(0).sum() * ap.allocation_.omega_max_radps *
                          ap.allocation_.omega_max_radps;
  ap.sin_max_tilt_ = std::sin(config.max_tilt_rad);
  ap.design_ = DesignChannels(config, nominal_model, ap.coefficients_);
  ap.initial_state_ = InitialState(config, nominal_model, ap.coefficients_);
  for (int ch = 0; ch < kChannelCount; ++ch) {
    const Eigen::Index p = ap.initial_state_.estimates[ch].theta_hat.size();
    ap.inputs_[ch].phi_model = control::ParamVector::Zero(p);
    ap.inputs_[ch].phi_adapt = control::ParamVector::Zero(p);
  }
  ap.Reset();
  return ap;
}

void Autopilot::Reset() {
  state_ = initial_state_;
  slots_[0] = slots_[1] = HoverTrim(model_, allocation_);
  valid_slot_ = output_slot_ = 0;
}

/// The measured attitude as the channels use it: Euler angles and rates, body rates, the
/// relative rotor speed, and the trigonometry the laws share.
struct Autopilot::AttitudeKinematics {
  double phi = 0.0, theta = 0.0, psi = 0.0;  ///< [rad]
  double p = 0.0, q = 0.0, r = 0.0;          ///< [rad/s] body rates
  double omega_r = 0.0;                      ///< [rad/s] Omega_r (errata 10)
  double cos_phi = 0.0, cos_theta = 0.0;
  double phi_dot = 0.0, theta_dot = 0.0, psi_dot = 0.0;  ///< [rad/s] Euler rates (B.2)
  double cos_psi = 0.0, sin_psi = 0.0;
};

/// The attitude the inner loop tracks this step and its derivatives (rows phi, theta, psi).
struct Autopilot::AttitudeReference {
  Eigen::Vector3d x;      ///< [rad]
  Eigen::Vector3d xdot;   ///< [rad/s]
  Eigen::Vector3d xddot;  ///< [rad/s^2]
};

namespace {

/// Every input finite, in one test: x * 0 is NaN exactly when x is NaN or infinite, and a sum
/// of (signed) zeros is zero, so the sum is finite exactly when every input is.
bool InputsFinite(const Measurement& meas, const Reference& ref, double dt_s) {
  double zero_if_finite = 0.0 * meas.t_s + 0.0 * ref.psi_d_rad + 0.0 * ref.psi_dot_d_radps +
                          0.0 * ref.psi_ddot_d_radps2 + 0.0 * dt_s;
  for (int i = 0; i < 3; ++i) {
    zero_if_finite += 0.0 * meas.p_N_m(i) + 0.0 * meas.v_N_mps(i) + 0.0 * meas.euler_rad(i) +
                      0.0 * meas.w_B_radps(i) + 0.0 * ref.p_d_N_m(i) + 0.0 * ref.v_d_N_mps(i) +
                      0.0 * ref.a_d_N_mps2(i);
  }
  for (int i = 0; i < 4; ++i) zero_if_finite += 0.0 * meas.omega_radps(i);
  return std::isfinite(zero_if_finite) && dt_s > 0.0;
}

/// The attitude channels' common inputs: errors, the reference's second derivative, the known
/// cross term and the Delta bound; g_u = 1 (the torque enters through c4 = theta_u).
void SetAttitudeInput(double z1, double z2, double xdd_d, double f_known, double delta,
                      control::ArcChannelInput* a) {
  a->z1 = z1;
  a->z2 = z2;
  a->xdd_d = xdd_d;
  a->f_known = f_known;
  a->delta = delta;
  a->g_u = 1.0;
}

/// [rad/s] the command filter's bandwidth per row (phi, theta, psi).
std::array<double, 3> FilterBandwidths(const CommandFilterConfig& fc) {
  return {fc.omega_roll_pitch_radps, fc.omega_roll_pitch_radps, fc.omega_yaw_radps};
}

/// The limits of the horizontal demand (docs/autopilot.md "At the tilt and thrust limits").
/// |(u2, u4)| is the sine of the tilt asked for. It is scaled, its direction kept, to the
/// smallest of: the tilt cap on the total tilt (the thesis's (3.79) saturates phi_d and
/// theta_d apart, which lets the tilt reach 60 deg and turns the force when one of them
/// clips), and altitude before position: the tilt at which the altitude law's vertical force
/// F_v = T cos(phi) cos(theta) needs the planned thrust kThrustReserve T_max, but at least
/// kHorizontalMargin of the demand's sine. Beyond that the vehicle keeps its attitude and
/// altitude and drifts with the wind.
void LimitHorizontalDemand(double u2, double u4, double vertical_force_newton,
                           double max_thrust_newton, double sin_max_tilt, Command* cmd) {
  const double demand = std::sqrt(u2 * u2 + u4 * u4);  // |u| <= a few: no overflow to guard
  const double cos_min =
      std::clamp(vertical_force_newton / (kThrustReserve * max_thrust_newton), 0.0, 1.0);
  const double sin_for_altitude =
      std::max(std::sqrt(1.0 - cos_min * cos_min), std::min(demand, kHorizontalMargin));
  const double sin_max = std::min(sin_max_tilt, sin_for_altitude);
  cmd->horizontal_limit = sin_max;
  cmd->horizontal_limited = demand > sin_max;
  if (cmd->horizontal_limited) {
    const double scale = sin_max / demand;
    u2 *= scale;
    u4 *= scale;
  }
  cmd->horizontal_demand = demand;
  cmd->u2_u4 << u2, u4;
}

}  // namespace

const Command& Autopilot::Update(const Measurement& meas, const Reference& ref, double dt_s) {
  // The step is written into the slot that does not hold the last valid command.
  output_slot_ = 1 - valid_slot_;
  Command& cmd = slots_[output_slot_];
  const Command& last_valid = slots_[valid_slot_];
  if (!design_.ok || !InputsFinite(meas, ref, dt_s)) {
    cmd = last_valid;
    cmd.valid = false;
    return cmd;
  }
  // Every field back to its default in place (default-initialisation: one pass, no temporary).
  cmd.~Command();
  ::new (&cmd) Command;
  const AttitudeKinematics kin = MeasuredKinematics(meas);
  SetAltitudeInput(meas, ref, kin);
  SetPositionInputs(meas, ref);
  EvaluateOuterLoop(&cmd);
  LimitHorizontalDemand(outputs_[kNorth].u, outputs_[kEast].u,
                        cmd.thrust_newton * inputs_[kAltitude].g_u, max_thrust_newton_,
                        sin_max_tilt_, &cmd);
  const AttitudeReference xd = CommandedAttitude(meas, ref, kin, &cmd);
  EvaluateAttitudeChannels(kin, xd, &cmd);
  if (!MixAndReport(&cmd)) {
    const std::array<ChannelTelemetry, kChannelCount> channels = cmd.channels;
    cmd = last_valid;
    cmd.valid = false;
    cmd.channels = channels;
    return cmd;
  }
  HoldUndeliveredEstimates(&cmd);
  TrackLimitedShare(dt_s, &cmd);
  Advance(cmd, dt_s);
  cmd.valid = true;
  valid_slot_ = output_slot_;
  state_.has_command = true;
  return cmd;
}

Autopilot::AttitudeKinematics Autopilot::MeasuredKinematics(const Measurement& meas) {
  AttitudeKinematics k;
  k.phi = meas.euler_rad(0);
  k.theta = meas.euler_rad(1);
  k.psi = meas.euler_rad(2);
  k.p = meas.w_B_radps(0);
  k.q = meas.w_B_radps(1);
  k.r = meas.w_B_radps(2);
  k.omega_r = vehicle::RelativeRotorSpeed(meas.omega_radps);  // errata 10
  // Euler rates (B.2): z2 of the attitude channels is the Euler-rate error, so z1_dot = z2 exactly
  // and the p_dot vs phi_ddot residual sits in Delta (errata 16).
  // One sincos per angle; tan(theta) = sin / cos (within an ulp of std::tan).
  const double sf = std::sin(k.phi), cf = std::cos(k.phi);
  const double st = std::sin(k.theta), ct = std::cos(k.theta);
  const double tt = st / ct;
  k.cos_phi = cf;
  k.cos_theta = ct;
  k.phi_dot = k.p + (k.q * sf + k.r * cf) * tt;
  k.theta_dot = k.q * cf - k.r * sf;
  k.psi_dot = (k.q * sf + k.r * cf) / ct;
  // The heading's sine and cosine for the angle inversion, taken here from the measurement so
  // they are ready when the position channels' outputs arrive.
  k.cos_psi = std::cos(k.psi);
  k.sin_psi = std::sin(k.psi);
  return k;
}

// Altitude (3.56)-(3.61), errata 17: z2_dot = -g + c_h (-hdot|hdot|) + c_m g_u T + Delta_h.
void Autopilot::SetAltitudeInput(const Measurement& meas, const Reference& ref,
                                 const AttitudeKinematics& kin) {
  const double h = -meas.p_N_m.z(), hdot = -meas.v_N_mps.z();
  control::ArcChannelInput& a = inputs_[kAltitude];
  a.z1 = h - (-ref.p_d_N_m.z());
  a.z2 = hdot - (-ref.v_d_N_mps.z());
  a.xdd_d = -ref.a_d_N_mps2.z();
  a.f_known = -model_.g_mps2;  // the coefficient 1 on -g is known (errata 17)
  a.phi_model(0) = -hdot * std::abs(hdot);
  a.phi_adapt(0) = a.phi_model(0);
  a.delta = config_.altitude.delta_mps2;
  a.g_u = std::max(kin.cos_phi * kin.cos_theta, config_.min_thrust_direction);
}

// Position (3.62)-(3.74), errata 18: z2_dot = c1 (-T u2) + c2 (-Ndot|Ndot|) + Delta_N. Only the
// end of the law needs g_u = -T (EvaluateOuterLoop). With the wind estimate the drag is on the
// air-relative velocity (PositionWindLaw; docs/autopilot.md "Wind in the model").
void Autopilot::SetPositionInputs(const Measurement& meas, const Reference& ref) {
  for (int ch : {kNorth, kEast}) {
    const int k = ch == kNorth ? 0 : 1;
    const PositionChannelConfig& pc = ch == kNorth ? config_.north : config_.east;
    const control::ArcChannelConfig& cfg = design_.channels[ch].config;
    control::ArcChannelState& est = state_.estimates[ch];
    const double v = meas.v_N_mps(k);
    control::ArcChannelInput& a = inputs_[ch];
    a.z1 = meas.p_N_m(k) - ref.p_d_N_m(k);
    a.z2 = v - ref.v_d_N_mps(k);
    a.xdd_d = ref.a_d_N_mps2(k);
    if (pc.wind_max_mps > 0.0) {
      if (pc.mass_error_cover > 0.0) {  // 1/m shared with the altitude channel (errata 18)
        est.theta_u_hat =
            std::clamp(state_.estimates[kAltitude].theta_u_hat, cfg.theta_u_min, cfg.theta_u_max);
      }
      const PositionWindLawTerms wind = PositionWindLaw({
          .v_mps = v,
          .v_d_mps = ref.v_d_N_mps(k),
          .w_hat_mps = est.theta_hat(0),
          .c2_hat_per_m = model_.k_s_kg_per_m * est.theta_u_hat,
          .delta_mps2 = pc.delta_mps2,
          .drag_coefficient_cover = pc.drag_coefficient_cover,
          .wind_error_cover_mps = cfg.robust_cover(0),
          .wind_sensitivity_floor_mps = pc.wind_sensitivity_floor_mps,
      });
      a.f_known = wind.f_known_mps2;
      a.phi_model(0) = 0.0;  // the model's drag sits in f_known
      a.phi_adapt(0) = wind.phi_w_per_s;
      a.delta = wind.delta_mps2;
    } else {
      a.f_known = 0.0;
      a.phi_model(0) = -v * std::abs(v);
      a.phi_adapt(0) = a.phi_model(0);
      a.delta = pc.delta_mps2;
    }
  }
}

// Altitude, N and E side by side: three independent tanh at once instead of two in a row; the
// position laws then end with g_u = -T of this step's thrust.
void Autopilot::EvaluateOuterLoop(Command* cmd) {
  const auto& cfg = design_.channels;
  auto& est = state_.estimates;
  auto& in = inputs_;
  auto& out = outputs_;
  for (int ch : {kAltitude, kNorth, kEast}) {
    control::ArcChannelFixedBegin<1>(cfg[ch].config, est[ch], in[ch], &out[ch]);
  }
  for (int ch : {kAltitude, kNorth, kEast}) control::ArcChannelRobustTerm(cfg[ch].config, &out[ch]);
  control::ArcChannelFixedEnd<1>(cfg[kAltitude].config, est[kAltitude], in[kAltitude],
                                 &out[kAltitude]);
  const double thrust = out[kAltitude].u;
  cmd->thrust_newton = thrust;
  const double thrust_for_position =
      std::max(thrust, config_.min_thrust_direction * model_.mass_kg * model_.g_mps2);
  for (int ch : {kNorth, kEast}) {
    in[ch].g_u = -thrust_for_position;
    control::ArcChannelFixedEnd<1>(cfg[ch].config, est[ch], in[ch], &out[ch]);
    // 1/m is the altitude channel's estimate: the position channels do not adapt their own.
    const PositionChannelConfig& pc = ch == kNorth ? config_.north : config_.east;
    if (pc.wind_max_mps > 0.0 && pc.mass_error_cover > 0.0) out[ch].theta_u_hat_dot = 0.0;
  }
}

// Angle commands (3.76), (3.77), corrected (3.78) (errata 19), with the measured heading; then
// the command filter (design notes) or the thesis's constant references.
Autopilot::AttitudeReference Autopilot::CommandedAttitude(const Measurement& meas,
                                                          const Reference& ref,
                                                          const AttitudeKinematics& kin,
                                                          Command* cmd) {
  const AngleCommand angles = InvertAngleCommandsWithHeading(
      cmd->u2_u4(0), cmd->u2_u4(1), kin.cos_psi, kin.sin_psi, config_.max_tilt_rad);
  cmd->tilt_saturated = angles.saturated || cmd->horizontal_limited;
  cmd->euler_raw_cmd_rad << angles.phi_d_rad, angles.theta_d_rad, ref.psi_d_rad;

  AttitudeReference xd;
  const auto& fc = config_.command_filter;
  if (fc.enabled) {
    if (!state_.filter_initialized) {
      // Start at the measured attitude and Euler rates: z(0) = 0 in the attitude channels (the
      // trajectory initialisation the bound (2.40) assumes), even when the outer loop asks for
      // a tilt at once (x_ddot_d(0) = D a^2 of (3.84)).
      state_.filter.col(0) = meas.euler_rad;
      state_.filter.col(1) << kin.phi_dot, kin.theta_dot, kin.psi_dot;
      state_.filter_initialized = true;
    }
    const std::array<double, 3> w_f = FilterBandwidths(fc);
    for (int i = 0; i < 3; ++i) {
      const double x = state_.filter(i, 0), xdot = state_.filter(i, 1);
      // Heading: the filter tracks the wrapped difference, so it turns the short way.
      const double err =
          i == 2 ? WrapPi(cmd->euler_raw_cmd_rad(i) - x) : cmd->euler_raw_cmd_rad(i) - x;
      xd.x(i) = x;
      xd.xdot(i) = xdot;
      xd.xddot(i) = w_f[i] * w_f[i] * err - 2.0 * w_f[i] * xdot;
    }
  } else {
    xd.x = cmd->euler_raw_cmd_rad;
    xd.xdot << 0.0, 0.0, ref.psi_dot_d_radps;  // phi_dot_d = theta_dot_d = 0 (thesis)
    xd.xddot << 0.0, 0.0, ref.psi_ddot_d_radps2;
  }
  cmd->euler_cmd_rad = xd.x;
  cmd->euler_rate_cmd_radps = xd.xdot;
  cmd->euler_accel_cmd_radps2 = xd.xddot;
  return xd;
}

void Autopilot::EvaluateAttitudeChannels(const AttitudeKinematics& kin, const AttitudeReference& xd,
                                         Command* cmd) {
  const auto& cfg = design_.channels;
  auto& est = state_.estimates;
  auto& in = inputs_;
  auto& out = outputs_;
  const double p = kin.p, q = kin.q, r = kin.r, omega_r = kin.omega_r;
  // Roll (3.38)-(3.53), errata 15: c1 polytopic (not adapted), the known Ixz tau_psi / gamma
  // compensated with the previous yaw torque (one step old; the yaw term is tiny).
  SetAttitudeInput(kin.phi - xd.x(0), kin.phi_dot - xd.xdot(0), xd.xddot(0),
                   coefficients_.cross_per_kgm2 * state_.tau_psi_prev_nm, config_.roll.delta_radps2,
                   &in[kRoll]);
  in[kRoll].phi_model << p * q, q * r, omega_r * q;
  in[kRoll].phi_adapt << 0.0, q * r, omega_r * q;
  // Pitch (3.54): no polytope, all three coefficients adapted (errata 16).
  SetAttitudeInput(kin.theta - xd.x(1), kin.theta_dot - xd.xdot(1), xd.xddot(1), 0.0,
                   config_.pitch.delta_radps2, &in[kPitch]);
  in[kPitch].phi_model << p * r, r * r - p * p, -omega_r * p;
  in[kPitch].phi_adapt = in[kPitch].phi_model;
  // Roll and pitch are independent: their robust terms side by side, as N and E.
  control::ArcChannelFixedBegin<3>(cfg[kRoll].config, est[kRoll], in[kRoll], &out[kRoll]);
  control::ArcChannelFixedBegin<3>(cfg[kPitch].config, est[kPitch], in[kPitch], &out[kPitch]);
  control::ArcChannelRobustTerm(cfg[kRoll].config, &out[kRoll]);
  control::ArcChannelRobustTerm(cfg[kPitch].config, &out[kPitch]);
  control::ArcChannelFixedEnd<3>(cfg[kRoll].config, est[kRoll], in[kRoll], &out[kRoll]);
  control::ArcChannelFixedEnd<3>(cfg[kPitch].config, est[kPitch], in[kPitch], &out[kPitch]);
  // Yaw (3.55), errata 11, 16: c2r polytopic; Ixz tau_phi / gamma compensated (this step's).
  SetAttitudeInput(WrapPi(kin.psi - xd.x(2)), kin.psi_dot - xd.xdot(2), xd.xddot(2),
                   coefficients_.cross_per_kgm2 * out[kRoll].u, config_.yaw.delta_radps2,
                   &in[kYaw]);
  in[kYaw].phi_model << p * q, q * r, omega_r * q;
  in[kYaw].phi_adapt << p * q, 0.0, omega_r * q;
  control::EvaluateArcChannelFixed<3>(cfg[kYaw].config, est[kYaw], in[kYaw], &out[kYaw]);
  cmd->torque_B_Nm << out[kRoll].u, out[kPitch].u, out[kYaw].u;
}

// Motor mixing (3.19), yaw de-prioritised at the rotor limits, then clamped (errata 14); the
// channels' telemetry. False when a rotor command or a channel is not finite.
bool Autopilot::MixAndReport(Command* cmd) const {
  const allocation::Allocation rc =
      allocation::Allocate(cmd->thrust_newton, cmd->torque_B_Nm, allocation_);
  cmd->allocation = rc;
  cmd->yaw_torque_fraction = rc.axis_fraction(allocation::kYaw);
  cmd->omega_cmd_radps = rc.omega_cmd_radps;
  cmd->rotor_saturated = rc.rotor_saturated;
  cmd->any_rotor_saturated = rc.AnySaturated();
  cmd->mass_estimate_kg = 1.0 / state_.estimates[kAltitude].theta_u_hat;

  bool all_valid = cmd->omega_cmd_radps.allFinite();
  for (int ch = 0; ch < kChannelCount; ++ch) {
    if (ch <= kYaw) {
      FillTelemetry<3>(inputs_[ch], outputs_[ch], state_.estimates[ch], &cmd->channels[ch]);
    } else {
      FillTelemetry<1>(inputs_[ch], outputs_[ch], state_.estimates[ch], &cmd->channels[ch]);
    }
    all_valid = all_valid && outputs_[ch].valid;
  }
  return all_valid;
}

// No adaptation on what was not delivered. The rates were taken with the commanded input; a
// channel whose input the allocation did not realise in full (its axis share below 1:
// allocation::Allocation::axis_fraction), or whose demand the horizontal limits cut, keeps its
// estimates this step: its error then grew from the missing input, not from a wrong estimate
// (adapting on it drove the mass estimate to its bound in a gust and the yaw gain to its bound
// at the rotor limits). So every estimate adapts on an input that was realised, i.e. on the
// realised input. The horizontal force is the thrust times its direction, so a cut in the
// collective holds N and E too. The robust terms have no state to wind up.
void Autopilot::HoldUndeliveredEstimates(Command* cmd) {
  const Eigen::Vector4d& f = cmd->allocation.axis_fraction;
  const bool thrust_cut = f(allocation::kThrust) != 1.0;
  const bool horizontal_cut = thrust_cut || cmd->tilt_saturated;
  const bool hold[kChannelCount] = {f(allocation::kRoll) != 1.0,
                                    f(allocation::kPitch) != 1.0,
                                    f(allocation::kYaw) != 1.0,
                                    thrust_cut,
                                    horizontal_cut,
                                    horizontal_cut};
  for (int ch = 0; ch < kChannelCount; ++ch) {
    cmd->estimates_held[ch] = hold[ch];
    if (!hold[ch]) continue;
    outputs_[ch].theta_hat_dot.setZero();
    outputs_[ch].theta_u_hat_dot = 0.0;
  }
}

// The share of recent steps with the horizontal demand cut (first order, time constant
// kLimitedShareTimeConstantS): near 1 when a wind beyond the tilt authority holds the vehicle
// at its limits.
void Autopilot::TrackLimitedShare(double dt_s, Command* cmd) {
  if (dt_s != state_.limited_share_dt_s) {  // constant in a mission: one exp per change
    state_.limited_share_dt_s = dt_s;
    state_.limited_share_gain = 1.0 - std::exp(-dt_s / kLimitedShareTimeConstantS);
  }
  state_.horizontal_limited_share +=
      state_.limited_share_gain *
      ((cmd->horizontal_limited ? 1.0 : 0.0) - state_.horizontal_limited_share);
  cmd->horizontal_limited_share = state_.horizontal_limited_share;
}

// Advance over dt_s: estimates (projection + clamp), command filter, cross-term memory.
void Autopilot::Advance(const Command& cmd, double dt_s) {
  for (int ch = 0; ch < kChannelCount; ++ch) {
    const control::ArcChannelConfig& cfg = design_.channels[ch].config;
    if (ch <= kYaw) {
      control::AdvanceEstimatesFixed<3>(cfg, outputs_[ch], dt_s, &state_.estimates[ch]);
    } else {
      control::AdvanceEstimatesFixed<1>(cfg, outputs_[ch], dt_s, &state_.estimates[ch]);
    }
  }
  const auto& fc = config_.command_filter;
  if (fc.enabled) {
    const std::array<double, 3> w_f = FilterBandwidths(fc);
    if (dt_s != state_.filter_dt_s) {  // the step is constant in a mission: one exp per change
      state_.filter_dt_s = dt_s;
      state_.filter_decay_roll_pitch = std::exp(-w_f[0] * dt_s);
      state_.filter_decay_yaw = std::exp(-w_f[2] * dt_s);
    }
    for (int i = 0; i < 3; ++i) {
      double target = cmd.euler_raw_cmd_rad(i);
      if (i == 2) target = state_.filter(i, 0) + WrapPi(target - state_.filter(i, 0));
      AdvanceFilter(target, w_f[i], dt_s,
                    i == 2 ? state_.filter_decay_yaw : state_.filter_decay_roll_pitch,
                    &state_.filter(i, 0), &state_.filter(i, 1));
    }
  }
  state_.tau_psi_prev_nm = cmd.yaw_torque_fraction * outputs_[kYaw].u;  // the realised yaw torque
}

}  // namespace arclmi::controllers::arc_lmi
