// The cascaded autopilot: Build() designs the six channels, Update() runs one step.
// Equations, errata and design choices: docs/autopilot.md.

#include "arclmi/controllers/arc_lmi/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "arclmi/control/channel_design.hpp"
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
control::ArcChannelConfig PositionConfig(const PositionChannelConfig& c, ChannelSwitches sw,
                                         double* alpha_out) {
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
    base.theta_min = Vec({c.c2_min_per_m});
    base.theta_max = Vec({c.c2_max_per_m});
    base.gamma = Vec({c.gamma_c2});
  }
  base.input_gain_uncertain = true;  // c1 = 1/m on g_u = -T (errata 18)
  base.theta_u_min = 1.0 / c.mass_max_kg;
  base.theta_u_max = 1.0 / c.mass_min_kg;
  base.gamma_u = c.gamma_c1;
  base.robust_term = sw.robust_term;
  base.adaptation = sw.adaptation;
  return control::WithFeedback(base, K, P, alpha);
}

void RequireInside(const std::string& what, double value, double lo, double hi,
                   const std::string& unit) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument("Autopilot::Build: nominal " + what + " = " +
                                std::to_string(value) + " lies outside its bounds [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "] [" + unit +
                                "]: the initial estimate must be inside the projection box");
  }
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

Autopilot Autopilot::Build(const AutopilotConfig& config,
                           const vehicle::QuadrotorParams& nominal_model) {
  config.Validate();
  nominal_model.Validate();
  const double m = nominal_model.mass_kg;
  RequireInside("mass (altitude.mass_min_kg .. mass_max_kg)", m, config.altitude.mass_min_kg,
                config.altitude.mass_max_kg, "kg");
  RequireInside("mass (north.mass_min_kg .. mass_max_kg)", m, config.north.mass_min_kg,
                config.north.mass_max_kg, "kg");
  RequireInside("mass (east.mass_min_kg .. mass_max_kg)", m, config.east.mass_min_kg,
                config.east.mass_max_kg, "kg");
  RequireInside("c_h = k_u / m", nominal_model.k_u_kg_per_m / m, config.altitude.c_h_min_per_m,
                config.altitude.c_h_max_per_m, "1/m");
  if (!(config.north.wind_max_mps > 0.0)) {
    RequireInside("c2 = k_s / m (north)", nominal_model.k_s_kg_per_m / m,
                  config.north.c2_min_per_m, config.north.c2_max_per_m, "1/m");
  }
  if (!(config.east.wind_max_mps > 0.0)) {
    RequireInside("c2 = k_s / m (east)", nominal_model.k_s_kg_per_m / m, config.east.c2_min_per_m,
                  config.east.c2_max_per_m, "1/m");
  }

  Autopilot ap;
  ap.config_ = config;
  ap.model_ = nominal_model;
  ap.coefficients_ = ComputeChannelCoefficients(nominal_model);
  ap.allocation_ = allocation::MakeAllocationModel(nominal_model);
  // Row 1 of M (3.18) applied to omega_max^2 on every rotor.
  ap.max_thrust_newton_ = ap.allocation_.mixing.row(0).sum() * ap.allocation_.omega_max_radps *
                          ap.allocation_.omega_max_radps;
  const ChannelCoefficients& c = ap.coefficients_;
  const ChannelSwitches sw = SwitchesFor(config.type);

  // Base configurations (bounds, Gamma, switches); K, P come from the synthesis below.
  std::array<control::ArcChannelConfig, kChannelCount> base;
  base[kRoll] = AttitudeBase(config.roll, c.roll, sw);
  base[kPitch] = AttitudeBase(config.pitch, c.pitch, sw);
  base[kYaw] = AttitudeBase(config.yaw, c.yaw, sw);
  {
    control::ArcChannelConfig& a = base[kAltitude];
    a.epsilon = config.altitude.epsilon;
    a.theta_min = Vec({config.altitude.c_h_min_per_m});
    a.theta_max = Vec({config.altitude.c_h_max_per_m});
    a.gamma = Vec({config.altitude.gamma_c_h});
    a.input_gain_uncertain = true;  // c_m = 1/m on g_u = cos(theta) cos(phi) (errata 17)
    a.theta_u_min = 1.0 / config.altitude.mass_max_kg;
    a.theta_u_max = 1.0 / config.altitude.mass_min_kg;
    a.gamma_u = config.altitude.gamma_c_m;
    a.robust_term = sw.robust_term;
    a.adaptation = sw.adaptation;
  }
  const double alpha[4] = {config.roll.alpha_per_s, config.pitch.alpha_per_s,
                           config.yaw.alpha_per_s, config.altitude.alpha_per_s};

  DesignReport& report = ap.design_;
  report.ok = true;
  for (int ch = 0; ch < kChannelCount; ++ch) {
    ChannelDesignReport& r = report.channels[ch];
    r.name = ChannelName(ch);
    if (ch <= kAltitude) {
      r.uses_lmi = true;
      lmi::SynthesisOptions opt;
      opt.alpha = alpha[ch];
      opt.verify_tolerance = config.lmi_verify_tolerance;
      control::ArcChannelDesign d =
          control::DesignArcChannel(ChannelPolytope(ch, config, nominal_model), opt, base[ch]);
      r.synthesis = d.synthesis;
      r.config = d.config;
      if (!d.ok()) {
        r.reason = d.reason.empty()
                       ? std::string(lmi::ToString(d.synthesis.status)) + ": " + d.synthesis.reason
                       : d.reason;
      }
    } else {
      double a = 0.0;
      r.config = PositionConfig(ch == kNorth ? config.north : config.east, sw, &a);
    }
    if (r.ok()) {
      r.certified_radius = std::sqrt(r.config.epsilon / (r.config.lambda_min_P * r.config.alpha));
    } else if (report.ok) {
      report.ok = false;
      report.reason = r.name + " channel: " + r.reason;
    }
  }

  // Initial estimates: the nominal model (Table 3.1, no package: errata 23).
  AutopilotState& st = ap.initial_state_;
  st.estimates[kRoll].theta_hat = c.roll.head<3>();
  st.estimates[kRoll].theta_u_hat = c.roll(3);
  st.estimates[kPitch].theta_hat = c.pitch.head<3>();
  st.estimates[kPitch].theta_u_hat = c.pitch(3);
  st.estimates[kYaw].theta_hat = c.yaw.head<3>();
  st.estimates[kYaw].theta_u_hat = c.yaw(3);
  st.estimates[kAltitude].theta_hat = Vec({nominal_model.k_u_kg_per_m / m});
  st.estimates[kAltitude].theta_u_hat = 1.0 / m;
  for (int ch : {kNorth, kEast}) {
    // The wind starts unknown (0); without the wind estimate c2 starts at the nominal k_s / m.
    const bool wind = (ch == kNorth ? config.north : config.east).wind_max_mps > 0.0;
    st.estimates[ch].theta_hat = Vec({wind ? 0.0 : nominal_model.k_s_kg_per_m / m});
    st.estimates[ch].theta_u_hat = 1.0 / m;
  }
  for (int ch = 0; ch < kChannelCount; ++ch) {
    const Eigen::Index p = st.estimates[ch].theta_hat.size();
    ap.inputs_[ch].phi_model = control::ParamVector::Zero(p);
    ap.inputs_[ch].phi_adapt = control::ParamVector::Zero(p);
  }
  // The hover trim of the nominal model is the fallback command before any valid step.
  {
    Command& h = st.last_command;
    const allocation::Allocation rc =
        allocation::Allocate(m * nominal_model.g_mps2, Eigen::Vector3d::Zero(), ap.allocation_);
    h.allocation = rc;
    h.omega_cmd_radps = rc.omega_cmd_radps;
    h.thrust_newton = m * nominal_model.g_mps2;
    h.mass_estimate_kg = m;
    h.rotor_saturated = rc.rotor_saturated;
    h.any_rotor_saturated = rc.AnySaturated();
    h.valid = false;
  }
  ap.state_ = st;
  return ap;
}

