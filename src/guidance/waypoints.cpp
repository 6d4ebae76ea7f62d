#include "arclmi/guidance/waypoints.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace arclmi::guidance {
namespace {

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

[[noreturn]] void FailField(const std::string& field, double value, const std::string& unit,
                            const std::string& allowed) {
  std::ostringstream msg;
  msg << field << " = " << value << " " << unit << ": allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

}  // namespace

std::string WaypointActionName(WaypointAction action) {
  return action == WaypointAction::kReleasePayload ? "release-payload" : "none";
}

std::string GuidanceEventName(GuidanceEvent::Kind kind) {
  switch (kind) {
    case GuidanceEvent::Kind::kReached:
      return "reached";
    case GuidanceEvent::Kind::kHoldDone:
      return "hold-done";
    case GuidanceEvent::Kind::kAction:
      return "action";
    case GuidanceEvent::Kind::kComplete:
      return "complete";
  }
  return "unknown";
}

void GuidanceConfig::Validate() const {
  trajectory.Validate();
  if (!std::isfinite(heading_a_per_s) || heading_a_per_s <= 0.0)
    FailField("guidance.heading_a_per_s", heading_a_per_s, "1/s", "(0, inf)");
  if (!std::isfinite(reached_radius_m) || reached_radius_m <= 0.0)
    FailField("guidance.reached_radius_m", reached_radius_m, "m", "(0, inf)");
  if (!std::isfinite(heading_min_horizontal_m) || heading_min_horizontal_m < 0.0)
    FailField("guidance.heading_min_horizontal_m", heading_min_horizontal_m, "m", "[0, inf)");
}

WaypointGuidance::WaypointGuidance(const GuidanceConfig& config, std::vector<Waypoint> waypoints,
                                   double t0_s, const Eigen::Vector3d& p_N_m,
                                   const Eigen::Vector3d& v_N_mps, double psi0_rad)
    : config_(config), waypoints_(std::move(waypoints)) {
  config_.Validate();
  if (waypoints_.empty()) throw std::invalid_argument("waypoints: the list is empty (need >= 1)");
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const Waypoint& w = waypoints_[i];
    const std::string at = "waypoints[" + std::to_string(i) + "].";
    if (!std::isfinite(w.north_m)) FailField(at + "north_m", w.north_m, "m", "finite");
    if (!std::isfinite(w.east_m)) FailField(at + "east_m", w.east_m, "m", "finite");
    if (!std::isfinite(w.altitude_m)) FailField(at + "altitude_m", w.altitude_m, "m", "finite");
    if (!std::isfinite(w.hold_s) || w.hold_s < 0.0)
      FailField(at + "hold_s", w.hold_s, "s", "[0, inf)");
    if (!std::isfinite(w.action_delay_s) || w.action_delay_s < 0.0 || w.action_delay_s > w.hold_s)
      FailField(at + "action_delay_s", w.action_delay_s, "s",
                "[0, hold_s = " + std::to_string(w.hold_s) + "]");
  }
  if (!std::isfinite(t0_s) || !AllFinite(p_N_m) || !AllFinite(v_N_mps) || !std::isfinite(psi0_rad))
    throw std::invalid_argument(
        "WaypointGuidance: initial time, position, velocity and heading must be finite");
  heading_ = HeadingProfile(psi0_rad, 0.0, config_.heading_a_per_s);
  t_start_ = t0_s;
  Restart(t0_s, p_N_m, v_N_mps, Eigen::Vector3d::Zero(), /*turn=*/true);
  last_ = Evaluate(t0_s);
}

void WaypointGuidance::Restart(double t_s, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                               const Eigen::Vector3d& acc, bool turn) {
  const double psi_i = heading_.Evaluate(t_s - t_start_).psi_rad;  // keep psi_d continuous
  const Eigen::Vector3d target = waypoints_[index_].PositionNed();
  for (int i = 0; i < 3; ++i) {
    const double a = ChooseTrajectoryParameter(config_.trajectory, target[i] - p[i], v[i], acc[i]);
    axes_[i] = AxisTrajectory(p[i], v[i], target[i], a);
  }
  const Eigen::Vector3d d = target - p;
  heading_ = turn ? PlanHeading(psi_i, d.x(), d.y(), config_.heading_a_per_s,
                                config_.heading_min_horizontal_m)
                  : HeadingProfile(psi_i, 0.0, config_.heading_a_per_s);
  t_start_ = t_s;
}

Reference WaypointGuidance::Evaluate(double t_s) const {
  const double tau = t_s - t_start_;
  const double t = tau > 0.0 ? tau : 0.0;  // as Evaluate(tau) clamps
  // exp(-a t) once per distinct a: in fixed mode the three axes and the heading share it.
  double last_a = std::numeric_limits<double>::quiet_NaN(), last_decay = 0.0;
  auto decay = [&](double a) {
    if (!(a == last_a)) {
      last_a = a;
      last_decay = std::exp(-a * t);
    }
    return last_decay;
  };
  Reference r;
  for (int i = 0; i < 3; ++i) {
    const AxisSample s = axes_[i].EvaluateWithDecay(t, decay(axes_[i].a_per_s()));
    r.p_d_N_m[i] = s.x;
    r.v_d_N_mps[i] = s.x_dot;
    r.a_d_N_mps2[i] = s.x_ddot;
  }
  const HeadingSample h = heading_.EvaluateWithDecay(decay(heading_.a_per_s()));
  r.psi_d_rad = h.psi_rad;
  r.psi_dot_d_radps = h.psi_dot_radps;
  r.psi_ddot_d_radps2 = h.psi_ddot_radps2;
  return r;
}

