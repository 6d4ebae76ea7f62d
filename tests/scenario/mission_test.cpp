// The thesis's mission claims (Section 3.3, issue 4 acceptance) flown in the closed loop:
// plant + wind + ARC-LMI autopilot + guidance. No timed assertion; each mission 30-60 s simulated.
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "../support/reported_figure.hpp"
#include "arclmi/scenario/flight.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::scenario {
namespace {

using arclmi::testing::MatchesReported;
using arclmi::testing::ReportedFigure;
using arclmi::testing::ReportedRange;

// README.md, "What it reproduces", the "Measured by this code" column: one constant per figure
// (tests/support/reported_figure.hpp). A flight-path change that moves one past its margin
// updates README.md and the constant together. Margins: 10 %, which covers the printed digits
// (0.039 for 0.0390 m, 0.07 % for 0.067 %) and catches any regression the thesis's
// thresholds (0.1 m, 0.2 m, < 1, 5 %) let through.
constexpr double kReadmeMargin = 0.10;
constexpr ReportedFigure kDeliveryMaxError{"README.md, package delivery: 0.039 m", 0.039,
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
// Each seed's maximum lies in the printed range (0.054 for seed 7 .. 0.098 for 2024; sampled
// every step, 0.057 .. 0.136).
constexpr ReportedRange kInspectionMaxError{
    "README.md, building inspection: 0.05-0.10 m over Dryden seeds 1, 7, 42, 2024", 0.05, 0.10,
    kReadmeMargin};
// 0.964 for seed 7 (0.984 for seed 2024 sampled every step), printed 0.98; 2 % keeps it below
// the thesis-independent 1.0.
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

// A package the rotors cannot hold in hover: 3 kg + 1.282 kg needs the front rotors at ~1.05
// of omega_max (the four give 39.0 N against 42.0 N of weight). Issue 10 item 6: infeasible
// before flying, with the numbers; the flight metrics are null with the reason, not the zeros
// of a flight that never moved.
constexpr double kImpossiblePayloadKg = 3.0;

// A flight that crashes at its first manoeuvre: the attitude limit at 0.5 deg (the delivery's
// first leg and the 1 m/s wind need more), deterministic whatever the controller's tuning.
FlightConfig CrashingDelivery() {
  FlightConfig c = PackageDeliveryConfig();
  c.max_tilt_deg = 0.5;
  return c;
}

TEST(MissionStatus, AStartBeyondTheRotorLimitIsInfeasibleWithTheNumbers) {
  FlightConfig c = PackageDeliveryConfig();
  c.payload->mass_kg = kImpossiblePayloadKg;
  const FlightResult f = FlyMission(c);
  const FlightMetrics& m = f.metrics;
  EXPECT_EQ(m.status, FlightStatus::kHoverBeyondRotorLimit) << m.reason;
  EXPECT_STREQ(RunStatus(m), "infeasible");
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(f.log.rows(), 0u);  // nothing flown
  const double ratio =
      vehicle::HoverRotorSpeeds(vehicle::ParamsWithPayload(c.plant, *c.payload)).maxCoeff() /
      c.plant.omega_max_radps;
  ASSERT_GT(ratio, 1.0);
  EXPECT_DOUBLE_EQ(m.start_hover_rotor_speed_ratio, ratio);
  for (const char* part : {"hover trim", "rad/s rotor limit", "750", "4.282 kg", "nothing flown"})
    EXPECT_NE(m.reason.find(part), std::string::npos) << part << " in: " << m.reason;
  const nlohmann::json j = SummaryJson(f);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["stop"], "hover-beyond-rotor-limit");
  EXPECT_EQ(j["completed"], false);
  EXPECT_DOUBLE_EQ(j["start_hover_rotor_speed_ratio"].get<double>(), ratio);
  for (const char* key : {"max_position_error_m", "max_rotor_speed_ratio", "max_tilt_deg",
                          "rotor_saturation_fraction", "mass_estimate_final_kg"}) {
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
    ASSERT_TRUE(j["null_metrics"].contains(key)) << key;
    EXPECT_NE(j["null_metrics"][key].get<std::string>().find("nothing flown (infeasible)"),
              std::string::npos)
        << j["null_metrics"][key];
  }
  // Just inside the limit (2.5 kg: ~0.98) it flies.
  c.payload->mass_kg = 2.5;
  c.duration_s = 0.2;
  const FlightResult inside = FlyMission(c);
  EXPECT_TRUE(RanToEnd(inside.metrics.status)) << inside.metrics.reason;
  EXPECT_LT(inside.metrics.start_hover_rotor_speed_ratio, 1.0);
  EXPECT_GT(inside.metrics.start_hover_rotor_speed_ratio, 0.95);
}

TEST(MissionStatus, TheMaxRotorRatioIncludesTheStart) {
  // 2.5 kg on board at the start (hover trim ~0.98 of the limit), released at once: the rotors
  // slow down from the first step and never come back to the start's speed, so the log's first
  // row holds the flight's maximum.
  FlightConfig c = PackageDeliveryConfig();
  c.payload->mass_kg = 2.5;
  c.payload->release_time_s = 0.0;
  c.duration_s = 2.0;
  const FlightResult f = FlyMission(c);
  ASSERT_TRUE(RanToEnd(f.metrics.status)) << f.metrics.reason;
  double logged = 0.0, first = 0.0;
  for (const char* col : {"omega1_ratio", "omega2_ratio", "omega3_ratio", "omega4_ratio"}) {
    const auto& v = f.log.Column(col);
    first = std::max(first, v.front());
    for (double x : v) logged = std::max(logged, x);
  }
  ASSERT_DOUBLE_EQ(first, logged);  // the case this test is about
  EXPECT_GE(f.metrics.max_rotor_speed_ratio, logged);
  EXPECT_DOUBLE_EQ(f.metrics.max_rotor_speed_ratio, f.metrics.start_hover_rotor_speed_ratio);
}

TEST(MissionStatus, ACrashIsCrashedWithItsTimeAndKeepsTheLogUpToIt) {
  const FlightConfig c = CrashingDelivery();
  const FlightResult f = FlyMission(c);
  const FlightMetrics& m = f.metrics;
  EXPECT_EQ(m.status, FlightStatus::kAttitudeLimit) << m.reason;
  EXPECT_STREQ(RunStatus(m), "crashed");
  EXPECT_FALSE(m.completed);
  EXPECT_LT(m.stop_time_s, c.duration_s);
  EXPECT_NE(m.reason.find("at t = "), std::string::npos) << m.reason;
  ASSERT_GT(f.log.rows(), 1u);
  const double last_t = f.log.Column("t_s").back();
  EXPECT_LE(last_t, m.stop_time_s);
  EXPECT_GE(last_t, m.stop_time_s - c.log_period_s - c.plant_dt_s);  // logged up to the crash
  const nlohmann::json j = SummaryJson(f);
  EXPECT_EQ(j["status"], "crashed");
  EXPECT_EQ(j["completed"], false);
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), m.stop_time_s);
}

