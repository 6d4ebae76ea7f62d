// The autopilot across its flight envelope: flights that flipped over inside the vehicle's
// authority (docs/autopilot.md "Flight envelope"). Each mission is a shipped scenario with one
// value changed; each of these flights crashed (tilt past 90 deg) with the per-rotor clamp the
// sequential desaturation replaced, because every rotor pinned at its upper limit and the
// realised pitch torque was a fixed nose-down one whatever the controller asked.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {
namespace {

std::string Scenario(const std::string& name) {
  std::ifstream in(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` with `from` (which must occur) replaced by `to`.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::vector<FlightResult> Fly(const std::string& yaml) {
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(yaml, "envelope.yaml"));
  std::vector<FlightResult> results;
  for (const FlightConfig& f : m.flights) results.push_back(FlyMission(f));
  return results;
}

// The building inspection's 7 m/s downward gust: the altitude law asked for up to 1400 N (the
// rotors give 39 N) and the pitch went from -0.3 to -88 deg in 0.6 s on Dryden seeds 75, 97,
// 130 and 171 (of 1..200). Now the attitude holds well inside the 45 deg tilt command limit.
// The turbulence sampled at every step, as when they flipped (10 ms, the default, gives other
// realizations: docs/wind.md).
TEST(Envelope, InspectionGustSeedsThatFlippedStayUp) {
  const std::string base = Scenario("building-inspection.yaml");
  for (int seed : {75, 97, 130, 171}) {
    SCOPED_TRACE("Dryden seed " + std::to_string(seed));
    const std::vector<FlightResult> r =
        Fly(Replaced(base, "seed: 42}",
                     "seed: " + std::to_string(seed) + ", sample_period_s: 0}"));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].metrics.status, FlightStatus::kOk) << r[0].metrics.reason;
    EXPECT_LT(r[0].metrics.max_tilt_deg, 50.0);
    EXPECT_LT(r[0].metrics.max_position_error_m, 0.3);
  }
}

// The controller comparison with a 9 m/s gust instead of 7: ARC-LMI flipped at 10.3 s while the
// direct adaptive controller and the DRC flew through. Now all three fly through.
TEST(Envelope, NineMetrePerSecondGustFlownByEveryController) {
  const std::vector<FlightResult> r = Fly(
      Replaced(Scenario("controller-comparison.yaml"), "peak_ned_mps: [0, 0, 7]",
               "peak_ned_mps: [0, 0, 9]"));
  ASSERT_EQ(r.size(), 3u);
  for (const FlightResult& f : r) {
    EXPECT_EQ(f.metrics.status, FlightStatus::kOk) << f.metrics.reason;
    EXPECT_LT(f.metrics.max_tilt_deg, 20.0);
  }
  EXPECT_LT(r[0].metrics.max_altitude_error_gust_m, 0.15);  // arc-lmi: 0.070 m measured
}

// Package delivery with a 1.9 kg payload (3.18 kg in all, hover at 0.89 of the rotor speed
// limit): it flipped at 0.64 s. Now it completes the mission.
TEST(Envelope, HeavyPayloadTheRotorsCanLiftIsFlown) {
  const std::vector<FlightResult> r =
      Fly(Replaced(Scenario("package-delivery.yaml"), "mass_kg: 0.5", "mass_kg: 1.9"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].metrics.status, FlightStatus::kOk) << r[0].metrics.reason;
  EXPECT_EQ(r[0].metrics.waypoints_reached, 4u);
  EXPECT_LT(r[0].metrics.max_tilt_deg, 30.0);
  EXPECT_LT(r[0].metrics.max_position_error_m, 0.15);  // 0.086 m measured
}

/// The shipped delivery in a steady wind of `speed_mps` from `from_deg`, no turbulence.
std::string DeliveryInWind(double speed_mps, int from_deg) {
  return Replaced(Scenario("package-delivery.yaml"), "constant: {speed_mps: 1.0, from_deg: 315}",
                  "constant: {speed_mps: " + std::to_string(speed_mps) +
                      ", from_deg: " + std::to_string(from_deg) + "}");
}

/// One flight of `yaml` and its controller's last `column` of telemetry.
std::pair<FlightResult, double> FlyWithTelemetry(const std::string& yaml,
                                                 const std::string& column) {
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(yaml, "envelope.yaml"));
  EXPECT_EQ(m.flights.size(), 1u);
  const auto controller = MakeController(m.flights.at(0));
  FlightResult r = FlyMission(m.flights.at(0), *controller);
  const auto at = controllers::FindTelemetryColumn(*controller, column);
  EXPECT_TRUE(at.has_value()) << column;
  std::vector<double> values(controller->telemetry_columns().size());
  controller->Telemetry(values);
  return {std::move(r), at ? values[*at] : std::nan("")};
}

/// [m] the largest logged position error at t >= after_s.
double MaxErrorAfter(const FlightResult& r, double after_s) {
  const std::vector<double> t = r.log.Column("t_s"), e = r.log.Column("position_error_m");
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= after_s) worst = std::max(worst, e[i]);
  }
  return worst;
}

// A steady wind with the 0.5 kg package, no turbulence, from directions the sweeps do not fly
// (they fly multiples of 45 deg). The drag was taken on the ground velocity, so the steady wind
// was left to the robust term: after the first 10 s 0.168 / 0.138 / 0.148 m at 4 m/s from 20 /
// 160 / 250 deg, 0.241 / 0.260 m at 6 m/s from 160 / 250 deg, 0.459 m at 7 m/s from 160 deg.
// With the wind adapted in the position laws (docs/autopilot.md "Wind in the model") the
// steady wind leaves no steady error: 0.018 / 0.022 / 0.024, 0.020 / 0.024 and 0.141 m (7 m/s
// still limit-cycles). The first 10 s hold the start (level, hovering, the full wind blowing,
// the wind estimate at 0): not judged here.
TEST(Envelope, SteadyWindLeavesNoSteadyErrorAfterTheStart) {
  struct Case {
    double speed_mps;
    int from_deg;
    double max_error_after_10s_m;
  };
  for (const Case& c : {Case{4.0, 20, 0.05}, Case{4.0, 160, 0.05}, Case{4.0, 250, 0.05},
                        Case{6.0, 160, 0.05}, Case{6.0, 250, 0.05}, Case{7.0, 160, 0.3}}) {
    SCOPED_TRACE(std::to_string(c.speed_mps) + " m/s from " + std::to_string(c.from_deg));
    const std::vector<FlightResult> r = Fly(DeliveryInWind(c.speed_mps, c.from_deg));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].metrics.status, FlightStatus::kOk) << r[0].metrics.reason;
    EXPECT_TRUE(r[0].metrics.completed) << r[0].metrics.reason;
    EXPECT_LT(MaxErrorAfter(r[0], 10.0), c.max_error_after_10s_m);
  }
}

// The shipped delivery (1 m/s from the north-west) in light Dryden turbulence (MIL-F-8785C
// defaults), seeds 54 and 59 (the sweeps fly 1-50): 0.114 and 0.118 m with the drag on the
// ground velocity (23 of seeds 1-50 above 0.10 m), 0.054 and 0.038 m with the wind adapted
// (0 of 1-50 above 0.10 m). Sampled at every step, as these figures were measured.
TEST(Envelope, DeliveryInLightTurbulenceWithinATenthOfAMetre) {
  for (int seed : {54, 59}) {
    SCOPED_TRACE("Dryden seed " + std::to_string(seed));
    const std::vector<FlightResult> r = Fly(Replaced(
        Scenario("package-delivery.yaml"), "constant: {speed_mps: 1.0, from_deg: 315}",
        "constant: {speed_mps: 1.0, from_deg: 315}\n  turbulence: {model: dryden, "
        "sample_period_s: 0, seed: " +
            std::to_string(seed) + "}"));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].metrics.status, FlightStatus::kOk) << r[0].metrics.reason;
    EXPECT_TRUE(r[0].metrics.completed) << r[0].metrics.reason;
    EXPECT_LT(r[0].metrics.max_position_error_m, 0.10);
  }
}

// A 7 m/s crosswind with the 0.5 kg package (35 deg of tilt holds station): the tilt went past
// 90 deg at 9.7 s (the per-angle clip of (3.79) let the tilt reach 60 deg and turned the force;
// the estimates adapted on torque and thrust never delivered). Now the tilt cap is on the total
// tilt, direction kept, and it flies to the end (unfinished: the steady offset exceeds the
// reached radius until the wind is in the model).
TEST(Envelope, SevenMetrePerSecondCrosswindDoesNotFlip) {
  const auto [r, share] = FlyWithTelemetry(DeliveryInWind(7.0, 90), "horizontal_limited_share");
  EXPECT_EQ(r.metrics.status, FlightStatus::kOk) << r.metrics.reason;
  // 55.2 deg measured without the wind estimate, 63.3 with it: the limit cycle below.
  EXPECT_LT(r.metrics.max_tilt_deg, 66.0);
  EXPECT_LT(r.metrics.max_altitude_error_m, 0.5);    // 0.27 m
  EXPECT_LT(r.metrics.max_position_error_m, 3.0);    // 1.95 m
  // The outer loop limit-cycles at this wind (the steady wind is left to the robust term):
  // it is held at its limits 77 % of the time, against > 90 % beyond the authority (below).
  EXPECT_LT(share, 0.9);
}

// Beyond the tilt authority (10 m/s needs 49 deg with the package, bare 56 deg; the cap is 45)
// the vehicle keeps its attitude and altitude and drifts downwind; at 8 m/s (inside it, just)
// it lost its altitude to the ground at 18.2 s: the altitude law now comes first at the thrust
// limit.
TEST(Envelope, BeyondTheTiltAuthorityAltitudeIsHeldAndTheVehicleDrifts) {
  {
    const auto [r, share] =
        FlyWithTelemetry(DeliveryInWind(8.0, 90), "horizontal_limited_share");
    EXPECT_EQ(r.metrics.status, FlightStatus::kOk) << r.metrics.reason;
    EXPECT_LT(r.metrics.max_altitude_error_m, 0.5);  // 0.22 m measured
    EXPECT_LT(r.metrics.max_tilt_deg, 60.0);         // 56.2 deg
  }
  const auto [r, share] = FlyWithTelemetry(DeliveryInWind(10.0, 90), "horizontal_limited_share");
  EXPECT_EQ(r.metrics.status, FlightStatus::kOk) << r.metrics.reason;
  EXPECT_FALSE(r.metrics.completed);
  EXPECT_LT(r.metrics.max_altitude_error_m, 0.2);   // 0.08 m measured
  EXPECT_LT(r.metrics.max_tilt_deg, 60.0);          // 54.6 deg
  EXPECT_GT(r.metrics.max_position_error_m, 50.0);  // 121 m: blown away, upright
  EXPECT_GT(share, 0.9) << "held at the tilt cap";
  // The run says why it is unfinished: the wind, when, and how strong it was then.
  EXPECT_EQ(std::string(RunStatus(r.metrics)), "unfinished");
  EXPECT_EQ(r.metrics.reason.rfind("wind beyond the tilt authority at t = ", 0), 0u)
      << r.metrics.reason;
  EXPECT_NE(r.metrics.reason.find("waypoint 1 of 4 not reached"), std::string::npos)
      << r.metrics.reason;
  // The share reaches 0.9 after ~11.5 s held at the cap (1 - exp(-t / 5 s)) from the start.
  EXPECT_GT(r.metrics.beyond_tilt_authority_t_s, 11.0);
  EXPECT_LT(r.metrics.beyond_tilt_authority_t_s, 20.0);
  EXPECT_NEAR(r.metrics.beyond_tilt_authority_wind_mps, 10.0, 1e-9);  // steady, no turbulence
  // The shipped delivery (1 m/s) is never held at its limits at its end, nor ever said to be.
  const auto [shipped, shipped_share] =
      FlyWithTelemetry(Scenario("package-delivery.yaml"), "horizontal_limited_share");
  EXPECT_LT(shipped_share, 0.01);
  EXPECT_TRUE(std::isnan(shipped.metrics.beyond_tilt_authority_t_s));
  EXPECT_EQ(shipped.metrics.reason.find("authority"), std::string::npos) << shipped.metrics.reason;
}

}  // namespace
}  // namespace arclmi::scenario
