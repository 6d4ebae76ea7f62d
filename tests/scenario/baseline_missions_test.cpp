// The baselines' acceptance in the closed loop (issue 11): each flies the delivery's waypoints
// without the package in still air (its model exact) within 0.15 m, and every shipped mission
// (built in and as files) and the inspection's Dryden seeds 1, 7, 42, 2024 without crashing,
// whatever its error there. Bands, not exact floats; no timed assertion.
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/scenario/flight.hpp"
#include "arclmi/scenario/missions.hpp"
#include "../support/reported_figure.hpp"

namespace arclmi::scenario {
namespace {

const std::vector<std::string> kBaselines = {"px4", "se3", "se3-i", "indi"};

FlightResult Fly(FlightConfig c, const std::string& controller) {
  c.controller = controller;
  FlightResult f = FlyMission(c);
  std::printf("[%s/%s] status=%s completed=%d max_err=%.4f m rms=%.4f m tilt=%.1f deg\n",
              c.name.c_str(), controller.c_str(), ToString(f.metrics.status), f.metrics.completed,
              f.metrics.max_position_error_m, f.metrics.rms_position_error_m,
              f.metrics.max_tilt_deg);
  return f;
}

TEST(BaselineMissions, DeliveryWaypointsWithoutThePackageInStillAirWithin15Cm) {
  FlightConfig c = PackageDeliveryConfig();
  c.payload.reset();
  c.wind = env::WindFieldOptions{};
  for (const std::string& name : kBaselines) {
    SCOPED_TRACE(name);
    const FlightResult f = Fly(c, name);
    ASSERT_EQ(f.metrics.status, FlightStatus::kOk) << f.metrics.reason;
    EXPECT_TRUE(f.metrics.completed) << f.metrics.reason;
    EXPECT_LT(f.metrics.max_position_error_m, 0.15);
    // The measures no restart resets: the distance to the planned legs stays small in still
    // air, and the mission time is when the last hold ended, within the flight.
    EXPECT_GT(f.metrics.max_path_deviation_m, 0.0);
    EXPECT_LT(f.metrics.max_path_deviation_m, 0.15);
    EXPECT_LE(f.metrics.rms_path_deviation_m, f.metrics.max_path_deviation_m);
    EXPECT_GT(f.metrics.completion_time_s, 0.0);
    EXPECT_LE(f.metrics.completion_time_s, f.metrics.sim_time_s);
  }
}

TEST(BaselineMissions, FlyEveryShippedMissionWithoutCrashing) {
  std::vector<FlightConfig> missions = {PackageDeliveryConfig(),
                                        ControllerComparisonConfig("arc-lmi")};
  for (std::uint64_t seed : {1u, 7u, 42u, 2024u}) missions.push_back(BuildingInspectionConfig(seed));
  for (const char* file :
       {"package-delivery.yaml", "controller-comparison.yaml", "building-inspection.yaml"}) {
    missions.push_back(
        config::LoadMissionFile(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/" + file)
            .flights.front());
  }
  for (const FlightConfig& mission : missions) {
    for (const std::string& name : kBaselines) {
      SCOPED_TRACE(mission.name + " / " + name);
      const FlightResult f = Fly(mission, name);
      EXPECT_EQ(f.metrics.status, FlightStatus::kOk) << f.metrics.reason;
      EXPECT_LT(f.metrics.max_tilt_deg, 60.0);
      if (std::holds_alternative<guidance::SinusoidalAltitudeReference>(mission.reference)) {
        // No waypoints, no plan beside the reference: the path deviation is the tracking error.
        EXPECT_DOUBLE_EQ(f.metrics.max_path_deviation_m, f.metrics.max_position_error_m);
        EXPECT_DOUBLE_EQ(f.metrics.rms_path_deviation_m, f.metrics.rms_position_error_m);
      }
    }
  }
}

// README.md's rows of the baselines on the thesis missions (the flights of docs/baselines.md,
// "Evaluation"): one constant per figure, 10 % margins.
struct BaselineFigures {
  std::string name;
  testing::ReportedFigure delivery;     // max ||xi_e|| of the package delivery
  testing::ReportedFigure gust;         // max |h_e| 5-12 s of the controller comparison
  testing::ReportedRange inspection;    // max ||xi_e|| over Dryden seeds 1, 7, 42, 2024
};

const std::vector<BaselineFigures>& Figures() {
  static const std::vector<BaselineFigures> kFigures = {
      {"px4",
       {"README.md, px4: delivery 0.58 m", 0.58, 0.1},
       {"README.md, px4: Figure 3.17 gust 0.69 m", 0.69, 0.1},
       {"README.md, px4: inspection 0.93-1.02 m", 0.93, 1.02, 0.1}},
      {"se3",
       {"README.md, se3: delivery 0.42 m", 0.42, 0.1},
       {"README.md, se3: Figure 3.17 gust 1.39 m", 1.39, 0.1},
       {"README.md, se3: inspection 1.24-1.51 m", 1.24, 1.51, 0.1}},
      {"se3-i",
       {"README.md, se3-i: delivery 0.24 m", 0.24, 0.1},
       {"README.md, se3-i: Figure 3.17 gust 0.58 m", 0.58, 0.1},
       {"README.md, se3-i: inspection 0.49-0.68 m", 0.49, 0.68, 0.1}},
      {"indi",
       {"README.md, indi: delivery 0.045 m", 0.045, 0.1},
       {"README.md, indi: Figure 3.17 gust 0.087 m", 0.087, 0.1},
       {"README.md, indi: inspection 0.094-0.12 m", 0.094, 0.12, 0.1}},
  };
  return kFigures;
}

TEST(BaselineMissions, TheReadmesFiguresOnTheThesisMissions) {
  for (const BaselineFigures& b : Figures()) {
    SCOPED_TRACE(b.name);
    EXPECT_TRUE(testing::MatchesReported(
        Fly(PackageDeliveryConfig(), b.name).metrics.max_position_error_m, b.delivery));
    EXPECT_TRUE(testing::MatchesReported(
        Fly(ControllerComparisonConfig("arc-lmi"), b.name).metrics.max_altitude_error_gust_m,
        b.gust));
    for (std::uint64_t seed : {1u, 7u, 42u, 2024u}) {
      SCOPED_TRACE(seed);
      EXPECT_TRUE(testing::MatchesReported(
          Fly(BuildingInspectionConfig(seed), b.name).metrics.max_position_error_m,
          b.inspection));
    }
  }
}

}  // namespace
}  // namespace arclmi::scenario
