#pragma once
/// @file
/// The seam between the flight loop and a flight controller: what a controller is given at each
/// step (Measurement, Reference), what it returns (Command), what it reports about itself (its
/// named telemetry columns and its design summary). Every controller of the registry
/// (controllers/registry.hpp) implements FlightController; the flight loop
/// (flight/flight.hpp) knows controllers only through it.
///
/// Frames: N = local NED, B = FRD. Altitude h = -D. Euler angles ZYX (phi, theta, psi).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "arclmi/allocation/allocation.hpp"
#include "arclmi/guidance/reference.hpp"

namespace arclmi::controllers {

/// What the controller measures at one step (today: the plant's state, exactly).
struct Measurement {
  double t_s = 0.0;                                     ///< [s]
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();      ///< [m] position in N (h = -D)
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();    ///< [m/s] inertial velocity in N
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  ///< [rad] phi, theta, psi (ZYX)
  /// The same attitude as a unit quaternion (rotates B into N).
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero();    ///< [rad/s] body rates p, q, r
  Eigen::Vector4d omega_radps = Eigen::Vector4d::Zero();  ///< [rad/s] rotor speeds
  /// [m/s^2] the specific force in B, what an accelerometer at the centre of mass reads:
  /// R_NB^T (a_N - g e3), a_N the plant's acceleration (gravity, thrust, drag in the wind).
  Eigen::Vector3d specific_force_B_mps2 = Eigen::Vector3d::Zero();
};

/// The desired motion at one step: the one struct guidance produces (guidance/reference.hpp).
using Reference = guidance::Reference;

/// What a controller returns at one step.
struct Command {
  double thrust_newton = 0.0;                             ///< [N] commanded collective thrust T
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();  ///< [N m] commanded body torques
  /// The shared allocation of (thrust_newton, torque_B_Nm): the rotor speed commands the plant
  /// receives (allocation.omega_cmd_radps), the wrench they realise and each axis's share.
  allocation::Allocation allocation;
  /// [rad] the attitude setpoint (ZYX) the controller's attitude loop tracks, for the log.
  Eigen::Vector3d euler_cmd_rad = Eigen::Vector3d::Zero();
  /// False when the inputs were non-finite or the design failed: the command then repeats the
  /// last valid one (a hover trim before any).
  bool valid = true;
};

/// One named telemetry column of a controller: the name carries the unit (house style), e.g.
/// "mass_estimate_kg", "roll_u_r_Nm"; the log and the report pick columns up by name.
struct TelemetryColumn {
  std::string name;
  std::string description;  ///< one line
};

/// What summary.json says about a controller's design ("design": {...}).
struct DesignSummary {
  bool ok = true;           ///< the controller can fly (every part designed and verified)
  std::string reason;       ///< the first failing part and why; empty when ok
  std::string failed_part;  ///< the name of that part (e.g. a channel); empty when ok
  /// The design's figures beside "ok" and "reason" in summary.json (per part: gains, rates,
  /// certified bounds; what the controller was told about the vehicle).
  nlohmann::json details = nlohmann::json::object();
};

/// A flight controller. Built by its registry factory for one vehicle model, one set of design
/// values and one controller period; Update() is called once per period by the flight loop.
class FlightController {
 public:
  virtual ~FlightController() = default;
  FlightController(const FlightController&) = delete;
  FlightController& operator=(const FlightController&) = delete;

  /// [s] the period Update() is called at (fixed at construction).
  [[nodiscard]] double period_s() const { return period_s_; }

  /// One step: measurement and reference -> command. Advances the controller's state over
  /// period_s(). Never throws; never allocates.
  [[nodiscard]] virtual Command Update(const Measurement& measurement,
                                       const Reference& reference) = 0;
  /// Back to the state right after construction.
  virtual void Reset() = 0;

  /// The design summary (fixed at construction). A controller whose design failed (ok false)
  /// returns its fallback command with valid = false.
  [[nodiscard]] virtual const DesignSummary& design() const = 0;

  /// The controller's telemetry columns (fixed at construction; may be empty).
  [[nodiscard]] virtual const std::vector<TelemetryColumn>& telemetry_columns() const = 0;
  /// Writes the telemetry of the last Update() (the initial values before the first) into
  /// `values`, one per column of telemetry_columns(); `values.size()` must be that count.
  virtual void Telemetry(std::span<double> values) const = 0;

  /// What the controller checked about the flight so far, for summary.json's "flight_checks"
  /// (the ARC-LMI cascade: each channel's error against its certified bound (2.40)). Empty for a
  /// controller that checks nothing.
  [[nodiscard]] virtual nlohmann::json FlightChecks() const { return nlohmann::json::object(); }

 protected:
  /// Throws std::invalid_argument unless 0 < period_s < inf.
  explicit FlightController(double period_s);

 private:
  double period_s_;
};

/// The index of the telemetry column `name` of `controller`, if it has one.
[[nodiscard]] std::optional<std::size_t> FindTelemetryColumn(const FlightController& controller,
                                                             std::string_view name);

/// The name of the telemetry column with a controller's estimate of the vehicle's total mass
/// [kg], for the metrics that need one (a controller without it: those metrics are null).
inline constexpr std::string_view kMassEstimateColumn = "mass_estimate_kg";
/// The name of the telemetry column with the share [0, 1] of a controller's recent steps on
/// which it cut its horizontal demand to its tilt (or thrust) authority (the ARC-LMI cascade: a
/// first-order average over 5 s). A waypoint flight that ends unfinished after it reached
/// kBeyondAuthorityShare says so in its reason ("wind beyond the tilt authority at t = ...").
inline constexpr std::string_view kHorizontalLimitedShareColumn = "horizontal_limited_share";
/// [-] the share of kHorizontalLimitedShareColumn from which the vehicle is held at its limits.
inline constexpr double kBeyondAuthorityShare = 0.9;

}  // namespace arclmi::controllers
