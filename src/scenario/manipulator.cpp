#include "arclmi/scenario/manipulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "arclmi/control/channel_design.hpp"
#include "arclmi/sim/integrators.hpp"
#include "arclmi/sim/multi_rate_loop.hpp"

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

// The state of the closed loop: the plant's and the channel's estimates.
struct LoopState {
  State x = State::Zero();
  control::ArcChannelState est;
};

// The manipulator's steps on sim::RunZeroOrderHoldLoop: the channel sampled at t (the summary's
// running values and the log row), and the plant and the estimates advanced over a held step.
class ManipulatorLoop {
 public:
  ManipulatorLoop(const ManipulatorOptions& options, const control::ArcChannelConfig& config,
                  ManipulatorResult& result, long n_steps)
      : o_(options), config_(config), result_(result), n_steps_(n_steps) {
    in_.phi_model.resize(2);
    in_.phi_adapt.resize(2);
    in_.delta = options.delta_Nm;
    in_.g_u = 1.0;  // J = 1 kg m^2 known
    in_.f_known = 0.0;
  }

  // The channel at sample k (time t): its output, recorded in the summary and the log.
  control::ArcChannelOutput Sample(long k, double t, const LoopState& st) {
    const Reference ref = DesiredTrajectory(o_, t);
    in_.z1 = st.x(0) - ref.x_d;
    in_.z2 = st.x(1) - ref.xdot_d;
    in_.xdd_d = ref.xddot_d;
    // (2.50): u_m uses the measured sin x1; (2.55): the adaptation and rho use sin x_d, the
    // remainder theta1_tilde (sin x1 - sin x_d) is the polytopic term psi1 z1 that u_s handles.
    in_.phi_model << std::sin(st.x(0)), -st.x(1) * std::abs(st.x(1));
    in_.phi_adapt << std::sin(ref.x_d), -st.x(1) * std::abs(st.x(1));
    const control::ArcChannelOutput out = control::EvaluateArcChannel(config_, st.est, in_);
    const Eigen::Vector2d z(in_.z1, in_.z2);
    const double bound = control::ErrorBound(config_, t);
    const double zPz = z.dot(config_.P * z);
    const double zPz_bound = control::LyapunovLevelBound(config_, t);
    Record(t, z.norm(), bound, zPz, zPz_bound, out, st.est);
    if (k % o_.log_every_steps == 0 || k == n_steps_) {
      result_.log.Append({t, st.x(0), st.x(1), ref.x_d, ref.xdot_d, in_.z1, in_.z2, z.norm(),
                          bound, zPz, zPz_bound, out.u, out.u_m, out.u_s, out.u_r, out.rho,
                          out.eta, st.est.theta_hat(0), st.est.theta_hat(1),
                          ManipulatorDisturbance(o_, t)});
    }
    return out;
  }

  // A non-finite state or control ends the run ("diverged").
  bool Diverged(double t, const LoopState& st, const control::ArcChannelOutput& out) {
    if (st.x.allFinite() && std::isfinite(out.u)) return false;
    result_.status = "diverged";
    result_.reason = "non-finite state or control at t = " + std::to_string(t) + " s";
    return true;
  }

  // The plant over [t, t + h] with u held (ZOH), then the estimates.
  LoopState Step(const LoopState& st, double t, double h, const control::ArcChannelOutput& out) {
    LoopState next = st;
    // t + h is the loop's t_{k+1} exactly: h = t_{k+1} - t_k is exact (Sterbenz, t_k <= t_{k+1}
    // <= 2 t_k, or t_k = 0), so the sum is the representable t_{k+1}.
    const double t_next = t + h;
    const double u = out.u;
    if (o_.locate_disturbance_switches) {
      std::vector<double> cuts = DisturbanceSwitchTimes(o_, t, t_next);
      if (!cuts.empty()) ++result_.summary.located_switches;
      cuts.push_back(t_next);
      double a = t;
      for (const double b : cuts) {
        // d is constant on (a, b): take it at the midpoint.
        const double d_piece = ManipulatorDisturbance(o_, 0.5 * (a + b));
        const auto f = [&](const State& xs, State& dxdt, double) {
          dxdt = PlantDerivative(o_, xs, u, d_piece);
        };
        next.x = sim::Rk4Step(f, next.x, a, b - a);
        a = b;
      }
    } else {
      const auto f = [&](const State& xs, State& dxdt, double ts) {
        dxdt = PlantDerivative(o_, xs, u, ManipulatorDisturbance(o_, ts));
      };
      next.x = sim::Rk4Step(f, next.x, t, h);
    }
    next.est = control::AdvanceEstimates(config_, st.est, out, h);
    ++result_.summary.steps;
    return next;
  }

