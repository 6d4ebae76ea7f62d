// The thesis's mission claims (Section 3.3, issue 4 acceptance) flown in the closed loop:
// plant + wind + ARC-LMI autopilot + guidance. No timed assertion; each mission 30-60 s simulated.
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "../support/reported_figure.hpp"
#include "arclmi/scenario/flight.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {
namespace {

using arclmi::testing::MatchesReported;
using arclmi::testing::ReportedFigure;
using arclmi::testing::ReportedRange;

// README.md, "What it reproduces", the "Measured by this code" column: one constant per figure
// (tests/support/reported_figure.hpp). A flight-path change that moves one past its margin
// updates README.md and the constant together. Margins: 10 %, which covers the printed digits
// (0.035 for 0.0353 m, 0.07 % for 0.067 %) and catches any regression the thesis's
// thresholds (0.1 m, 0.2 m, < 1, 5 %) let through.
constexpr double kReadmeMargin = 0.10;
constexpr ReportedFigure kDeliveryMaxError{"README.md, package delivery: 0.035 m", 0.035,
                                           kReadmeMargin};
constexpr ReportedFigure kDeliveryRotorRatio{
    "README.md, package delivery: rotors <= 0.76 of the limit", 0.76, kReadmeMargin, true};
constexpr ReportedFigure kDeliveryMassError5s{
    "README.md, package delivery: mass estimate within 0.07 % 5 s after the drop", 0.0007,
    kReadmeMargin, true};
constexpr ReportedFigure kComparisonGust[3] = {
    {"README.md, Figure 3.17: max |h_e| 5-12 s ARC-LMI 0.028 m", 0.028, kReadmeMargin},
    {"README.md, Figure 3.17: max |h_e| 5-12 s direct adaptive 0.52 m", 0.52, kReadmeMargin},
    {"README.md, Figure 3.17: max |h_e| 5-12 s DRC 0.25 m", 0.25, kReadmeMargin}};
constexpr ReportedFigure kComparisonLate[3] = {
    {"README.md, Figure 3.17: mean |h_e| after 15 s ARC-LMI 1.9e-5 m", 1.9e-5, kReadmeMargin},
    {"README.md, Figure 3.17: mean |h_e| after 15 s direct adaptive 8.6e-3 m", 8.6e-3,
     kReadmeMargin},
    {"README.md, Figure 3.17: mean |h_e| after 15 s DRC 1.1e-4 m", 1.1e-4, kReadmeMargin}};
// Each seed's maximum lies in the printed range (0.078 for seed 7 .. 0.131 for 2024).
constexpr ReportedRange kInspectionMaxError{
    "README.md, building inspection: 0.08-0.13 m over Dryden seeds 1, 7, 42, 2024", 0.08, 0.13,
    kReadmeMargin};
// 0.984 for seed 2024, printed 0.98; 2 % keeps it below the thesis-independent 1.0.
constexpr ReportedFigure kInspectionRotorRatio{
    "README.md, building inspection: rotor speed <= 0.98 of the limit", 0.98, 0.02, true};

void Print(const FlightResult& f) {
  const FlightMetrics& m = f.metrics;
  std::printf(
      "[%s/%s] status=%s completed=%d max_err=%.4f m rms=%.4f m max_h_err=%.4f m pre_restart=%.4f "
      "rotor_ratio=%.3f sat=%.4f mass_final=%.4f/%.4f kg before=%.4f after5=%.4f gust=%.4f "
      "late=%.3g sim=%.1f s wall=%.2f s\n",
      f.config.name.c_str(), f.config.controller.c_str(), ToString(m.status),
      m.completed, m.max_position_error_m, m.rms_position_error_m, m.max_altitude_error_m,
      m.max_pre_restart_error_m, m.max_rotor_speed_ratio, m.rotor_saturation_fraction,
      m.mass_estimate_final_kg, m.true_mass_final_kg, m.mass_error_before_release,
      m.mass_error_5s_after_release, m.max_altitude_error_gust_m, m.mean_altitude_error_after_m,
      m.sim_time_s, m.wall_time_s);
}

// Section 3.3.1: ||xi_e|| <= 0.1 m, no saturation, the mass estimate learns before and after.
TEST(MissionPackageDelivery, MeetsTheThesisClaims) {
  const FlightResult f = FlyMission(PackageDeliveryConfig());
  Print(f);
  const FlightMetrics& m = f.metrics;
  ASSERT_EQ(m.status, FlightStatus::kOk) << m.reason;
  EXPECT_TRUE(m.completed) << m.reason;
  EXPECT_EQ(m.waypoints_reached, 4u);
  EXPECT_LE(m.max_position_error_m, 0.10);                       // the thesis's claim
  EXPECT_LE(m.max_pre_restart_error_m, m.max_position_error_m);  // restarts hide nothing
  EXPECT_LT(m.max_rotor_speed_ratio, 1.0);
  EXPECT_EQ(m.rotor_saturation_fraction, 0.0);  // no rotor at a limit, ever
  ASSERT_TRUE(m.release_time_s.has_value());
  EXPECT_NEAR(m.true_mass_final_kg, 1.282, 1e-12);  // Table 3.2: package gone
  EXPECT_LE(m.mass_error_before_release, 0.05);     // within 5 % of 1.782 kg
  EXPECT_LE(m.mass_error_5s_after_release, 0.05);   // within 5 % of 1.282 kg
  EXPECT_NEAR(m.sim_time_s, 60.0, 1e-9);
  // What we report.
  EXPECT_TRUE(MatchesReported(m.max_position_error_m, kDeliveryMaxError));
  EXPECT_TRUE(MatchesReported(m.max_rotor_speed_ratio, kDeliveryRotorRatio));
  EXPECT_TRUE(MatchesReported(m.mass_error_5s_after_release, kDeliveryMassError5s));
}

TEST(MissionControllerComparison, ArcLmiHasTheSmallestGustAndLateErrors) {
  std::vector<FlightResult> flights;
  for (const std::string& controller : ComparisonControllers()) {
    flights.push_back(FlyMission(ControllerComparisonConfig(controller)));
    Print(flights.back());
    ASSERT_EQ(flights.back().metrics.status, FlightStatus::kOk) << flights.back().metrics.reason;
  }
  const FlightMetrics& arc = flights[0].metrics;
  ASSERT_EQ(flights[0].config.controller, "arc-lmi");
  for (std::size_t i = 1; i < flights.size(); ++i) {
    const FlightMetrics& other = flights[i].metrics;
    EXPECT_LT(arc.max_altitude_error_gust_m, other.max_altitude_error_gust_m)
        << flights[i].config.controller;
    EXPECT_LT(arc.mean_altitude_error_after_m, other.mean_altitude_error_after_m)
        << flights[i].config.controller;
  }
  EXPECT_NEAR(*arc.release_time_s, 10.0, 1e-9);
  // What we report, in the order of ComparisonControllers(): ARC-LMI, direct adaptive, DRC.
  ASSERT_EQ(flights.size(), 3u);
  for (std::size_t i = 0; i < flights.size(); ++i) {
    SCOPED_TRACE(flights[i].config.controller);
    EXPECT_TRUE(MatchesReported(flights[i].metrics.max_altitude_error_gust_m, kComparisonGust[i]));
    EXPECT_TRUE(
        MatchesReported(flights[i].metrics.mean_altitude_error_after_m, kComparisonLate[i]));
  }
}

// Section 3.3.2 for several Dryden seeds, not one.
class MissionBuildingInspection : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(MissionBuildingInspection, MeetsTheThesisClaims) {
  const FlightResult f = FlyMission(BuildingInspectionConfig(GetParam()));
  Print(f);
  const FlightMetrics& m = f.metrics;
  ASSERT_EQ(m.status, FlightStatus::kOk) << m.reason;
  EXPECT_TRUE(m.completed) << m.reason;
  EXPECT_LE(m.max_position_error_m, 0.20);  // the thesis's claim
  EXPECT_LT(m.max_rotor_speed_ratio, 1.0);
  EXPECT_NEAR(m.true_mass_final_kg, 1.532, 1e-12);  // 0.25 kg never released
  // What we report.
  EXPECT_TRUE(MatchesReported(m.max_position_error_m, kInspectionMaxError));
  EXPECT_TRUE(MatchesReported(m.max_rotor_speed_ratio, kInspectionRotorRatio));
}
INSTANTIATE_TEST_SUITE_P(DrydenSeeds, MissionBuildingInspection,
                         ::testing::Values(1u, 7u, 42u, 2024u));

// The runner's own behaviour: stop conditions and a time-based release.
TEST(MissionRunner, StopsOnGroundContactWithReasonAndTime) {
  FlightConfig c = PackageDeliveryConfig();
  c.ground_altitude_m = 8.0;  // the first waypoint is at 7.5 m
  const FlightResult f = FlyMission(c);
  EXPECT_EQ(f.metrics.status, FlightStatus::kGroundContact);
  EXPECT_FALSE(f.metrics.completed);
  EXPECT_GT(f.metrics.stop_time_s, 0.0);
  EXPECT_LT(f.metrics.stop_time_s, 20.0);
  EXPECT_NE(f.metrics.reason.find("ground contact"), std::string::npos);
  const auto h = f.log.Column("h_m");
  ASSERT_FALSE(h.empty());
  EXPECT_LT(h.back(), 8.1);
}

TEST(MissionRunner, ReleasesThePayloadAtItsTimeAndLogsUnits) {
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 3.0;
  c.payload->release_time_s = 1.5;
  const FlightResult f = FlyMission(c);
  ASSERT_EQ(f.metrics.status, FlightStatus::kOk) << f.metrics.reason;
  ASSERT_TRUE(f.metrics.release_time_s.has_value());
  EXPECT_NEAR(*f.metrics.release_time_s, 1.5, 1e-9);
  const auto t = f.log.Column("t_s");
  const auto mass = f.log.Column("mass_true_kg");
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(mass[i], t[i] < 1.5 ? 1.782 : 1.282, 1e-12) << "t = " << t[i];
  }
  EXPECT_FALSE(f.metrics.completed);  // 3 s is not enough for the waypoints
  // Units in every column name (the _s, _m, _radps... suffixes).
  for (const std::string& col : f.log.columns()) {
    EXPECT_TRUE(col.ends_with("_s") || col.ends_with("_m") || col.ends_with("_mps") ||
                col.ends_with("_rad") || col.ends_with("_radps") || col.ends_with("_ratio") ||
                col.ends_with("_kg") || col.ends_with("_newton") || col == "rotor_saturated" ||
                col == "waypoint_index" || col == "payload_on_board")
        << col;
  }
}

