#pragma once
/// @file
/// The single-link manipulator of thesis Section 2.3 under the ARC-LMI law: plant (2.48)
/// with J = 1 kg m^2, error dynamics (2.49), polytope (2.52)-(2.54), regressors (2.55),
/// rho (2.56) as corrected by errata item 7. RunManipulator() is a pure function of its
/// options; WriteManipulatorRun() (runner/manipulator_run.hpp) is its I/O edge.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arclmi/control/arc_channel.hpp"
#include "arclmi/lmi/synthesis.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace arclmi::scenario {

/// Every number of the run. Defaults are the thesis's (Section 2.3) except where it is
/// silent: epsilon, dt_s, the switch location.
struct ManipulatorOptions {
  double alpha_per_s = 10.0;  ///< [1/s] decay rate of the LMI design (thesis: 10)
  /// eps of (2.33) [units of eta * u]. The thesis does not give it. The certified radius
  /// sqrt(eps / (lambda_min(P) alpha)) = 6.74 sqrt(eps) at alpha = 10 argues for small eps,
  /// but a small eps lets u_r suppress eta, and eta drives the adaptation: scanned at 1 ms,
  /// theta_hat(25 s) is 0.3 % off at eps = 1e-2, 0.9 % at 1e-3, 3.4 % at 1e-4, 4.8 % at 1e-5
  /// (the thesis's Figure 2.3 shows the estimates converging). 1e-2 keeps the convergence
  /// with margin; the bound then is 0.67 against max ||z|| = 0.069.
  double epsilon = 0.01;
  bool robust_term = true;  ///< false: the "direct adaptive" comparison (u_r = 0)
  bool adaptation = true;   ///< false: the "deterministic robust" comparison (frozen estimates)
  double dt_s = 1e-3;       ///< [s] control period = RK4 step; control held over it (ZOH)
  double duration_s = 25.0;  ///< [s]
  /// Split the RK4 step at the switching instants of d, t = sqrt(k + 1/2) and t = 15 s, so
  /// the integrator never straddles a discontinuity of the plant (the control stays held).
  bool locate_disturbance_switches = true;
  int log_every_steps = 1;  ///< log every n-th control step (the summary uses every step)

  Eigen::Vector2d theta{5.0, 1.0};          ///< true [theta1 (1/s^2), theta2 (1/rad)]
  Eigen::Vector2d theta_min{4.5, 0.9};
  Eigen::Vector2d theta_max{5.5, 1.1};
  Eigen::Vector2d theta_hat0{5.25, 0.95};   ///< initial estimates (5 % off)
  Eigen::Vector2d gamma{500.0, 100.0};      ///< adaptation gains, Gamma = diag(gamma)
  double delta_Nm = 1.0;                    ///< [N m] bound on |d|
  double disturbance_amplitude_Nm = 1.0;    ///< [N m] d = A (-1)^round(t^2)
  double disturbance_end_s = 15.0;          ///< [s] d = 0 for t > this
  double trajectory_period_s = 3.0;         ///< x_d = 1 - cos(2 pi t / T)
  double settle_window_start_s = 20.0;      ///< [s] start of the window for max |z1| after d

  /// Throws std::invalid_argument naming the field, its value, the allowed range and unit.
  void Validate() const;
};

/// The polytope of (2.52)-(2.54): A0 = [[0,1],[0,0]], dA1 = [[0,0],[1,0]],
/// psi1 in [-(theta1_max - theta1_min), +(theta1_max - theta1_min)], B0 = [0; 1].
[[nodiscard]] lmi::PolytopicSystem ManipulatorPolytope(const ManipulatorOptions& options);

/// The channel config without K, P (theta bounds, Gamma, eps, the two switches).
[[nodiscard]] control::ArcChannelConfig ManipulatorChannelBase(const ManipulatorOptions& options);

/// d(t) = A (-1)^round(t^2) for t <= t_end, 0 after [N m].
[[nodiscard]] double ManipulatorDisturbance(const ManipulatorOptions& options, double t_s);

