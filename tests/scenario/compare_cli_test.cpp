// `arclmi compare MISSION --controllers ... [--seeds ...] --out DIR` (issue 5): the layout, that
// every flight is the same flight `arclmi run` flies, the table against the flights' own
// summaries, the overlay figures, and the answers to bad flags.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "../support/required_tool.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace fs = std::filesystem;

namespace {

using arclmi::testing::Q;
using arclmi::testing::ReadText;
using arclmi::testing::RunCli;
using nlohmann::json;

fs::path FreshDir(const std::string& name) {
  return arclmi::testing::FreshDir("arclmi_compare_cli", name);
}

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string Shipped(const std::string& name) {
  return std::string(ARCLMI_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

const json* RowOf(const json& table, const std::string& controller, std::uint64_t seed = 0) {
  for (const json& r : table.at("rows")) {
    if (r.at("controller") == controller && (seed == 0 || r.at("seed") == seed)) return &r;
  }
  return nullptr;
}

TEST(CompareCli, SeedForSeedEveryFlightIsTheRunOfThatSeed) {
  const fs::path out = FreshDir("seeds");
  const auto r = RunCli("compare " + Q(Shipped("building-inspection")) +
                        " --controllers arc-lmi,drc --seeds 7,2024 --out " + Q(out) +
                        " --no-plots --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json table = ReadJson(out / "comparison.json");
  EXPECT_EQ(table.at("seeds"), json({7, 2024}));
  EXPECT_EQ(table.at("controllers"), json({"arc-lmi", "drc"}));
  ASSERT_EQ(table.at("rows").size(), 4u);
  for (std::uint64_t seed : {7u, 2024u}) {
    for (const char* controller : {"arc-lmi", "drc"}) {
      const fs::path dir = out / ("seed-" + std::to_string(seed)) / controller;
      ASSERT_TRUE(fs::exists(dir / "log.csv")) << dir;
      const json s = ReadJson(dir / "summary.json");
      EXPECT_EQ(s.at("dryden_seed"), seed);
      EXPECT_EQ(s.at("controller"), controller);
      // The table's values are the flight's own figures of merit.
      const json* row = RowOf(table, controller, seed);
      ASSERT_NE(row, nullptr);
      EXPECT_DOUBLE_EQ(row->at("values").at("max_position_error_m").get<double>(),
                       s.at("max_position_error_m").get<double>());
      EXPECT_DOUBLE_EQ(row->at("values").at("min_building_clearance_m").get<double>(),
                       s.at("min_building_clearance_m").get<double>());
      EXPECT_DOUBLE_EQ(row->at("values").at("rotor_saturation_fraction").get<double>(),
                       100.0 * s.at("rotor_saturation_fraction").get<double>());
    }
    EXPECT_TRUE(fs::exists(out / ("seed-" + std::to_string(seed)) / "comparison.json"));
    const auto combined =
        arclmi::report::TimeSeriesLog::ReadCsv(out / ("seed-" + std::to_string(seed)) / "log.csv");
    EXPECT_NO_THROW((void)combined.ColumnIndex("position_error_arc_lmi_m"));
    EXPECT_NO_THROW((void)combined.ColumnIndex("altitude_error_drc_m"));
  }
  // The ARC-LMI flight of seed 7 is exactly `arclmi run building-inspection --seed 7`.
  const fs::path single = FreshDir("single7");
  const auto r7 =
      RunCli("run building-inspection --seed 7 --out " + Q(single) + " --no-plots --no-report");
  ASSERT_EQ(r7.exit_code, 0) << r7.out;
  const json s7 = ReadJson(single / "summary.json");
  const json c7 = ReadJson(out / "seed-7" / "arc-lmi" / "summary.json");
  for (const char* key : {"max_position_error_m", "rms_position_error_m", "max_altitude_error_m",
                          "max_rotor_speed_ratio", "mass_estimate_final_kg"}) {
    EXPECT_EQ(s7.at(key), c7.at(key)) << key;
  }
  // The two seeds are different air: the same controller does not fly the same errors.
  EXPECT_NE(RowOf(table, "arc-lmi", 7)->at("values").at("max_position_error_m"),
            RowOf(table, "arc-lmi", 2024)->at("values").at("max_position_error_m"));
  // The Markdown table: a row per flight and the aggregate over the seeds.
  const std::string md = ReadText(out / "comparison.md");
  EXPECT_NE(md.find("| arc-lmi | 7 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| drc | 2024 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Over the seeds"), std::string::npos) << md;
  // The top status is the worst of the flights' (here they all ran to the end: completed, or
  // unfinished if one did not finish its waypoints in time).
  bool all_completed = true;
  for (const json& row : table.at("rows")) {
    EXPECT_TRUE(row.at("ran_to_end").get<bool>()) << row;
    EXPECT_EQ(row.at("completed").get<bool>(), row.at("status") == "completed") << row;
    all_completed = all_completed && row.at("status") == "completed";
  }
  const json top = ReadJson(out / "summary.json");
  EXPECT_EQ(top.at("status"), all_completed ? "completed" : "unfinished");
  EXPECT_EQ(top.at("seeds"), json({7, 2024}));
}

TEST(CompareCli, AFileWithOneControllerIsFlownByEveryRegisteredOneAndListNamesThem) {
  // scenarios/package-delivery.yaml names one controller: the default is the registry, in its
  // order, and each row says what that controller was told about the mass.
  const fs::path out = FreshDir("registry");
  const auto r = RunCli("compare " + Q(Shipped("package-delivery")) + " --out " + Q(out) +
                        " --no-plots --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.out;  // none crashed (se3 ran to the end, unfinished)
  const json table = ReadJson(out / "comparison.json");
  const std::vector<std::string> names = arclmi::controllers::ControllerNames();
  EXPECT_EQ(table.at("controllers"), json(names));
  ASSERT_EQ(table.at("rows").size(), names.size());
  const std::string md = ReadText(out / "comparison.md");
  const auto list = RunCli("list");
  ASSERT_EQ(list.exit_code, 0) << list.out;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(RowOf(table, name)->at("ran_to_end").get<bool>());
    EXPECT_TRUE(table.at("told_about_mass").contains(name));
    EXPECT_NE(md.find("- " + name + ": 1.282 kg; "), std::string::npos);
    const std::string& description = arclmi::controllers::RequireController(name).description;
    EXPECT_NE(list.out.find(name + " "), std::string::npos) << list.out;
    EXPECT_NE(list.out.find(description), std::string::npos) << list.out;
  }
}

TEST(CompareCli, BuiltInNameWithTheFilesControllersAndTheThesisOrdering) {
  // The shipped comparison file lists all three controllers: they are the default.
  const fs::path out = FreshDir("thesis");
  const auto r = RunCli("compare " + Q(Shipped("controller-comparison")) + " --out " + Q(out) +
                        " --no-plots --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json table = ReadJson(out / "comparison.json");
  ASSERT_EQ(table.at("rows").size(), 3u);
  // Section 3.3.1: the ARC-LMI has the smallest altitude error in the gust and after 15 s.
  const json* arc = RowOf(table, "arc-lmi");
  ASSERT_NE(arc, nullptr);
  EXPECT_TRUE(arc->at("completed").get<bool>());
  for (const char* key : {"max_altitude_error_gust_m", "mean_altitude_error_after_m"}) {
    const auto& best = arc->at("best");
    EXPECT_NE(std::find(best.begin(), best.end(), json(key)), best.end()) << key;
  }
  // Same layout as `arclmi run controller-comparison`: one object per controller.
  const json s = ReadJson(out / "summary.json");
  for (const char* c : {"arc-lmi", "direct-adaptive", "drc"}) {
    EXPECT_TRUE(s.contains(c)) << c;
    EXPECT_TRUE(fs::exists(out / c / "log.csv")) << c;
  }

  // A built-in mission by name, two controllers, no turbulence, no seeds.
  const fs::path out2 = FreshDir("delivery");
  const auto r2 = RunCli("compare package-delivery --controllers drc,arc-lmi --out " + Q(out2) +
                         " --no-plots --no-report");
  ASSERT_EQ(r2.exit_code, 0) << r2.out;
  const json t2 = ReadJson(out2 / "comparison.json");
  EXPECT_EQ(t2.at("controllers"), json({"drc", "arc-lmi"}));
  EXPECT_EQ(t2.at("rows")[0].at("controller"), "drc");
  EXPECT_FALSE(t2.contains("seeds"));
  EXPECT_NE(RowOf(t2, "arc-lmi")->at("values").at("mass_estimate_error_5s_after_release"), nullptr);
}

TEST(CompareCli, OverlayFiguresAndTheIndexReport) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path out = FreshDir("figures");
  const auto r = RunCli(
      "compare building-inspection --controllers arc-lmi,direct-adaptive "
      "--seeds 1,42 --out " +
      Q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* seed : {"seed-1", "seed-42"}) {
    for (const char* png :
         {"comparison_position_error.png", "comparison_altitude_error.png",
          "comparison_altitude.png", "comparison_mass.png", "comparison_path.png"}) {
      ASSERT_TRUE(fs::exists(out / seed / png)) << seed << "/" << png;
      EXPECT_GT(fs::file_size(out / seed / png), 5000u) << seed << "/" << png;
    }
    EXPECT_TRUE(fs::exists(out / seed / "report.html"));
    EXPECT_TRUE(fs::exists(out / seed / "arc-lmi" / "report.html"));
  }
  // The top directory has no log of its own: its report is an index with the table, linking
  // every flight's report.
  const std::string html = ReadText(out / "report.html");
  EXPECT_NE(html.find("id=\"comparison\""), std::string::npos);
  EXPECT_NE(html.find("href=\"seed-42/direct-adaptive/report.html\""), std::string::npos);
  EXPECT_NE(html.find("An index of 2 runs"), std::string::npos);
}

TEST(CompareCli, AnInfeasibleStartIsARowAndExitOne) {
  // 6 kg: the hover trim is above the rotor limit; nothing flies, and the table says why.
  const fs::path out = FreshDir("infeasible");
  const auto r = RunCli(
      "compare package-delivery --controllers arc-lmi,drc --payload-kg 6 "
      "--out " +
      Q(out) + " --no-plots --no-report");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const json table = ReadJson(out / "comparison.json");  // committed anyway
  for (const json& row : table.at("rows")) {
    EXPECT_EQ(row.at("status"), "infeasible");
    EXPECT_EQ(row.at("completed"), false);
    EXPECT_TRUE(row.at("best").empty());
  }
  EXPECT_EQ(ReadJson(out / "summary.json").at("status"), "infeasible");
  const std::string md = ReadText(out / "comparison.md");
  EXPECT_NE(md.find("did not complete"), std::string::npos);
  EXPECT_NE(md.find("| infeasible (0/4 wp) |"), std::string::npos) << md;
}

TEST(CompareCli, UnfinishedAndCrashedFlightsAreTheirOwnStatusInTheTable) {
  // The delivery cut at 3 s: every controller is still flying to waypoint 1 (unfinished, a
  // result of the comparison: exit 0); with a 0.5 deg attitude limit they crash (exit 1).
  const fs::path dir = FreshDir("files");
  fs::create_directories(dir);
  std::string yaml = ReadText(Shipped("package-delivery"));
  const std::string key = "duration_s: 60";
  ASSERT_NE(yaml.find(key), std::string::npos);
  yaml.replace(yaml.find(key), key.size(), "duration_s: 3");
  std::ofstream(dir / "short.yaml") << yaml;
  const std::string sim = "simulation:\n";
  yaml.insert(yaml.find(sim) + sim.size(), "  max_tilt_deg: 0.5\n");
  std::ofstream(dir / "crash.yaml") << yaml;

  const fs::path out = FreshDir("unfinished");
  auto r = RunCli("compare " + Q(dir / "short.yaml") + " --controllers arc-lmi,drc --out " +
                  Q(out) + " --no-plots --no-report");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  json table = ReadJson(out / "comparison.json");
  for (const json& row : table.at("rows")) {
    EXPECT_EQ(row.at("status"), "unfinished");
    EXPECT_EQ(row.at("ran_to_end"), true);
    EXPECT_NE(row.at("reason").get<std::string>().find("waypoint 1 of 4 not reached"),
              std::string::npos)
        << row.at("reason");
  }
  EXPECT_EQ(ReadJson(out / "summary.json").at("status"), "unfinished");
  EXPECT_NE(ReadText(out / "comparison.md").find("| unfinished (0/4 wp) |"), std::string::npos);

  const fs::path crash = FreshDir("crash");
  r = RunCli("compare " + Q(dir / "crash.yaml") + " --controllers arc-lmi,drc --out " + Q(crash) +
             " --no-plots --no-report");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  table = ReadJson(crash / "comparison.json");
  for (const json& row : table.at("rows")) EXPECT_EQ(row.at("status"), "crashed");
  EXPECT_EQ(ReadJson(crash / "summary.json").at("status"), "crashed");
}

TEST(CompareCli, BadFlagsAreRefusedBeforeAnythingFlies) {
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  };
  const std::string inspection = Q(Shipped("building-inspection"));
  const Case cases[] = {
      {"compare " + inspection + " --controllers arc-lmi,arc-lmi", 2, "listed twice"},
      {"compare " + inspection + " --controllers arc-lmi,pid", 2, "pid"},
      {"compare " + inspection + " --seeds 1,1", 2, "seeds: 1 is listed twice"},
      {"compare package-delivery --seeds 3", 2, "no Dryden turbulence"},
      {"compare no-such-mission", 2, "unknown mission 'no-such-mission'"},
      {"compare /nonexistent/m.yaml", 4, "cannot read"},
      {"compare " + inspection + " --seeds x", 2, "seeds"},
      {"compare " + inspection + " --payload-kg -1", 2, "payload-kg"},
  };
  for (const Case& c : cases) {
    const fs::path out = FreshDir("bad");
    const auto r = RunCli(c.args + " --out " + Q(out));
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // A broken mission file: exit 3 with its location.
  const fs::path dir = FreshDir("broken");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "m.yaml");
    f << "name: x\nvehicle: iris\nsimulation: {duration_s: -4}\n";
  }
  const auto r = RunCli("compare " + Q(dir / "m.yaml") + " --out " + Q(dir / "out"));
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("m.yaml:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CompareCli, HelpExplainsEveryFlag) {
  const auto r = RunCli("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--controllers", "--seeds", "--out", "--payload-kg", "--no-plots",
                           "--no-report", "--mat", "MISSION", "Exit status"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