void Autopilot::Reset() { state_ = initial_state_; }

Command Autopilot::Update(const Measurement& meas, const Reference& ref, double dt_s) {
  // Every input finite, in one test: x * 0 is NaN exactly when x is NaN or infinite, and a sum
  // of (signed) zeros is zero, so the sum is finite exactly when every input is.
  double zero_if_finite = 0.0 * meas.t_s + 0.0 * ref.psi_d_rad + 0.0 * ref.psi_dot_d_radps +
                          0.0 * ref.psi_ddot_d_radps2 + 0.0 * dt_s;
  for (int i = 0; i < 3; ++i) {
    zero_if_finite += 0.0 * meas.p_N_m(i) + 0.0 * meas.v_N_mps(i) + 0.0 * meas.euler_rad(i) +
                      0.0 * meas.w_B_radps(i) + 0.0 * ref.p_d_N_m(i) + 0.0 * ref.v_d_N_mps(i) +
                      0.0 * ref.a_d_N_mps2(i);
  }
  for (int i = 0; i < 4; ++i) zero_if_finite += 0.0 * meas.omega_radps(i);
  const bool finite = std::isfinite(zero_if_finite) && dt_s > 0.0;
  // One Command object on every path, so it is built in the caller's (named return value).
  Command cmd;
  if (!design_.ok || !finite) {
    cmd = state_.last_command;
    cmd.valid = false;
    return cmd;
  }
  const auto& cfg = design_.channels;
  const ChannelCoefficients& c = coefficients_;
  const double g = model_.g_mps2;
  const double phi = meas.euler_rad(0), theta = meas.euler_rad(1), psi = meas.euler_rad(2);
  const double p = meas.w_B_radps(0), q = meas.w_B_radps(1), r = meas.w_B_radps(2);
  const double omega_r = vehicle::RelativeRotorSpeed(meas.omega_radps);  // errata 10
  // Euler rates (B.2): z2 of the attitude channels is the Euler-rate error, so z1_dot = z2 exactly
  // and the p_dot vs phi_ddot residual sits in Delta (errata 16).
  const double sf = std::sin(phi), cf = std::cos(phi), ct = std::cos(theta);
  const double tt = std::tan(theta);
  const double phi_dot = p + (q * sf + r * cf) * tt;
  const double theta_dot = q * cf - r * sf;
  const double psi_dot = (q * sf + r * cf) / ct;
  // The heading's sine and cosine for the angle inversion, taken here from the measurement so
  // they are ready when the position channels' outputs arrive.
  const double cos_psi = std::cos(psi), sin_psi = std::sin(psi);

  auto& out = outputs_;
  auto& in = inputs_;
  auto& est = state_.estimates;

  // --- Altitude (3.56)-(3.61), errata 17: z2_dot = -g + c_h (-hdot|hdot|) + c_m g_u T + Delta_h.
  {
    const double h = -meas.p_N_m.z(), hdot = -meas.v_N_mps.z();
    control::ArcChannelInput& a = in[kAltitude];
    a.z1 = h - (-ref.p_d_N_m.z());
    a.z2 = hdot - (-ref.v_d_N_mps.z());
    a.xdd_d = -ref.a_d_N_mps2.z();
    a.f_known = -g;  // the coefficient 1 on -g is known (errata 17)
    a.phi_model(0) = -hdot * std::abs(hdot);
    a.phi_adapt(0) = a.phi_model(0);
    a.delta = config_.altitude.delta_mps2;
    a.g_u = std::max(cf * ct, config_.min_thrust_direction);
  }

  // --- Position (3.62)-(3.74), errata 18: z2_dot = c1 (-T u2) + c2 (-Ndot|Ndot|) + Delta_N.
  // Only the end of the law needs g_u = -T, so N and E begin (and take their robust terms)
  // alongside the altitude channel: three independent tanh at once instead of two in a row.
  // With the wind estimate (docs/autopilot.md "Wind in the model"): the drag on the
  // air-relative velocity v - w_hat with c2_hat = k_s_nominal c1_hat is known given the
  // estimates (f_known), theta = [w] enters through the drag's sensitivity
  // d(-c2 g(v - w))/dw = 2 c2 |v - w| (g(x) = x |x|), floored, and Delta covers the
  // linearisation remainder c2 w_tilde^2 and the error of c2.
  for (int ch : {kNorth, kEast}) {
    const int k = ch == kNorth ? 0 : 1;
    const PositionChannelConfig& pc = ch == kNorth ? config_.north : config_.east;
    const double v = meas.v_N_mps(k);
    control::ArcChannelInput& a = in[ch];
    a.z1 = meas.p_N_m(k) - ref.p_d_N_m(k);
    a.z2 = v - ref.v_d_N_mps(k);
    a.xdd_d = ref.a_d_N_mps2(k);
    if (pc.wind_max_mps > 0.0) {
      if (pc.mass_error_cover > 0.0) {  // 1/m shared with the altitude channel (errata 18)
        est[ch].theta_u_hat = std::clamp(est[kAltitude].theta_u_hat, cfg[ch].config.theta_u_min,
                                         cfg[ch].config.theta_u_max);
      }
      const double c2_hat = model_.k_s_kg_per_m * est[ch].theta_u_hat;
      const double v_air = v - est[ch].theta_hat(0);
      const double cover = cfg[ch].config.robust_cover(0);
      // The drag is compensated at the reference velocity, not the measured one: the rest,
      // -c2 (g(v - w) - g(v_d - w)), opposes z2 (g is increasing), i.e. it is the air's own
      // damping of the error, which compensating it at v would cancel (2 c2 |v - w| = 2.5 1/s
      // at 7 m/s). Delta covers it: |g(a) - g(b)| <= (|a| + |b|) |a - b|.
      const double v_ref_air = ref.v_d_N_mps(k) - est[ch].theta_hat(0);
      a.f_known = -c2_hat * v_ref_air * std::abs(v_ref_air);
      a.phi_model(0) = 0.0;
      a.phi_adapt(0) = 2.0 * c2_hat * std::max(std::abs(v_air), pc.wind_sensitivity_floor_mps);
      a.delta = pc.delta_mps2 +
                c2_hat * (pc.drag_coefficient_cover * v_air * v_air +
                          (1.0 + pc.drag_coefficient_cover) * cover * cover);
      a.delta += c2_hat * (std::abs(v_air) + std::abs(v_ref_air)) * std::abs(a.z2);
    } else {
      a.f_known = 0.0;
      a.phi_model(0) = -v * std::abs(v);
      a.phi_adapt(0) = a.phi_model(0);
      a.delta = pc.delta_mps2;
    }
  }
  for (int ch : {kAltitude, kNorth, kEast}) {
    control::ArcChannelFixedBegin<1>(cfg[ch].config, est[ch], in[ch], &out[ch]);
  }
  for (int ch : {kAltitude, kNorth, kEast}) control::ArcChannelRobustTerm(cfg[ch].config, &out[ch]);
  control::ArcChannelFixedEnd<1>(cfg[kAltitude].config, est[kAltitude], in[kAltitude],
                                 &out[kAltitude]);
  const double thrust = out[kAltitude].u;
  cmd.thrust_newton = thrust;
  const double thrust_for_position =
      std::max(thrust, config_.min_thrust_direction * model_.mass_kg * g);
  for (int ch : {kNorth, kEast}) {
    in[ch].g_u = -thrust_for_position;
    control::ArcChannelFixedEnd<1>(cfg[ch].config, est[ch], in[ch], &out[ch]);
    const PositionChannelConfig& pc = ch == kNorth ? config_.north : config_.east;
    if (pc.wind_max_mps > 0.0 && pc.mass_error_cover > 0.0) out[ch].theta_u_hat_dot = 0.0;
  }
  // --- The limits of the horizontal demand (docs/autopilot.md "At the tilt and thrust limits").
  // |(u2, u4)| is the sine of the tilt asked for. It is scaled, its direction kept, to the
  // smallest of: the tilt cap on the total tilt (the thesis's (3.79) saturates phi_d and
  // theta_d apart, which lets the tilt reach 60 deg and turns the force when one of them
  // clips), and altitude before position: the tilt at which the altitude law's vertical force
  // F_v = T cos(phi) cos(theta) needs the planned thrust kThrustReserve T_max, but at least
  // kHorizontalMargin of the demand's sine. Beyond that the vehicle keeps its attitude and
  // altitude and drifts with the wind.
  double u2 = out[kNorth].u, u4 = out[kEast].u;
  const double demand = std::hypot(u2, u4);
  {
    const double f_v = thrust * in[kAltitude].g_u;
    const double cos_min = std::clamp(f_v / (kThrustReserve * max_thrust_newton_), 0.0, 1.0);
    const double sin_for_altitude =
        std::max(std::sqrt(1.0 - cos_min * cos_min), std::min(demand, kHorizontalMargin));
    const double sin_max = std::min(std::sin(config_.max_tilt_rad), sin_for_altitude);
    cmd.horizontal_limit = sin_max;
    cmd.horizontal_limited = demand > sin_max;
    if (cmd.horizontal_limited) {
      const double scale = sin_max / demand;
      u2 *= scale;
      u4 *= scale;
    }
  }
  cmd.horizontal_demand = demand;
  cmd.u2_u4 << u2, u4;

  // --- Angle commands (3.76), (3.77), corrected (3.78) (errata 19), with the measured heading.
  const AngleCommand angles =
      InvertAngleCommandsWithHeading(u2, u4, cos_psi, sin_psi, config_.max_tilt_rad);
  cmd.tilt_saturated = angles.saturated || cmd.horizontal_limited;
  cmd.euler_raw_cmd_rad << angles.phi_d_rad, angles.theta_d_rad, ref.psi_d_rad;

  // --- Command filter (design notes) or the thesis's constant references.
  Eigen::Vector3d xd, xd_dot, xd_ddot;
  const auto& fc = config_.command_filter;
  const double w_f[3] = {fc.omega_roll_pitch_radps, fc.omega_roll_pitch_radps, fc.omega_yaw_radps};
  if (fc.enabled) {
    if (!state_.filter_initialized) {
      // Start at the measured attitude and Euler rates: z(0) = 0 in the attitude channels (the
      // trajectory initialisation the bound (2.40) assumes), even when the outer loop asks for
      // a tilt at once (x_ddot_d(0) = D a^2 of (3.84)).
      state_.filter.col(0) = meas.euler_rad;
      state_.filter.col(1) << phi_dot, theta_dot, psi_dot;
      state_.filter_initialized = true;
    }
    for (int i = 0; i < 3; ++i) {
      const double x = state_.filter(i, 0), xdot = state_.filter(i, 1);
      // Heading: the filter tracks the wrapped difference, so it turns the short way.
      const double err =
          i == 2 ? WrapPi(cmd.euler_raw_cmd_rad(i) - x) : cmd.euler_raw_cmd_rad(i) - x;
      xd(i) = x;
      xd_dot(i) = xdot;
      xd_ddot(i) = w_f[i] * w_f[i] * err - 2.0 * w_f[i] * xdot;
    }
  } else {
    xd = cmd.euler_raw_cmd_rad;
    xd_dot << 0.0, 0.0, ref.psi_dot_d_radps;  // phi_dot_d = theta_dot_d = 0 (thesis)
    xd_ddot << 0.0, 0.0, ref.psi_ddot_d_radps2;
  }
  cmd.euler_cmd_rad = xd;
  cmd.euler_rate_cmd_radps = xd_dot;
  cmd.euler_accel_cmd_radps2 = xd_ddot;

  // --- Roll (3.38)-(3.53), errata 15: c1 polytopic (not adapted), the known Ixz tau_psi / gamma
  // compensated with the previous yaw torque (one step old; the yaw term is tiny).
  {
    control::ArcChannelInput& a = in[kRoll];
    a.z1 = phi - xd(0);
    a.z2 = phi_dot - xd_dot(0);
    a.xdd_d = xd_ddot(0);
    a.f_known = c.cross_per_kgm2 * state_.tau_psi_prev_nm;
    a.phi_model << p * q, q * r, omega_r * q;
    a.phi_adapt << 0.0, q * r, omega_r * q;
    a.delta = config_.roll.delta_radps2;
    a.g_u = 1.0;
  }
  // --- Pitch (3.54): no polytope, all three coefficients adapted (errata 16).
  {
    control::ArcChannelInput& a = in[kPitch];
    a.z1 = theta - xd(1);
    a.z2 = theta_dot - xd_dot(1);
    a.xdd_d = xd_ddot(1);
    a.f_known = 0.0;
    a.phi_model << p * r, r * r - p * p, -omega_r * p;
    a.phi_adapt = a.phi_model;
    a.delta = config_.pitch.delta_radps2;
    a.g_u = 1.0;
  }
  // Roll and pitch are independent: their robust terms side by side, as N and E above.
  {
    control::ArcChannelFixedBegin<3>(cfg[kRoll].config, est[kRoll], in[kRoll], &out[kRoll]);
    control::ArcChannelFixedBegin<3>(cfg[kPitch].config, est[kPitch], in[kPitch], &out[kPitch]);
    control::ArcChannelRobustTerm(cfg[kRoll].config, &out[kRoll]);
    control::ArcChannelRobustTerm(cfg[kPitch].config, &out[kPitch]);
    control::ArcChannelFixedEnd<3>(cfg[kRoll].config, est[kRoll], in[kRoll], &out[kRoll]);
    control::ArcChannelFixedEnd<3>(cfg[kPitch].config, est[kPitch], in[kPitch], &out[kPitch]);
  }
  // --- Yaw (3.55), errata 11, 16: c2r polytopic; Ixz tau_phi / gamma compensated (this step's).
  {
    control::ArcChannelInput& a = in[kYaw];
    a.z1 = WrapPi(psi - xd(2));
    a.z2 = psi_dot - xd_dot(2);
    a.xdd_d = xd_ddot(2);
    a.f_known = c.cross_per_kgm2 * out[kRoll].u;
    a.phi_model << p * q, q * r, omega_r * q;
    a.phi_adapt << p * q, 0.0, omega_r * q;
    a.delta = config_.yaw.delta_radps2;
    a.g_u = 1.0;
    control::EvaluateArcChannelFixed<3>(cfg[kYaw].config, est[kYaw], a, &out[kYaw]);
  }
  cmd.torque_B_Nm << out[kRoll].u, out[kPitch].u, out[kYaw].u;

  // --- Motor mixing (3.19), yaw de-prioritised at the rotor limits, then clamped (errata 14).
  const allocation::Allocation rc = allocation::Allocate(thrust, cmd.torque_B_Nm, allocation_);
  cmd.allocation = rc;
  cmd.yaw_torque_fraction = rc.axis_fraction(allocation::kYaw);
  cmd.omega_cmd_radps = rc.omega_cmd_radps;
  cmd.rotor_saturated = rc.rotor_saturated;
  cmd.any_rotor_saturated = rc.AnySaturated();
  cmd.mass_estimate_kg = 1.0 / est[kAltitude].theta_u_hat;

  bool all_valid = cmd.omega_cmd_radps.allFinite();
  for (int ch = 0; ch < kChannelCount; ++ch) {
    if (ch <= kYaw) {
      FillTelemetry<3>(in[ch], out[ch], est[ch], &cmd.channels[ch]);
    } else {
      FillTelemetry<1>(in[ch], out[ch], est[ch], &cmd.channels[ch]);
    }
    all_valid = all_valid && out[ch].valid;
  }
  if (!all_valid) {
    const std::array<ChannelTelemetry, kChannelCount> channels = cmd.channels;
    cmd = state_.last_command;
    cmd.valid = false;
    cmd.channels = channels;
    return cmd;
  }

  // --- No adaptation on what was not delivered. The rates above were taken with the commanded
  // input; a channel whose input the allocation did not realise in full (its axis share below
  // 1: allocation::Allocation::axis_fraction), or whose demand the limits above cut, keeps its
  // estimates this step: its error then grew from the missing input, not from a wrong estimate
  // (adapting on it drove the mass estimate to its bound in a gust and the yaw gain to its
  // bound at the rotor limits). So every estimate adapts on an input that was realised, i.e. on
  // the realised input. The horizontal force is the thrust times its direction, so a cut in the
  // collective holds N and E too. The robust terms have no state to wind up.
  {
    const Eigen::Vector4d& f = rc.axis_fraction;
    const bool thrust_cut = f(allocation::kThrust) != 1.0;
    const bool horizontal_cut = thrust_cut || cmd.tilt_saturated;
    const bool hold[kChannelCount] = {f(allocation::kRoll) != 1.0, f(allocation::kPitch) != 1.0,
                                      f(allocation::kYaw) != 1.0,  thrust_cut,
                                      horizontal_cut,              horizontal_cut};
    for (int ch = 0; ch < kChannelCount; ++ch) {
      cmd.estimates_held[ch] = hold[ch];
      if (!hold[ch]) continue;
      out[ch].theta_hat_dot.setZero();
      out[ch].theta_u_hat_dot = 0.0;
    }
  }
  // The share of recent steps with the horizontal demand cut (first order, time constant kLimitedShareTimeConstantS): near
  // 1 when a wind beyond the tilt authority holds the vehicle at its limits.
  {
    const double a = 1.0 - std::exp(-dt_s / kLimitedShareTimeConstantS);
    state_.horizontal_limited_share +=
        a * ((cmd.horizontal_limited ? 1.0 : 0.0) - state_.horizontal_limited_share);
    cmd.horizontal_limited_share = state_.horizontal_limited_share;
  }

  // --- Advance: estimates (projection + clamp), command filter, cross-term memory.
  for (int ch = 0; ch < kChannelCount; ++ch) {
    if (ch <= kYaw) {
      control::AdvanceEstimatesFixed<3>(cfg[ch].config, out[ch], dt_s, &est[ch]);
    } else {
      control::AdvanceEstimatesFixed<1>(cfg[ch].config, out[ch], dt_s, &est[ch]);
    }
  }
  if (fc.enabled) {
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
  state_.tau_psi_prev_nm =
      cmd.yaw_torque_fraction * out[kYaw].u;  // the yaw torque the rotors realise
  cmd.valid = true;
  state_.last_command = cmd;
  state_.has_command = true;
  return cmd;
}

}  // namespace arclmi::controllers::arc_lmi
