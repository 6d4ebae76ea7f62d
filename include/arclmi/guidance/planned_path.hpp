#pragma once
/// @file
/// The planned path of a waypoint mission: straight segments from the start to waypoint 0 and
/// from each waypoint to the next. The trajectory generator restarts from the vehicle's actual
/// position at every waypoint, which zeroes the tracking error ||p_d - p|| and flatters a slow
/// controller; the plan does not move, so the distance to it is a measure no restart can reset.
/// Pure, no I/O.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "arclmi/guidance/waypoints.hpp"

namespace arclmi::guidance {

/// [m] the distance from p to the segment [a, b] (to a when a = b).
[[nodiscard]] double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b);

class PlannedPath {
 public:
  PlannedPath() = default;
  /// The path from start_N_m [m] through the waypoints in order (NED).
  PlannedPath(const Eigen::Vector3d& start_N_m, const std::vector<Waypoint>& waypoints);

  /// [m] the cross-track distance from p to the planned path near waypoint `active`: the nearer
  /// of its leg (from the previous waypoint, the start for waypoint 0, to it) and the leg before
  /// (which ends where this one starts), flying towards it, holding at it and, for the last,
  /// once the mission is complete. A vehicle on the line short of a waypoint when it is
  /// "reached" (within the reached radius) is on the path, so the radius sets no floor; an
  /// overshoot past the waypoint or a drift during the hold counts. `active` past the last
  /// waypoint is read as the last.
  [[nodiscard]] double Distance(const Eigen::Vector3d& p_N_m, std::size_t active) const;
  /// [m] the same for the active waypoint of a sequencer.
  [[nodiscard]] double Distance(const Eigen::Vector3d& p_N_m,
                                const WaypointGuidance& guidance) const {
    return Distance(p_N_m, guidance.active_waypoint());
  }

 private:
  std::vector<Eigen::Vector3d> points_;  ///< the start, then the waypoints
};

}  // namespace arclmi::guidance
