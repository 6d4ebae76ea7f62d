// Tests of waypoint sequencing: restarts from the actual state, holds, actions, completion.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arclmi/guidance/waypoints.hpp"

namespace arclmi::guidance {
namespace {

constexpr double kExactTol = 1e-12;
using Kind = GuidanceEvent::Kind;

std::vector<Waypoint> TwoWaypoints() {
  Waypoint w0{5.0, 0.0, 10.0};
  Waypoint w1{5.0,
              5.0,
              10.0,
              /*hold_s=*/2.0,
              WaypointAction::kReleasePayload,
              /*action_delay_s=*/1.0};
  return {w0, w1};
}

TEST(WaypointGuidance, StartsFromTheInitialStateTowardsTheFirstWaypoint) {
  const Eigen::Vector3d p0(0, 0, -10), v0(0.2, 0, -0.1);
  WaypointGuidance g(GuidanceConfig{}, TwoWaypoints(), 3.0, p0, v0, 0.4);
  const Reference r = g.Evaluate(3.0);
  EXPECT_TRUE(r.p_d_N_m.isApprox(p0, kExactTol));
  EXPECT_TRUE(r.v_d_N_mps.isApprox(v0, kExactTol));
  // Towards (5, 0, -10): heading turns from 0.4 rad to north.
  EXPECT_NEAR(g.heading().dpsi_rad(), -0.4, kExactTol);
  EXPECT_NEAR(g.Evaluate(1e3).p_d_N_m.x(), 5.0, 1e-9);
  EXPECT_NEAR(g.Evaluate(1e3).p_d_N_m.z(), -10.0, 1e-9);
}

TEST(WaypointGuidance, SequencesRestartsHoldsActionsAndCompletion) {
  GuidanceConfig config;
  WaypointGuidance g(config, TwoWaypoints(), 0.0, {0, 0, -10}, {0, 0, 0}, 0.0);

  // Far from waypoint 0: nothing happens, the reference is (3.81) from the start.
  std::size_t n = 99;
  Reference r = g.Update(1.0, {1, 0, -10}, {0.5, 0, 0}, &n);
  EXPECT_EQ(n, 0u);
  EXPECT_NEAR(r.p_d_N_m.x(), AxisTrajectory(0, 0, 5, 0.5).Evaluate(1.0).x, kExactTol);

  // Within 0.25 m of waypoint 0 (0.141 m): reached, the error before the restart is recorded,
  // and the generator restarts from the ACTUAL position and velocity towards waypoint 1.
  const Eigen::Vector3d p(4.9, 0.1, -10.0), v(0.3, -0.05, 0.02);
  const double expected_error =
      (Eigen::Vector3d(AxisTrajectory(0, 0, 5, 0.5).Evaluate(8.0).x, 0, -10) - p).norm();
  r = g.Update(8.0, p, v, &n);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(g.events().back().kind, Kind::kReached);
  EXPECT_EQ(g.events().back().waypoint, 0u);
  EXPECT_NEAR(g.events().back().error_before_restart_m, expected_error, kExactTol);
  EXPECT_EQ(g.active_waypoint(), 1u);
  EXPECT_TRUE(r.p_d_N_m.isApprox(p, kExactTol));
  EXPECT_TRUE(r.v_d_N_mps.isApprox(v, kExactTol));
  EXPECT_DOUBLE_EQ(g.segment_start_s(), 8.0);
  EXPECT_NEAR(g.heading().dpsi_rad(), std::atan2(4.9, 0.1), kExactTol);  // towards (5, 5)
  EXPECT_NEAR(g.axis(1).x_f(), 5.0, kExactTol);

  // Reaching waypoint 1 (hold 2 s, release 1 s after arrival): restart towards the same point.
  const Eigen::Vector3d p1(5.1, 4.95, -10.05), v1(0.01, 0.1, 0.0);
  r = g.Update(20.0, p1, v1, &n);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(g.events().back().kind, Kind::kReached);
  EXPECT_TRUE(g.holding());
  EXPECT_TRUE(r.p_d_N_m.isApprox(p1, kExactTol));
  EXPECT_NEAR(g.heading().dpsi_rad(), 0.0, kExactTol);  // holding keeps the heading
  r = g.Update(20.5, p1, v1, &n);
  EXPECT_EQ(n, 0u);
  r = g.Update(21.0, p1, v1, &n);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(g.events().back().kind, Kind::kAction);
  EXPECT_EQ(g.events().back().action, WaypointAction::kReleasePayload);
  EXPECT_FALSE(g.completed());
  r = g.Update(22.0, p1, v1, &n);
  EXPECT_EQ(n, 2u);  // hold done, complete
  EXPECT_TRUE(g.completed());
  EXPECT_EQ(g.events().back().kind, Kind::kComplete);
  // Afterwards the reference keeps holding the last waypoint and nothing else happens.
  r = g.Update(200.0, {5, 5, -10}, {0, 0, 0}, &n);
  EXPECT_EQ(n, 0u);
  EXPECT_NEAR((r.p_d_N_m - Eigen::Vector3d(5, 5, -10)).norm(), 0.0, 1e-9);
}

TEST(WaypointGuidance, VerticalSegmentHoldsHeading) {
  std::vector<Waypoint> wps{{10, 0, 10}, {10, 0, 5}};
  WaypointGuidance g(GuidanceConfig{}, wps, 0.0, {10, 0, -10}, {0, 0, 0}, 0.3);
  g.Update(0.0, {10, 0, -10}, {0, 0, 0});  // reached at once: restart towards (10, 0, 5)
  ASSERT_EQ(g.active_waypoint(), 1u);
  EXPECT_DOUBLE_EQ(g.heading().dpsi_rad(), 0.0);
  EXPECT_NEAR(g.Evaluate(30.0).psi_d_rad, 0.3, kExactTol);
}

TEST(WaypointGuidance, OptimalModeChoosesEachAxisBy385) {
  GuidanceConfig config;
  config.trajectory.mode = ParameterMode::kOptimal;
  config.trajectory.a_min_per_s = 0.1;
  config.trajectory.a_max_per_s = 1.0;
  std::vector<Waypoint> wps{{0, 0, 10}, {5, 0, 10}};
  WaypointGuidance g(config, wps, 0.0, {0, 0, -10}, {0, 0, 0}, 0.0);
  // Restart at waypoint 0 with velocity 0.5 m/s north and acceleration estimate 1 m/s^2 north.
  g.Update(1.0, {0.1, 0, -10}, {0.5, 0, 0}, {1.0, 0, 0});
  ASSERT_EQ(g.active_waypoint(), 1u);
  const double d = 5.0 - 0.1;
  EXPECT_NEAR(g.axis(0).a_per_s(), (0.5 + std::sqrt(0.25 + d * 1.0)) / d, 1e-12);
  EXPECT_NEAR(g.axis(0).InitialAcceleration(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.axis(1).a_per_s(), 0.1);  // no move, no velocity: lower bound
}

TEST(WaypointGuidance, NonFiniteMeasurementNeverRestarts) {
  WaypointGuidance g(GuidanceConfig{}, TwoWaypoints(), 0.0, {0, 0, -10}, {0, 0, 0}, 0.0);
  const double nan = std::nan("");
  std::size_t n = 9;
  const Reference r = g.Update(5.0, {nan, 0, -10}, {0, 0, 0}, &n);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(g.active_waypoint(), 0u);
  EXPECT_TRUE(r.p_d_N_m.allFinite());
  EXPECT_NEAR(r.p_d_N_m.x(), AxisTrajectory(0, 0, 5, 0.5).Evaluate(5.0).x, kExactTol);
}

TEST(WaypointGuidance, RejectsBadInput) {
  GuidanceConfig config;
  EXPECT_THROW(WaypointGuidance(config, {}, 0, {0, 0, 0}, {0, 0, 0}, 0), std::invalid_argument);
  Waypoint w{0, 0, 10, 1.0, WaypointAction::kReleasePayload, 2.0};  // delay beyond the hold
  EXPECT_THROW(WaypointGuidance(config, {w}, 0, {0, 0, 0}, {0, 0, 0}, 0), std::invalid_argument);
  config.reached_radius_m = 0.0;
  EXPECT_THROW(WaypointGuidance(config, TwoWaypoints(), 0, {0, 0, 0}, {0, 0, 0}, 0),
               std::invalid_argument);
}

TEST(SinusoidalAltitudeReference, DerivativesAreConsistent) {
  SinusoidalAltitudeReference s;  // h = 10 + sin(0.5 t)
  constexpr double kStep = 1e-5, kTol = 1e-8;
  EXPECT_NEAR(s.Evaluate(0).v_d_N_mps.z(), -0.5, kExactTol);  // hdot(0) = 0.5 m/s
  for (double t = 0.0; t < 30.0; t += 1.3) {
    const Reference r = s.Evaluate(t);
    EXPECT_NEAR(-r.p_d_N_m.z(), 10 + std::sin(0.5 * t), kExactTol);
    EXPECT_NEAR(
        r.v_d_N_mps.z(),
        (s.Evaluate(t + kStep).p_d_N_m.z() - s.Evaluate(t - kStep).p_d_N_m.z()) / (2 * kStep),
        kTol);
    EXPECT_NEAR(
        r.a_d_N_mps2.z(),
        (s.Evaluate(t + kStep).v_d_N_mps.z() - s.Evaluate(t - kStep).v_d_N_mps.z()) / (2 * kStep),
        kTol);
  }
}

}  // namespace
}  // namespace arclmi::guidance
