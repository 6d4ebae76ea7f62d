// Tests of the planned path: the segment distance in closed form, the leg that counts at each
// stage of a mission, and that a restart of the trajectory generator does not reset it.
#include <gtest/gtest.h>

#include <cmath>

#include "arclmi/guidance/planned_path.hpp"
#include "arclmi/guidance/waypoints.hpp"

namespace arclmi::guidance {
namespace {

TEST(DistanceToSegment, PerpendicularInsideAndToTheEndsOutside) {
  const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector3d(3, 4, 0), a, b), 4.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector3d(-3, 4, 0), a, b), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector3d(13, 0, -4), a, b), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector3d(1, 2, 2), a, a), 3.0);
}

TEST(PlannedPath, TheLegBeingFlownCounts) {
  Waypoint w0{.north_m = 10.0, .east_m = 0.0, .altitude_m = 10.0, .hold_s = 2.0};
  Waypoint w1{.north_m = 10.0, .east_m = 10.0, .altitude_m = 10.0};
  const PlannedPath path(Eigen::Vector3d(0, 0, -10), {w0, w1});
  const Eigen::Vector3d p(5.0, 1.0, -10.0);
  EXPECT_DOUBLE_EQ(path.Distance(p, 0), 1.0);                                 // start -> w0
  EXPECT_DOUBLE_EQ(path.Distance(Eigen::Vector3d(12, 0, -10), 0), 2.0);       // past w0: to w0
  EXPECT_DOUBLE_EQ(path.Distance(Eigen::Vector3d(9, 5, -10), 1), 1.0);        // w0 -> w1
  // Towards w1 but still short of w0 on the first leg (w0 reached within its radius): on the
  // path, the nearer of the two legs.
  EXPECT_DOUBLE_EQ(path.Distance(Eigen::Vector3d(9.8, 0, -10), 1), 0.0);
  EXPECT_DOUBLE_EQ(path.Distance(Eigen::Vector3d(8, 3, -10), 1), 2.0);         // 3 from leg 0
  EXPECT_DOUBLE_EQ(path.Distance(Eigen::Vector3d(10, 13, -12), 7), std::hypot(3.0, 2.0));  // done
}

TEST(PlannedPath, ARestartOfTheGeneratorDoesNotResetIt) {
  // Off the path when the waypoint is "reached" (within 0.25 m, the generator restarts at the
  // actual position and the tracking error drops to zero); the cross-track distance does not.
  GuidanceConfig cfg;
  Waypoint w0{.north_m = 10.0, .east_m = 0.0, .altitude_m = 10.0, .hold_s = 5.0};
  Waypoint w1{.north_m = 20.0, .east_m = 0.0, .altitude_m = 10.0};
  const Eigen::Vector3d start(0, 0, -10);
  WaypointGuidance g(cfg, {w0, w1}, 0.0, start, Eigen::Vector3d::Zero(), 0.0);
  const PlannedPath path(start, {w0, w1});
  const Eigen::Vector3d p(9.9, 0.2, -10.0);  // 0.22 m from w0
  const Reference r = g.Update(1.0, p, Eigen::Vector3d::Zero());
  ASSERT_TRUE(g.holding());
  EXPECT_LT((r.p_d_N_m - p).norm(), 1e-12);                       // the tracking error was reset
  EXPECT_NEAR(path.Distance(p, g), 0.2, 1e-12);                   // the plan's was not
  // Short of the waypoint on the line: no floor from the reached radius.
  EXPECT_NEAR(path.Distance(Eigen::Vector3d(9.8, 0.0, -10.0), g), 0.0, 1e-12);
}

}  // namespace
}  // namespace arclmi::guidance
