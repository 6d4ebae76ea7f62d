#include "arclmi/scenario/manipulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "arclmi/control/channel_design.hpp"
#include "arclmi/sim/integrators.hpp"

namespace arclmi::scenario {

namespace {

[[noreturn]] void Fail(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream s;
  s << "manipulator option " << field << " = " << value << ": must be " << allowed;
  throw std::invalid_argument(s.str());
}

void RequirePositive(const std::string& field, double value, const std::string& unit) {
  if (!(value > 0.0) || !std::isfinite(value)) Fail(field, value, "> 0 and finite [" + unit + "]");
}

// name[i], appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "[" + std::string.
std::string Indexed(const char* name, int i) {
  std::string s(name);
  s += '[';
  s += std::to_string(i);
  s += ']';
  return s;
}

struct Reference {
  double x_d, xdot_d, xddot_d;  // [rad], [rad/s], [rad/s^2]
};

// x_d = 1 - cos(w t), x_d(0) = xdot_d(0) = 0 = x(0): trajectory initialisation, z(0) = 0.
Reference DesiredTrajectory(const ManipulatorOptions& o, double t) {
  const double w = 2.0 * std::numbers::pi / o.trajectory_period_s;
  return {1.0 - std::cos(w * t), w * std::sin(w * t), w * w * std::cos(w * t)};
}

using State = Eigen::Vector2d;  // [x1 rad, x2 rad/s]

// Plant (2.48) with J = 1 kg m^2: x1' = x2, x2' = theta1 sin x1 - theta2 x2 |x2| + d + u.
State PlantDerivative(const ManipulatorOptions& o, const State& x, double u, double d) {
  return State(x(1), o.theta(0) * std::sin(x(0)) - o.theta(1) * x(1) * std::abs(x(1)) + d + u);
}

}  // namespace

void ManipulatorOptions::Validate() const {
  RequirePositive("alpha_per_s", alpha_per_s, "1/s");
  RequirePositive("epsilon", epsilon, "rad/s N m");
  RequirePositive("dt_s", dt_s, "s");
  if (dt_s > 1e-2) Fail("dt_s", dt_s, "<= 0.01 [s] (the disturbance switches every ~33 ms)");
  RequirePositive("duration_s", duration_s, "s");
  if (duration_s / dt_s > 1e8) Fail("duration_s / dt_s", duration_s / dt_s, "<= 1e8 steps");
  if (log_every_steps < 1) Fail("log_every_steps", log_every_steps, ">= 1");
  if (duration_s / dt_s / log_every_steps > kMaxManipulatorLogRows) {
    Fail("duration_s / (dt_s log_every_steps)", duration_s / dt_s / log_every_steps,
         "<= 1000000 log rows (log every more steps, or a shorter duration)");
  }
  for (int i = 0; i < 2; ++i) {
    if (!(theta_min(i) <= theta_max(i))) Fail(Indexed("theta_min", i), theta_min(i), "<= theta_max");
    if (!(theta(i) >= theta_min(i) && theta(i) <= theta_max(i))) {
      Fail(Indexed("theta", i), theta(i), "within [theta_min, theta_max] (Assumption 2.1.1)");
    }
    if (!(theta_hat0(i) >= theta_min(i) && theta_hat0(i) <= theta_max(i))) {
      Fail(Indexed("theta_hat0", i), theta_hat0(i), "within [theta_min, theta_max]");
    }
    RequirePositive(Indexed("gamma", i), gamma(i), "adaptation gain");
  }
  if (!(delta_Nm >= 0.0) || !std::isfinite(delta_Nm)) Fail("delta_Nm", delta_Nm, ">= 0 [N m]");
  if (!(std::abs(disturbance_amplitude_Nm) <= 1e6)) {
    Fail("disturbance_amplitude_Nm", disturbance_amplitude_Nm, "finite [N m]");
  }
  if (!std::isfinite(disturbance_end_s)) Fail("disturbance_end_s", disturbance_end_s, "finite [s]");
  RequirePositive("trajectory_period_s", trajectory_period_s, "s");
  if (!std::isfinite(settle_window_start_s)) {
    Fail("settle_window_start_s", settle_window_start_s, "finite [s]");
  }
}

lmi::PolytopicSystem ManipulatorPolytope(const ManipulatorOptions& options) {
  lmi::PolytopicSystem sys;
  sys.A0 = (Eigen::Matrix2d() << 0.0, 1.0, 0.0, 0.0).finished();
  sys.B0 = Eigen::Vector2d(0.0, 1.0);
  // (2.52): psi1 = theta1_tilde (sin(z1 + x_d) - sin x_d) / z1; |theta1_tilde| <= theta1_max -
  // theta1_min because both theta1 and its projected estimate lie in the bounds, and the
  // difference quotient of sin lies in [-1, 1].
  lmi::UncertainDirection psi1;
  psi1.dA = (Eigen::Matrix2d() << 0.0, 0.0, 1.0, 0.0).finished();
  psi1.dB = Eigen::Vector2d::Zero();
  const double width = options.theta_max(0) - options.theta_min(0);
  psi1.min = -width;
  psi1.max = width;
  sys.uncertain.push_back(psi1);
  return sys;
}

control::ArcChannelConfig ManipulatorChannelBase(const ManipulatorOptions& options) {
  control::ArcChannelConfig c;
  c.epsilon = options.epsilon;
  c.theta_min = options.theta_min;
  c.theta_max = options.theta_max;
  c.gamma = options.gamma;
  c.robust_term = options.robust_term;
  c.adaptation = options.adaptation;
  return c;
}

double ManipulatorDisturbance(const ManipulatorOptions& options, double t_s) {
  if (t_s > options.disturbance_end_s) return 0.0;
  const long long k = std::llround(t_s * t_s);
  return (k % 2 == 0 ? 1.0 : -1.0) * options.disturbance_amplitude_Nm;
}

std::vector<double> DisturbanceSwitchTimes(const ManipulatorOptions& options, double t0_s,
                                           double t1_s) {
  std::vector<double> out;
  const double end = options.disturbance_end_s;
  if (t1_s <= t0_s || t1_s <= 0.0) return out;
  // round(t^2) changes at t^2 = k + 1/2.
  const double a = std::max(t0_s, 0.0);
  const double b = std::min(t1_s, end);
  if (b > a) {
    for (long long k = std::max(0LL, static_cast<long long>(std::floor(a * a - 0.5)));
         static_cast<double>(k) + 0.5 <= b * b + 1.0; ++k) {
      const double ts = std::sqrt(static_cast<double>(k) + 0.5);
      if (ts > t0_s && ts < t1_s && ts <= end) out.push_back(ts);
    }
  }
  if (end > t0_s && end < t1_s && (out.empty() || out.back() != end)) out.push_back(end);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> ManipulatorLogColumns() {
  return {"t_s",        "x1_rad",       "x2_radps",     "x_d_rad",           "xdot_d_radps",
          "z1_rad",     "z2_radps",     "norm_z",       "bound",             "zPz",
          "zPz_bound",  "u_Nm",         "u_m_Nm",       "u_s_Nm",            "u_r_Nm",
          "rho_Nm",     "eta",          "theta_hat_1_per_s2", "theta_hat_2_per_rad", "d_Nm"};
}

ManipulatorResult::ManipulatorResult() : log(ManipulatorLogColumns()) {}

ManipulatorResult SimulateManipulator(const ManipulatorOptions& options,
                                      const control::ArcChannelConfig& config,
                                      const ManipulatorMonitor& monitor) {
  options.Validate();
  config.Validate();
  ManipulatorResult result;
  result.options = options;
  result.config = config;
  ManipulatorSummary& s = result.summary;
  s.certified_radius = std::sqrt(config.epsilon / (config.lambda_min_P * config.alpha));
  if (options.settle_window_start_s > options.duration_s) {
    s.max_abs_z1_after_disturbance_rad = std::nan("");  // empty window: no value (null in JSON)
  }

  const double dt = options.dt_s;
  const long n_steps = static_cast<long>(std::ceil(options.duration_s / dt - 1e-9));
  result.log.Reserve(static_cast<std::size_t>(n_steps / options.log_every_steps + 2));

  State x = State::Zero();  // x(0) = [0, 0] = [x_d(0), xdot_d(0)]
  control::ArcChannelState est;
  est.theta_hat = options.theta_hat0;
  s.theta_hat_min_seen = s.theta_hat_max_seen = est.theta_hat;

  control::ArcChannelInput in;
  in.phi_model.resize(2);
  in.phi_adapt.resize(2);
  in.delta = options.delta_Nm;
  in.g_u = 1.0;  // J = 1 kg m^2 known
  in.f_known = 0.0;

  for (long k = 0; k <= n_steps; ++k) {
    const double t = std::min(static_cast<double>(k) * dt, options.duration_s);
    const Reference ref = DesiredTrajectory(options, t);
    in.z1 = x(0) - ref.x_d;
    in.z2 = x(1) - ref.xdot_d;
    in.xdd_d = ref.xddot_d;
    // (2.50): u_m uses the measured sin x1; (2.55): the adaptation and rho use sin x_d, the
    // remainder theta1_tilde (sin x1 - sin x_d) is the polytopic term psi1 z1 that u_s handles.
    in.phi_model << std::sin(x(0)), -x(1) * std::abs(x(1));
    in.phi_adapt << std::sin(ref.x_d), -x(1) * std::abs(x(1));
    const control::ArcChannelOutput out = control::EvaluateArcChannel(config, est, in);
    s.all_outputs_valid = s.all_outputs_valid && out.valid;

    const Eigen::Vector2d z(in.z1, in.z2);
    const double norm_z = z.norm();
    const double bound = control::ErrorBound(config, t);
    const double zPz = z.dot(config.P * z);
    const double zPz_bound = control::LyapunovLevelBound(config, t);
    const double d = ManipulatorDisturbance(options, t);

    s.max_error_norm = std::max(s.max_error_norm, norm_z);
    if (t > 0.0) {
      s.max_error_to_bound_ratio = std::max(s.max_error_to_bound_ratio, norm_z / bound);
      s.max_lyapunov_to_bound_ratio = std::max(s.max_lyapunov_to_bound_ratio, zPz / zPz_bound);
    }
    s.max_abs_z1_rad = std::max(s.max_abs_z1_rad, std::abs(in.z1));
    if (t >= options.settle_window_start_s) {
      s.max_abs_z1_after_disturbance_rad =
          std::max(s.max_abs_z1_after_disturbance_rad, std::abs(in.z1));
    }
    s.max_abs_u_Nm = std::max(s.max_abs_u_Nm, std::abs(out.u));
    if (config.robust_term) {
      s.max_robust_gain_dt = std::max(s.max_robust_gain_dt, config.kappa * out.rho * out.rho *
                                                                config.P(1, 1) / config.epsilon * dt);
    }
    s.theta_hat_min_seen = s.theta_hat_min_seen.cwiseMin(est.theta_hat);
    s.theta_hat_max_seen = s.theta_hat_max_seen.cwiseMax(est.theta_hat);

    if (k % options.log_every_steps == 0 || k == n_steps) {
      result.log.Append({t, x(0), x(1), ref.x_d, ref.xdot_d, in.z1, in.z2, norm_z, bound, zPz,
                         zPz_bound, out.u, out.u_m, out.u_s, out.u_r, out.rho, out.eta,
                         est.theta_hat(0), est.theta_hat(1), d});
    }
    if (!x.allFinite() || !std::isfinite(out.u)) {
      result.status = "diverged";
      result.reason = "non-finite state or control at t = " + std::to_string(t) + " s";
      break;
    }
    if (k == n_steps) break;
    if (monitor && k % kManipulatorMonitorSteps == 0 && !monitor(t)) {
      result.status = "aborted";
      result.reason = "stopped at t = " + std::to_string(t) + " s";
      break;
    }

    // Plant over [t, t + h] with u held (ZOH).
    const double t_next = std::min(static_cast<double>(k + 1) * dt, options.duration_s);
    const double u = out.u;
    if (options.locate_disturbance_switches) {
      std::vector<double> cuts = DisturbanceSwitchTimes(options, t, t_next);
      if (!cuts.empty()) ++s.located_switches;
      cuts.push_back(t_next);
      double a = t;
      for (const double b : cuts) {
        // d is constant on (a, b): take it at the midpoint.
        const double d_piece = ManipulatorDisturbance(options, 0.5 * (a + b));
        const auto f = [&](const State& xs, State& dxdt, double) {
          dxdt = PlantDerivative(options, xs, u, d_piece);
        };
        x = sim::Rk4Step(f, x, a, b - a);
        a = b;
      }
    } else {
      const auto f = [&](const State& xs, State& dxdt, double ts) {
        dxdt = PlantDerivative(options, xs, u, ManipulatorDisturbance(options, ts));
      };
      x = sim::Rk4Step(f, x, t, t_next - t);
    }
    est = control::AdvanceEstimates(config, est, out, t_next - t);
    ++s.steps;
  }
  s.theta_hat_final = est.theta_hat;
  return result;
}

ManipulatorResult RunManipulator(const ManipulatorOptions& options,
                                 const ManipulatorMonitor& monitor) {
  options.Validate();
  lmi::SynthesisOptions synth;
  synth.alpha = options.alpha_per_s;
  const control::ArcChannelDesign design = control::DesignArcChannel(
      ManipulatorPolytope(options), synth, ManipulatorChannelBase(options));
  if (!design.ok()) {
    ManipulatorResult failed;
    failed.options = options;
    failed.synthesis = design.synthesis;
    failed.config = design.config;
    failed.status = "design_failed";
    failed.reason = design.reason;
    return failed;
  }
  ManipulatorResult result = SimulateManipulator(options, design.config, monitor);
  result.synthesis = design.synthesis;
  return result;
}

}  // namespace arclmi::scenario