TEST(MissionRunner, SlowerControllerRateHoldsCommands) {
  // 250 Hz controller over a 1 ms plant: the loop still hovers through the first segment.
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 5.0;
  c.controller_rate_hz = 250.0;
  const FlightResult f = FlyMission(c);
  ASSERT_EQ(f.metrics.status, FlightStatus::kOk) << f.metrics.reason;
  EXPECT_LT(f.metrics.max_position_error_m, 0.5);
  c.controller_rate_hz = 300.0;  // not 1/(N dt)
  EXPECT_THROW((void)FlyMission(c), std::invalid_argument);
}

// Issue 5: a package the rotors cannot lift (5 kg + 1.282 kg against a thrust limit of
// T/W = 3.1 bare, i.e. ~3.97 kg) makes the vehicle sink to the ground: a crash, not a hang.
constexpr double kImpossiblePayloadKg = 5.0;

TEST(MissionStatus, ImpossiblePayloadCrashesAndKeepsTheLogUpToIt) {
  FlightConfig c = PackageDeliveryConfig();
  c.payload->mass_kg = kImpossiblePayloadKg;
  const FlightResult f = FlyMission(c);
  const FlightMetrics& m = f.metrics;
  EXPECT_STREQ(RunStatus(m.status), "crashed") << ToString(m.status) << ": " << m.reason;
  EXPECT_FALSE(m.completed);
  EXPECT_LT(m.stop_time_s, c.duration_s);
  EXPECT_FALSE(m.reason.empty());
  ASSERT_GT(f.log.rows(), 1u);
  const double last_t = f.log.Column("t_s").back();
  EXPECT_LE(last_t, m.stop_time_s);
  EXPECT_GE(last_t, m.stop_time_s - c.log_period_s - c.plant_dt_s);  // logged up to the crash
  const nlohmann::json j = SummaryJson(f);
  EXPECT_EQ(j["status"], "crashed");
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), m.stop_time_s);
  EXPECT_EQ(j["payload_mass_kg"], kImpossiblePayloadKg);
}