TEST(MissionStatus, MetricsOfWindowsACrashedFlightNeverReachedAreNull) {
  // The comparison's windows: the gust's 5-12 s and the mean |h_e| from 15 s. A flight stopped
  // by a 0.5 deg attitude limit in the 1 m/s wind long before 5 s reaches neither.
  FlightConfig c = ControllerComparisonConfig(ComparisonControllers().front());
  c.max_tilt_deg = 0.5;
  const FlightResult f = FlyMission(c);
  ASSERT_STREQ(RunStatus(f.metrics), "crashed") << f.metrics.reason;
  ASSERT_LT(f.metrics.stop_time_s, 5.0);
  EXPECT_TRUE(std::isnan(f.metrics.mean_altitude_error_after_m));
  EXPECT_TRUE(std::isnan(f.metrics.max_altitude_error_gust_m));
  const nlohmann::json j = SummaryJson(f);
  for (const char* key : {"mean_altitude_error_after_15s_m", "max_altitude_error_gust_m"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
    const std::string why = j["null_metrics"].value(key, "");
    EXPECT_NE(why.find("the flight ended (crashed) at t = "), std::string::npos) << why;
    EXPECT_NE(why.find("before this metric's window"), std::string::npos) << why;
  }
  // The metrics of what it flew stay numbers.
  EXPECT_TRUE(j["max_altitude_error_m"].is_number());
  EXPECT_TRUE(j["max_tilt_deg"].is_number());
  // A flight that reaches the windows has them.
  c.max_tilt_deg = 90.0;
  c.duration_s = 16.0;
  const FlightResult full = FlyMission(c);
  ASSERT_STREQ(RunStatus(full.metrics), "completed") << full.metrics.reason;
  EXPECT_TRUE(std::isfinite(full.metrics.mean_altitude_error_after_m));
  EXPECT_GT(full.metrics.max_altitude_error_gust_m, 0.0);
}

TEST(MissionStatus, AFlightThatRanToTheEndWithoutItsWaypointsIsUnfinishedAndSaysWhere) {
  // 3 s: the first waypoint (5 m away) is not reached yet.
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 3.0;
  const FlightResult f = FlyMission(c);
  const FlightMetrics& m = f.metrics;
  ASSERT_EQ(m.status, FlightStatus::kOk) << m.reason;
  EXPECT_STREQ(RunStatus(m), "unfinished");
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(m.waypoints_reached, 0u);
  EXPECT_EQ(m.active_waypoint, 0u);
  // The closest approach to waypoint 1 over every controller step: at most the logged rows'
  // closest, and close to it (rows every 10 ms, the vehicle moves < 3 cm in 10 ms).
  const auto& plan = std::get<WaypointPlan>(c.reference);
  const Eigen::Vector3d w = plan.waypoints[0].PositionNed();
  double logged = std::numeric_limits<double>::infinity();
  const auto &n = f.log.Column("n_m"), &e = f.log.Column("e_m"), &h = f.log.Column("h_m");
  for (std::size_t i = 0; i < n.size(); ++i)
    logged = std::min(logged, (Eigen::Vector3d(n[i], e[i], -h[i]) - w).norm());
  EXPECT_LE(m.closest_to_active_waypoint_m, logged + 1e-12);
  EXPECT_GT(m.closest_to_active_waypoint_m, logged - 0.03);
  EXPECT_GT(m.closest_to_active_waypoint_m, plan.config.reached_radius_m);
  std::ostringstream closest;
  closest << "waypoint 1 of 4 not reached; closest " << m.closest_to_active_waypoint_m
          << " m at t = ";
  EXPECT_EQ(m.reason.rfind(closest.str(), 0), 0u) << m.reason;
  EXPECT_NE(m.reason.find("(reach radius 0.25 m)"), std::string::npos) << m.reason;
  const nlohmann::json j = SummaryJson(f);
  EXPECT_EQ(j["status"], "unfinished");
  EXPECT_EQ(j["completed"], false);
  EXPECT_EQ(j["reason"], m.reason);
  EXPECT_EQ(j["active_waypoint"], 0);
  EXPECT_FALSE(j.contains("time_s"));  // not a crash
  // The run's report and exit: not a success.
  MissionRunOptions o;
  o.out_dir = TempDir("unfinished");
  o.plots = false;
  o.html_report = false;
  const MissionRunReport r = RunFlights("short-delivery", {c}, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "unfinished");
  EXPECT_NE(r.message.find("FAILED (unfinished): waypoint 1 of 4 not reached"), std::string::npos)
      << r.message;
  std::filesystem::remove_all(o.out_dir);
}

TEST(MissionStatus, ALastHoldCutShortIsUnfinishedAndSaysWhy) {
  FlightConfig c = PackageDeliveryConfig();
  const FlightResult full = FlyMission(c);
  ASSERT_TRUE(full.metrics.completed);
  EXPECT_STREQ(RunStatus(full.metrics), "completed");
  EXPECT_EQ(SummaryJson(full)["status"], "completed");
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
  EXPECT_STREQ(RunStatus(cut.metrics), "unfinished");
  EXPECT_EQ(SummaryJson(cut)["status"], "unfinished");
  EXPECT_EQ(cut.metrics.waypoints_reached, 4u);
  EXPECT_NE(cut.metrics.reason.find("waypoint 4 of 4 reached at t = "), std::string::npos)
      << cut.metrics.reason;
  EXPECT_NE(cut.metrics.reason.find("its 3 s hold had not ended"), std::string::npos)
      << cut.metrics.reason;
}

TEST(MissionStatus, StatusNames) {
  // completed agrees with the status: true exactly for "completed".
  FlightMetrics m;
  m.status = FlightStatus::kOk;
  m.completed = true;
  EXPECT_STREQ(RunStatus(m), "completed");
  m.completed = false;
  EXPECT_STREQ(RunStatus(m), "unfinished");
  const std::pair<FlightStatus, const char*> others[] = {
      {FlightStatus::kNonFiniteState, "crashed"},   {FlightStatus::kGroundContact, "crashed"},
      {FlightStatus::kAttitudeLimit, "crashed"},    {FlightStatus::kDesignFailed, "infeasible"},
      {FlightStatus::kHoverBeyondRotorLimit, "infeasible"}, {FlightStatus::kAborted, "aborted"}};
  for (const auto& [status, name] : others) {
    m.status = status;
    EXPECT_STREQ(RunStatus(m), name) << ToString(status);
  }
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
  const MissionRunReport r = RunFlights("package-delivery", {CrashingDelivery()}, o);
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
  std::filesystem::remove_all(o.out_dir);
  // Infeasible: committed too, with its report, and not a success.
  o.payload_mass_kg = kImpossiblePayloadKg;
  const MissionRunReport infeasible = RunPackageDelivery(o);
  EXPECT_TRUE(infeasible.committed);
  EXPECT_FALSE(infeasible.ok);
  EXPECT_EQ(infeasible.status, "infeasible");
  EXPECT_EQ(ReadJson(o.out_dir / "summary.json")["status"], "infeasible");
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "report.html"));
  for (const auto& w : infeasible.warnings) ADD_FAILURE() << w;
  o.payload_mass_kg = -1.0;
  EXPECT_THROW((void)RunPackageDelivery(o), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::scenario
