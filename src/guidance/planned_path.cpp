// The planned path of a waypoint mission and the distance to its active leg.

#include "arclmi/guidance/planned_path.hpp"

#include <algorithm>

namespace arclmi::guidance {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len_sq = ab.squaredNorm();
  const double s = len_sq > 0.0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

PlannedPath::PlannedPath(const Eigen::Vector3d& start, const std::vector<Waypoint>& waypoints) {
  points_.reserve(waypoints.size() + 1);
  points_.push_back(start);
  for (const Waypoint& w : waypoints) points_.push_back(w.PositionNed());
}

double PlannedPath::Distance(const Eigen::Vector3d& p, std::size_t active) const {
  if (points_.size() < 2) return points_.empty() ? 0.0 : (p - points_.front()).norm();
  const std::size_t end = std::min(active + 1, points_.size() - 1);  // points_[0] is the start
  const double leg = DistanceToSegment(p, points_[end - 1], points_[end]);
  return end >= 2 ? std::min(leg, DistanceToSegment(p, points_[end - 2], points_[end - 1])) : leg;
}

}  // namespace arclmi::guidance
