// `arclmi run package-delivery | controller-comparison | building-inspection`: the files written,
// the summary keys of issue 4, the log's units, the figures and the exit codes.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace fs = std::filesystem;

namespace {

struct Cli {
  int exit_code;
  std::string out;  // stdout + stderr
};

Cli RunCli(const std::string& args) {
  const fs::path log =
      fs::temp_directory_path() / ("arclmi_mission_cli_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd =
      std::string("'") + ARCLMI_CLI_PATH + "' " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(log);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, text};
}

fs::path FreshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("arclmi_mission_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

const char* kSummaryKeys[] = {"max_position_error_m",
                              "rms_position_error_m",
                              "max_altitude_error_m",
                              "max_rotor_speed_ratio",
                              "rotor_saturation_fraction",
                              "mass_estimate_final_kg",
                              "true_mass_final_kg",
                              "completed",
                              "status",
                              "sim_time_s",
                              "wall_time_s"};

TEST(MissionCli, PackageDeliveryWritesLogAndSummaryWithoutPlots) {
  const fs::path out = FreshDir("delivery");
  const Cli r = RunCli("run package-delivery --out '" + out.string() + "' --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json s = ReadJson(out / "summary.json");
  for (const char* key : kSummaryKeys) EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["status"], "ok");
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 60.0);
  const auto log = arclmi::report::TimeSeriesLog::ReadCsv(out / "log.csv");
  for (const char* col : {"t_s", "n_m", "e_m", "h_m", "n_d_m", "e_d_m", "h_d_m", "phi_rad",
                          "phi_cmd_rad", "omega1_radps", "omega1_ratio", "wind_n_mps",
                          "mass_true_kg", "mass_estimate_kg", "position_error_m"}) {
    EXPECT_NO_THROW((void)log.ColumnIndex(col)) << col;
  }
  EXPECT_GT(log.rows(), 5000u);  // 100 Hz over 60 s
  // The logged errors never exceed the reported maximum (which also counts pre-restart errors).
  for (double e : log.Column("position_error_m")) {
    EXPECT_LE(e, s["max_position_error_m"].get<double>() + 1e-12);
  }
  EXPECT_TRUE(fs::exists(out / "events.csv"));
  EXPECT_FALSE(fs::exists(out / "path_3d.png"));  // --no-plots
  EXPECT_NE(r.out.find("results in"), std::string::npos);
}

TEST(MissionCli, ComparisonHasOneObjectPerController) {
  const fs::path out = FreshDir("comparison");
  const Cli r = RunCli("run controller-comparison --out '" + out.string() + "' --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json s = ReadJson(out / "summary.json");
  for (const char* controller : {"arc-lmi", "direct-adaptive", "drc"}) {
    ASSERT_TRUE(s.contains(controller)) << controller;
    for (const char* key : kSummaryKeys) EXPECT_TRUE(s[controller].contains(key)) << key;
    EXPECT_TRUE(s[controller].contains("max_altitude_error_gust_m"));
    EXPECT_TRUE(s[controller].contains("mean_altitude_error_after_15s_m"));
    EXPECT_TRUE(fs::exists(out / controller / "log.csv"));
  }
  const auto log = arclmi::report::TimeSeriesLog::ReadCsv(out / "log.csv");
  EXPECT_NO_THROW((void)log.ColumnIndex("altitude_error_direct_adaptive_m"));
}

TEST(MissionCli, InspectionWritesFigures) {
  if (!arclmi::report::GnuplotAvailable()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path out = FreshDir("inspection");
  const Cli r = RunCli("run building-inspection --seed 7 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* png : {"path_3d.png", "altitude.png", "errors.png", "angles.png", "wind.png",
                          "rotors.png", "mass.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png;
    EXPECT_GT(fs::file_size(out / png), 5000u) << png;
  }
  EXPECT_EQ(ReadJson(out / "summary.json")["dryden_seed"], 7);
}

TEST(MissionCli, MissingOutIsAUsageError) {
  EXPECT_EQ(RunCli("run package-delivery").exit_code, 2);
}

}  // namespace