TEST(MissionStatus, ALastHoldCutShortIsNotCompletedAndSaysWhy) {
  FlightConfig c = PackageDeliveryConfig();
  const FlightResult full = FlyMission(c);
  ASSERT_TRUE(full.metrics.completed);
  double last_reached_s = -1.0;
  for (const auto& e : full.events) {
    if (e.kind == guidance::GuidanceEvent::Kind::kReached && e.waypoint == 3) last_reached_s = e.t_s;
  }
  ASSERT_GT(last_reached_s, 0.0);
  // Stop 1 s into the last waypoint's 3 s hold: every waypoint reached, the mission unfinished.
  c.duration_s = last_reached_s + 1.0;
  const FlightResult cut = FlyMission(c);
  EXPECT_EQ(cut.metrics.status, FlightStatus::kOk);
  EXPECT_FALSE(cut.metrics.completed);
  EXPECT_EQ(cut.metrics.waypoints_reached, 4u);
  EXPECT_NE(cut.metrics.reason.find("reached 4 of 4 waypoints, the last at"), std::string::npos)
      << cut.metrics.reason;
  EXPECT_NE(cut.metrics.reason.find("its 3 s hold had not ended"), std::string::npos)
      << cut.metrics.reason;
}

TEST(MissionStatus, StatusNames) {
  EXPECT_STREQ(RunStatus(FlightStatus::kOk), "completed");
  EXPECT_STREQ(RunStatus(FlightStatus::kNonFiniteState), "crashed");
  EXPECT_STREQ(RunStatus(FlightStatus::kGroundContact), "crashed");
  EXPECT_STREQ(RunStatus(FlightStatus::kAttitudeLimit), "crashed");
  EXPECT_STREQ(RunStatus(FlightStatus::kDesignFailed), "infeasible");
  EXPECT_STREQ(RunStatus(FlightStatus::kAborted), "aborted");
}

