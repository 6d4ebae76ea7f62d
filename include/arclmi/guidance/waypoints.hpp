#pragma once
/// @file
/// Waypoint sequencing: the trajectory generator (3.81)-(3.85) on each axis plus the heading of
/// Algorithm 1, restarted whenever a waypoint is reached (thesis Section 3.2.4: "the time
/// variable t is re-initialized upon reaching each successive waypoint").
///
/// Definitions (the thesis leaves them open, errata section 3):
/// - A waypoint is **reached** when the vehicle's actual position is within
///   `reached_radius_m` (3-D Euclidean distance, default 0.25 m as in the design notes) of it.
///   Because (3.81) covers only 96 % of a move at t = 5/a (errata 21), the radius sets the timing.
/// - On reaching a waypoint with a hold time the generator restarts from the ACTUAL position and
///   velocity towards the same waypoint and stays there for `hold_s`; after the hold (or at once
///   without one) it restarts from the actual state towards the next waypoint. Each restart
///   makes the tracking error zero, so the error just before it is recorded in the event (trap 6
///   of the design notes): metrics must include it.
/// - An action (e.g. releasing the payload) fires `action_delay_s` after arrival, inside the hold.
/// - After the last waypoint (and its hold) the mission is complete and the reference keeps
///   holding the last waypoint.
/// - xddot_i for the optimisation (3.85) is the caller's acceleration estimate; the overload
///   without one uses the previous desired acceleration (the vehicle tracks it closely).

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arclmi/guidance/heading.hpp"
#include "arclmi/guidance/reference.hpp"
#include "arclmi/guidance/trajectory.hpp"

namespace arclmi::guidance {

/// What a waypoint asks for on arrival.
enum class WaypointAction {
  kNone,
  kReleasePayload,  ///< the mission releases the payload (Table 3.2 change of the plant)
};

/// "none" or "release-payload".
[[nodiscard]] std::string WaypointActionName(WaypointAction action);

/// A waypoint in north, east and altitude (h = -D).
struct Waypoint {
  double north_m = 0.0;     ///< [m] N
  double east_m = 0.0;      ///< [m] E
  double altitude_m = 0.0;  ///< [m] h = -D
  double hold_s = 0.0;      ///< [s] time to stay after arrival
  WaypointAction action = WaypointAction::kNone;
  double action_delay_s = 0.0;  ///< [s] action time after arrival, in [0, hold_s]

  /// [m] the waypoint as a NED position.
  [[nodiscard]] Eigen::Vector3d PositionNed() const { return {north_m, east_m, -altitude_m}; }
};

/// Configuration of the sequencer.
struct GuidanceConfig {
  TrajectoryParameterConfig trajectory;  ///< how a of (3.81) is chosen
  double heading_a_per_s = 0.5;          ///< [1/s] a of Algorithm 1 (max turn rate pi a)
  double reached_radius_m = 0.25;        ///< [m] the "reached" radius (see file comment)
  /// [m] segments shorter than this horizontally hold the heading (errata 20)
  double heading_min_horizontal_m = 0.5;
  /// Throws std::invalid_argument naming the field, value, allowed range and unit.
  void Validate() const;
};

/// Something that happened to the sequence at one step.
struct GuidanceEvent {
  enum class Kind {
    kReached,   ///< the waypoint came within the radius (restart follows)
    kHoldDone,  ///< the hold time ended (restart towards the next waypoint follows)
    kAction,    ///< the waypoint's action fired
    kComplete,  ///< every waypoint reached and held
  };
  Kind kind = Kind::kReached;
  double t_s = 0.0;                               ///< [s] when
  std::size_t waypoint = 0;                       ///< index of the waypoint concerned
  WaypointAction action = WaypointAction::kNone;  ///< for kAction
  /// [m] ||p_d - p|| of the reference in force just before a restart (NaN if none followed)
  double error_before_restart_m = 0.0;
};

/// "reached", "hold-done", "action" or "complete".
[[nodiscard]] std::string GuidanceEventName(GuidanceEvent::Kind kind);

/// The waypoint sequencer. Deterministic, no I/O; Update never throws.
class WaypointGuidance {
 public:
  /// Starts the generator at t0_s from the given state towards waypoint 0 with heading psi0_rad.
  /// Throws std::invalid_argument for a bad config, an empty list, a waypoint with a negative or
  /// non-finite field or an action delay outside [0, hold_s], or a non-finite initial state.
  WaypointGuidance(const GuidanceConfig& config, std::vector<Waypoint> waypoints, double t0_s,
                   const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps, double psi0_rad);

  /// Advances the sequence to time t_s given the measured position and velocity in N and an
  /// acceleration estimate for (3.85); returns the reference at t_s. New events are appended
  /// to events(); their count is returned through new_events if not null. A non-finite
  /// measurement never restarts anything (the previous reference continues).
  Reference Update(double t_s, const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                   const Eigen::Vector3d& a_estimate_N_mps2, std::size_t* new_events = nullptr);
  /// As above with the previous desired acceleration as the estimate.
  Reference Update(double t_s, const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                   std::size_t* new_events = nullptr);

  /// The reference at t_s of the segment in force (no sequencing).
  [[nodiscard]] Reference Evaluate(double t_s) const;

  [[nodiscard]] bool completed() const { return completed_; }
  /// Index of the waypoint being flown to or held at.
  [[nodiscard]] std::size_t active_waypoint() const { return index_; }
  [[nodiscard]] bool holding() const { return holding_; }
  [[nodiscard]] const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  [[nodiscard]] const std::vector<GuidanceEvent>& events() const { return events_; }
  /// [s] time of the last (re)start of the generator.
  [[nodiscard]] double segment_start_s() const { return t_start_; }
  /// The per-axis generators in force (N, E, D).
  [[nodiscard]] const AxisTrajectory& axis(int i) const { return axes_[i]; }
  [[nodiscard]] const HeadingProfile& heading() const { return heading_; }

 private:
  void PushEvent(GuidanceEvent::Kind kind, double t_s, double error_m);
  void StartHoldIfReached(double t_s, const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                          const Eigen::Vector3d& acc_N_mps2);
  void ContinueHold(double t_s, const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                    const Eigen::Vector3d& acc_N_mps2);
  void Restart(double t_s, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
               const Eigen::Vector3d& acc, bool turn);

  GuidanceConfig config_;
  std::vector<Waypoint> waypoints_;
  std::vector<GuidanceEvent> events_;
  AxisTrajectory axes_[3];
  HeadingProfile heading_;
  double t_start_ = 0.0;
  double hold_start_s_ = 0.0;
  std::size_t index_ = 0;
  bool holding_ = false;
  bool action_done_ = false;
  bool completed_ = false;
  Reference last_;
};

/// The reference of the controller comparison (Figures 3.16-3.17): hold (N, E) and heading,
/// h_d(t) = h0 + A sin(omega t). Pure function of time.
struct SinusoidalAltitudeReference {
  double north_m = 0.0;           ///< [m]
  double east_m = 0.0;            ///< [m]
  double mean_altitude_m = 10.0;  ///< [m] h0
  double amplitude_m = 1.0;       ///< [m] A
  double omega_radps = 0.5;       ///< [rad/s] omega
  double psi_rad = 0.0;           ///< [rad] held heading
  [[nodiscard]] Reference Evaluate(double t_s) const;
};

}  // namespace arclmi::guidance