 private:
  // The summary's running maxima at one sample.
  void Record(double t, double norm_z, double bound, double zPz, double zPz_bound,
              const control::ArcChannelOutput& out, const control::ArcChannelState& est) {
    ManipulatorSummary& s = result_.summary;
    s.all_outputs_valid = s.all_outputs_valid && out.valid;
    s.max_error_norm = std::max(s.max_error_norm, norm_z);
    if (t > 0.0) {
      s.max_error_to_bound_ratio = std::max(s.max_error_to_bound_ratio, norm_z / bound);
      s.max_lyapunov_to_bound_ratio = std::max(s.max_lyapunov_to_bound_ratio, zPz / zPz_bound);
    }
    s.max_abs_z1_rad = std::max(s.max_abs_z1_rad, std::abs(in_.z1));
    if (t >= o_.settle_window_start_s) {
      s.max_abs_z1_after_disturbance_rad =
          std::max(s.max_abs_z1_after_disturbance_rad, std::abs(in_.z1));
    }
    s.max_abs_u_Nm = std::max(s.max_abs_u_Nm, std::abs(out.u));
    if (config_.robust_term) {
      s.max_robust_gain_dt =
          std::max(s.max_robust_gain_dt, config_.kappa * out.rho * out.rho * config_.P(1, 1) /
                                             config_.epsilon * o_.dt_s);
    }
    s.theta_hat_min_seen = s.theta_hat_min_seen.cwiseMin(est.theta_hat);
    s.theta_hat_max_seen = s.theta_hat_max_seen.cwiseMax(est.theta_hat);
  }

  const ManipulatorOptions& o_;
  const control::ArcChannelConfig& config_;
  ManipulatorResult& result_;
  long n_steps_;
  control::ArcChannelInput in_;
};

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
  // The control period is the plant step; the last step ends exactly at duration_s.
  const sim::LoopTiming timing{options.dt_s, 1, sim::LoopEnd::kExactEnd};
  const long n_steps = static_cast<long>(timing.StepCount(0.0, options.duration_s));
  result.log.Reserve(static_cast<std::size_t>(n_steps / options.log_every_steps + 2));

  LoopState start;  // x(0) = [0, 0] = [x_d(0), xdot_d(0)]
  start.est.theta_hat = options.theta_hat0;
  s.theta_hat_min_seen = s.theta_hat_max_seen = start.est.theta_hat;

  ManipulatorLoop loop(options, config, result, n_steps);
  long k = 0;
  auto controller = [&](double t,
                        const LoopState& st) -> std::optional<control::ArcChannelOutput> {
    const control::ArcChannelOutput out = loop.Sample(k, t, st);
    if (loop.Diverged(t, st, out)) return std::nullopt;
    if (monitor && k % kManipulatorMonitorSteps == 0 && !monitor(t)) {
      result.status = "aborted";
      result.reason = "stopped at t = " + std::to_string(t) + " s";
      return std::nullopt;
    }
    ++k;
    return out;
  };
  auto step = [&](const LoopState& st, double t, double h, const control::ArcChannelOutput& out) {
    return loop.Step(st, t, h, out);
  };
  const auto run =
      sim::RunZeroOrderHoldLoop(start, 0.0, options.duration_s, timing, controller, step);
  // The sample at the end (logged and checked, never stepped).
  if (!run.stopped_by_controller) {
    (void)loop.Diverged(run.t_s, run.state, loop.Sample(k, run.t_s, run.state));
  }
  s.theta_hat_final = run.state.est.theta_hat;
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