TEST(MissionStatus, MonitorIsCalledPeriodicallyAndCanStopTheFlight) {
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 2.0;
  int calls = 0;
  double last = 0.0;
  bool increasing = true;
  const FlightResult full = FlyMission(c, [&](double t_s) {
    increasing = increasing && t_s > last;
    last = t_s;
    ++calls;
    return true;
  });
  EXPECT_EQ(full.metrics.status, FlightStatus::kOk);
  EXPECT_TRUE(increasing);
  // one call per kFlightMonitorPeriodS of simulated time (the last may fall on the end)
  EXPECT_GE(calls, static_cast<int>(c.duration_s / kFlightMonitorPeriodS) - 1);
  EXPECT_LE(calls, static_cast<int>(c.duration_s / kFlightMonitorPeriodS) + 1);

  constexpr double kStopAtS = 1.0;
  const FlightResult stopped = FlyMission(c, [&](double t_s) { return t_s < kStopAtS; });
  EXPECT_EQ(stopped.metrics.status, FlightStatus::kAborted);
  EXPECT_GE(stopped.metrics.stop_time_s, kStopAtS);
  EXPECT_LE(stopped.metrics.stop_time_s, kStopAtS + kFlightMonitorPeriodS + c.plant_dt_s);
  EXPECT_EQ(SummaryJson(stopped)["status"], "aborted");
}

TEST(MissionStatus, ProgressFractionCoversTheWholeRun) {
  EXPECT_DOUBLE_EQ((RunProgress{"x", 1, 3, 15.0, 30.0}.Fraction()), 0.5);
  EXPECT_DOUBLE_EQ((RunProgress{"x", 0, 1, 0.0, 60.0}.Fraction()), 0.0);
  EXPECT_DOUBLE_EQ((RunProgress{"x", 2, 3, 30.0, 30.0}.Fraction()), 1.0);
}

std::filesystem::path TempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("arclmi_mission_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

nlohmann::json ReadJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(MissionRunnerStatus, AbortedRunLeavesOnlyTheStagingDirectory) {
  MissionRunOptions o;
  o.out_dir = TempDir("aborted");
  o.plots = false;
  int calls = 0;
  o.progress = [&](const RunProgress&) { return ++calls < 3; };  // "Ctrl-C" at the third call
  const MissionRunReport r = RunPackageDelivery(o);
  EXPECT_FALSE(r.committed);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "aborted");
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));  // nothing that looks complete
  ASSERT_TRUE(std::filesystem::exists(r.out_dir / "log.csv")) << r.out_dir;
  EXPECT_EQ(ReadJson(r.out_dir / "summary.json")["status"], "aborted");
  EXPECT_FALSE(std::filesystem::exists(r.out_dir / "report.html"));
  std::filesystem::remove_all(r.out_dir);
}

TEST(MissionRunnerStatus, CrashedRunIsCommittedWithMatAndReport) {
  MissionRunOptions o;
  o.out_dir = TempDir("crashed");
  o.plots = false;
  o.mat = true;
  o.payload_mass_kg = kImpossiblePayloadKg;
  const MissionRunReport r = RunPackageDelivery(o);
  EXPECT_TRUE(r.committed);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "crashed");
  const nlohmann::json s = ReadJson(o.out_dir / "summary.json");
  EXPECT_EQ(s["status"], "crashed");
  EXPECT_TRUE(s.contains("time_s"));
  ASSERT_TRUE(std::filesystem::exists(o.out_dir / "log.mat"));
  EXPECT_GT(std::filesystem::file_size(o.out_dir / "log.mat"), 128u);  // more than the header
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "report.html"));
  for (const auto& w : r.warnings) ADD_FAILURE() << w;
  o.payload_mass_kg = -1.0;
  EXPECT_THROW((void)RunPackageDelivery(o), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::scenario