/// The instants in (t0, t1) where d switches (t = sqrt(k + 1/2) <= t_end, and t_end), sorted.
[[nodiscard]] std::vector<double> DisturbanceSwitchTimes(const ManipulatorOptions& options,
                                                         double t0_s, double t1_s);

struct ManipulatorSummary {
  double max_error_norm = 0.0;            ///< max ||z|| over the run
  double max_error_to_bound_ratio = 0.0;  ///< max over t > 0 of ||z|| / ErrorBound(t)
  /// max over t > 0 of z^T P z / (eps / alpha (1 - e^{-2 alpha t})): the level bound (2.39).
  double max_lyapunov_to_bound_ratio = 0.0;
  double max_abs_z1_rad = 0.0;
  /// over [settle_window_start_s, end]; NaN if the run ends before the window starts
  double max_abs_z1_after_disturbance_rad = 0.0;
  double max_abs_u_Nm = 0.0;
  double certified_radius = 0.0;  ///< sqrt(eps / (lambda_min(P) alpha)), the t -> inf bound
  /// max over the run of kappa rho^2 p22 / eps * dt: the per-step gain of u_r on z2 in its
  /// linear (small eta) region. The sampled-data loop keeps the continuous-time bound only
  /// while this is well below 1 (measured: eps = 1e-6 needs dt <= 0.2 ms, where it is ~3).
  double max_robust_gain_dt = 0.0;
  Eigen::Vector2d theta_hat_final = Eigen::Vector2d::Zero();
  Eigen::Vector2d theta_hat_min_seen = Eigen::Vector2d::Zero();  ///< smallest estimate reached
  Eigen::Vector2d theta_hat_max_seen = Eigen::Vector2d::Zero();
  long steps = 0;
  long located_switches = 0;  ///< RK4 steps split at a switch of d
  bool all_outputs_valid = true;
};

struct ManipulatorResult {
  /// "ok"; "design_failed" (LMI synthesis); "diverged" (non-finite state or control);
  /// "aborted" (the monitor stopped the simulation).
  std::string status = "ok";
  std::string reason;  ///< empty when ok
  ManipulatorOptions options;
  lmi::SynthesisResult synthesis;  ///< the design used (default-constructed if none was run)
  control::ArcChannelConfig config;
  report::TimeSeriesLog log;
  ManipulatorSummary summary;
  [[nodiscard]] bool ok() const { return status == "ok"; }

  ManipulatorResult();
};

/// Column names of the log (units in the names).
[[nodiscard]] std::vector<std::string> ManipulatorLogColumns();

/// Called every kManipulatorMonitorSteps control steps with the simulated time reached [s];
/// returning false stops the simulation (status "aborted"). For progress and interruption at
/// the I/O edge; it must not throw.
using ManipulatorMonitor = std::function<bool(double t_s)>;
inline constexpr long kManipulatorMonitorSteps = 1000;

/// The log of a run holds at most this many rows (a row is 160 bytes: 1e6 rows are 160 MB);
/// Validate() refuses duration_s / (dt_s log_every_steps) above it.
inline constexpr double kMaxManipulatorLogRows = 1e6;

/// Synthesises K, P from ManipulatorPolytope() (Lemma 2.1.1) and simulates. Throws
/// std::invalid_argument for invalid options; a failed design, a diverged or stopped run is a
/// status.
[[nodiscard]] ManipulatorResult RunManipulator(const ManipulatorOptions& options,
                                               const ManipulatorMonitor& monitor = {});

/// Simulates with a given, already designed channel config (K, P, alpha, lambda_min_P set);
/// RunManipulator() is the design followed by this. Throws std::invalid_argument for invalid
/// options or config.
[[nodiscard]] ManipulatorResult SimulateManipulator(const ManipulatorOptions& options,
                                                    const control::ArcChannelConfig& config,
                                                    const ManipulatorMonitor& monitor = {});

}  // namespace arclmi::scenario