Reference WaypointGuidance::Update(double t_s, const Eigen::Vector3d& p_N_m,
                                   const Eigen::Vector3d& v_N_mps, std::size_t* new_events) {
  return Update(t_s, p_N_m, v_N_mps, last_.a_d_N_mps2, new_events);
}

void WaypointGuidance::PushEvent(GuidanceEvent::Kind kind, double t_s, double error_m) {
  GuidanceEvent e;
  e.kind = kind;
  e.t_s = t_s;
  e.waypoint = index_;
  e.error_before_restart_m = error_m;
  if (kind == GuidanceEvent::Kind::kAction) e.action = waypoints_[index_].action;
  events_.push_back(e);
}

// Reached: restart from the actual state towards the same waypoint, and hold there.
void WaypointGuidance::StartHoldIfReached(double t_s, const Eigen::Vector3d& p_N_m,
                                          const Eigen::Vector3d& v_N_mps,
                                          const Eigen::Vector3d& acc_N_mps2) {
  const Waypoint& w = waypoints_[index_];
  if ((w.PositionNed() - p_N_m).norm() > config_.reached_radius_m) return;
  PushEvent(GuidanceEvent::Kind::kReached, t_s, (Evaluate(t_s).p_d_N_m - p_N_m).norm());
  hold_start_s_ = t_s;
  action_done_ = false;
  holding_ = true;
  Restart(t_s, p_N_m, v_N_mps, acc_N_mps2, /*turn=*/false);
}

// While holding: the waypoint's action when due; at the end of the hold the next waypoint (a
// restart from the actual state, turning to its heading), or completion after the last.
void WaypointGuidance::ContinueHold(double t_s, const Eigen::Vector3d& p_N_m,
                                    const Eigen::Vector3d& v_N_mps,
                                    const Eigen::Vector3d& acc_N_mps2) {
  constexpr double kNoError = std::numeric_limits<double>::quiet_NaN();
  const Waypoint& w = waypoints_[index_];
  if (w.action != WaypointAction::kNone && !action_done_ &&
      t_s >= hold_start_s_ + w.action_delay_s) {
    action_done_ = true;
    PushEvent(GuidanceEvent::Kind::kAction, t_s, kNoError);
  }
  if (t_s < hold_start_s_ + w.hold_s) return;
  const bool last = index_ + 1 >= waypoints_.size();
  if (t_s > hold_start_s_) {
    PushEvent(GuidanceEvent::Kind::kHoldDone, t_s,
              last ? kNoError : (Evaluate(t_s).p_d_N_m - p_N_m).norm());
  }
  holding_ = false;
  if (last) {
    completed_ = true;
    PushEvent(GuidanceEvent::Kind::kComplete, t_s, kNoError);
    return;
  }
  ++index_;
  action_done_ = false;
  Restart(t_s, p_N_m, v_N_mps, acc_N_mps2, /*turn=*/true);
}

Reference WaypointGuidance::Update(double t_s, const Eigen::Vector3d& p_N_m,
                                   const Eigen::Vector3d& v_N_mps,
                                   const Eigen::Vector3d& a_estimate_N_mps2,
                                   std::size_t* new_events) {
  const std::size_t events_before = events_.size();
  auto finish = [&](const Reference& r) {
    if (new_events != nullptr) *new_events = events_.size() - events_before;
    last_ = r;
    return r;
  };
  if (!std::isfinite(t_s)) return finish(last_);
  if (!AllFinite(p_N_m) || !AllFinite(v_N_mps)) return finish(Evaluate(t_s));
  const Eigen::Vector3d acc =
      AllFinite(a_estimate_N_mps2) ? a_estimate_N_mps2 : Eigen::Vector3d::Zero();
  if (!completed_ && !holding_) StartHoldIfReached(t_s, p_N_m, v_N_mps, acc);
  if (!completed_ && holding_) ContinueHold(t_s, p_N_m, v_N_mps, acc);
  return finish(Evaluate(t_s));
}

Reference SinusoidalAltitudeReference::Evaluate(double t_s) const {
  Reference r;
  const double s = std::sin(omega_radps * t_s);
  const double c = std::cos(omega_radps * t_s);
  r.p_d_N_m = {north_m, east_m, -(mean_altitude_m + amplitude_m * s)};
  r.v_d_N_mps = {0.0, 0.0, -amplitude_m * omega_radps * c};
  r.a_d_N_mps2 = {0.0, 0.0, amplitude_m * omega_radps * omega_radps * s};
  r.psi_d_rad = psi_rad;
  return r;
}

}  // namespace arclmi::guidance
