// Regression: the ARC-LMI quadrotor turning its heading while banked against a strong wind.
// A survey at 8 m in a 2 m/s westerly with Dryden turbulence crashed (tilt > 90 deg) right after
// the turn at (N 0, E 6) for Dryden seeds 3, 8, 17 and 18: the yaw channel asked for more yaw
// torque than the rotors have, the per-rotor clamp (3.19) then pinned a diagonal pair at its
// limits and took the roll and pitch torque. The fix mixes yaw last
// (vehicle::MixToRotorSpeedsYawLast); each of these flights must now stay up and reach the
// waypoints it reached before the crash and beyond.
//
// Staying up is not enough to pin the fix: with a mixer that limits yaw on rotors 1-3 only
// (rotor 4 then clamped per rotor, as before the fix) these seeds still fly, but seeds 8, 17 and
// 18 lose 0.11-0.37 N m of roll or pitch torque in the turn. So the test also asks what matters
// of any allocator, whatever its algorithm: at the rotor limits roll and pitch torque are kept
// (thrust, roll and pitch alone are feasible all along these flights) and yaw is given up first.
#include <string>

#include <gtest/gtest.h>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {
namespace {

// /work/briefs/survey-drop.yaml of the report, with the Dryden seed as a parameter. The turbulence
// sampled at every step, as when these seeds crashed: sampled every 10 ms (the default) they are
// other realizations, and seeds 3, 8 and 18 no longer reach the rotor limits.
std::string SurveyDrop(int seed) {
  return R"(name: survey-drop
vehicle: iris
payload: {mass_kg: 0.3}
wind:
  constant: {speed_mps: 2.0, from_deg: 270}
  turbulence: {model: dryden, spec: mil-f-8785c, sample_period_s: 0, seed: )" +
         std::to_string(seed) + R"(}
  gusts:
    - {start_s: 30, end_s: 34, peak_ned_mps: [0, 0, 4], rise_s: 1, fall_s: 1}
controller:
  type: arc-lmi
  altitude: {gamma_c_m: 5}
  # The thesis's position laws (drag on the ground velocity, no wind estimate): with the wind
  # estimate these seeds no longer reach the rotor limits, the case this test is about.
  north: {wind_max_mps: 0}
  east: {wind_max_mps: 0}
waypoints:
  - {n_m: 0,  e_m: 0,  h_m: 8}
  - {n_m: 6,  e_m: 0,  h_m: 8}
  - {n_m: 6,  e_m: 6,  h_m: 8, hold_s: 4, action: release-payload, action_delay_s: 2}
  - {n_m: 0,  e_m: 6,  h_m: 8}
  - {n_m: 0,  e_m: 0,  h_m: 8, hold_s: 2}
start: {n_m: 0, e_m: 0, h_m: 10}
simulation: {duration_s: 60, plant_dt_s: 0.001, controller_rate_hz: 1000}
)";
}

TEST(BankedTurn, SurveyDropSeedsThatCrashedInTheTurnStayUp) {
  for (int seed : {3, 8, 17, 18}) {
    SCOPED_TRACE("Dryden seed " + std::to_string(seed));
    const config::MissionFile m =
        config::ReadMissionFile(config::YamlView::LoadString(SurveyDrop(seed), "survey-drop.yaml"));
    ASSERT_EQ(m.flights.size(), 1u);
    const FlightResult r = FlyMission(m.flights[0]);
    EXPECT_EQ(r.metrics.status, FlightStatus::kOk) << r.metrics.reason;
    // Every waypoint reached, including the one after the turn (the crash came 1-3 s after
    // waypoint 3; the 60 s budget may end during the final hold in strong turbulence).
    EXPECT_EQ(r.metrics.waypoints_reached, 5u) << r.metrics.reason;
    // Bounded attitude and tracking: well below the 45 deg tilt command limit plus margin, and
    // the 0.25 m reach radius plus the turbulence excursions the other seeds show (<= 0.26 m).
    constexpr double kMaxTiltDeg = 60.0;        // [deg] the crashes went past 90
    constexpr double kMaxPositionErrorM = 0.5;  // [m] the crashes reached 2.2-3 m first
    EXPECT_LT(r.metrics.max_tilt_deg, kMaxTiltDeg);
    EXPECT_LT(r.metrics.max_position_error_m, kMaxPositionErrorM);
    // The rotors did reach their limits (the case of interest), and the allocation kept roll
    // and pitch there: what the rotor commands realise equals what the channels asked for.
    EXPECT_GT(r.metrics.rotor_saturation_fraction, 0.0);
    constexpr double kTorqueTol = 1e-9;  // [N m] sqrt and back on Omega^2 ~ 1e5 rad^2/s^2
    EXPECT_LT(r.metrics.max_roll_pitch_torque_shortfall_nm, kTorqueTol)
        << "the allocation gave up roll or pitch torque at the rotor limits instead of yaw";
  }
}

}  // namespace
}  // namespace arclmi::scenario
