// `arclmi run package-delivery | controller-comparison | building-inspection`: the files written,
// the summary keys of issue 4, the log's units, the figures and the exit codes.
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "../support/required_tool.hpp"
#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace fs = std::filesystem;

namespace {

using Cli = arclmi::testing::CliResult;
using arclmi::testing::RunCli;

fs::path FreshDir(const std::string& name) {
  return arclmi::testing::FreshDir("arclmi_mission_cli", name);
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
  const Cli r = RunCli("run package-delivery --out '" + out.string() + "' --no-plots --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_FALSE(fs::exists(out / "report.html"));   // --no-report
  EXPECT_FALSE(fs::exists(out / "log.mat"));       // only with --mat
  EXPECT_EQ(r.out.find('\r'), std::string::npos);  // no progress line when piped
  const nlohmann::json s = ReadJson(out / "summary.json");
  for (const char* key : kSummaryKeys) EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["status"], "completed");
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
    EXPECT_TRUE(fs::exists(out / controller / "report.html")) << controller;
    EXPECT_EQ(s[controller]["status"], "completed");
  }
  EXPECT_EQ(s["status"], "completed");
  EXPECT_TRUE(fs::exists(out / "report.html"));
  const auto log = arclmi::report::TimeSeriesLog::ReadCsv(out / "log.csv");
  EXPECT_NO_THROW((void)log.ColumnIndex("altitude_error_direct_adaptive_m"));
}

TEST(MissionCli, InspectionWritesFigures) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path out = FreshDir("inspection");
  const Cli r = RunCli("run building-inspection --seed 7 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* png : {"path_3d.png", "altitude.png", "errors.png", "angles.png", "wind.png",
                          "rotors.png", "mass.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png;
    EXPECT_GT(fs::file_size(out / png), 5000u) << png;
  }
  const nlohmann::json s = ReadJson(out / "summary.json");
  EXPECT_EQ(s["dryden_seed"], 7);
  // The building for the report's 3-D scene, [N, E, h] corners (missions.cpp: N -6..9, E 1..16).
  ASSERT_TRUE(s.contains("building"));
  EXPECT_EQ(s["building"]["min_m"], nlohmann::json({-6.0, 1.0, 0.0}));
  EXPECT_EQ(s["building"]["max_m"], nlohmann::json({9.0, 16.0, 20.0}));
  // The run renders its report from the log in memory: the page is the one `arclmi report`
  // renders from the log.csv it wrote (the CSV's numbers read back to the same doubles).
  ASSERT_TRUE(fs::exists(out / "report.html"));
  const std::string by_the_run = Slurp(out / "report.html");
  const Cli again = RunCli("report '" + out.string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(Slurp(out / "report.html") == by_the_run)
      << "report.html differs when rendered from log.csv";
}

// The shipped delivery with the attitude limit at 0.5 deg: it crashes at its first manoeuvre.
// The text of scenarios/package-delivery.yaml.
std::string ShippedDeliveryYaml() {
  std::ifstream in(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/package-delivery.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path CrashingMissionFile(const fs::path& dir) {
  fs::create_directories(dir);
  std::string yaml = ShippedDeliveryYaml();
  const std::string section = "simulation:\n";
  const std::size_t at = yaml.find(section);
  EXPECT_NE(at, std::string::npos);
  yaml.insert(at + section.size(), "  max_tilt_deg: 0.5\n");
  const fs::path file = dir / "crashing-delivery.yaml";
  std::ofstream(file) << yaml;
  return file;
}

// A crash: the run ends with status crashed, a reason and the time, keeps the log up to the
// crash, commits its directory (report.html, log.mat) and exits 1.
TEST(MissionCli, ACrashHasStatusTimeAndLogAndExit1) {
  const fs::path out = FreshDir("crash");
  const fs::path file = CrashingMissionFile(FreshDir("crash-file"));
  const Cli r = RunCli("run '" + file.string() + "' --mat --no-plots --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.out;
  const nlohmann::json s = ReadJson(out / "summary.json");
  EXPECT_EQ(s["status"], "crashed");
  EXPECT_EQ(s["completed"], false);
  EXPECT_NE(s["reason"].get<std::string>().find("tilt"), std::string::npos) << s["reason"];
  const double crash_t = s["time_s"].get<double>();
  EXPECT_LT(crash_t, 60.0);
  const auto log = arclmi::report::TimeSeriesLog::ReadCsv(out / "log.csv");
  ASSERT_GT(log.rows(), 1u);
  EXPECT_NEAR(log.Column("t_s").back(), crash_t, 0.011);  // logged up to the crash (100 Hz)
  EXPECT_TRUE(fs::exists(out / "report.html"));
  // log.mat: a MAT 5 file (128-byte header ending in version 0x0100 and the endian mark "IM"
  // or "MI") with data after it.
  ASSERT_TRUE(fs::exists(out / "log.mat"));
  EXPECT_GT(fs::file_size(out / "log.mat"), 128u);
  std::ifstream mat(out / "log.mat", std::ios::binary);
  std::string head(128, '\0');
  mat.read(head.data(), 128);
  const std::string mark = head.substr(126, 2);
  EXPECT_TRUE(mark == "IM" || mark == "MI") << mark;
  EXPECT_NE(r.out.find("FAILED (crashed): tilt"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << r.out;  // no progress line when piped
}

// Issue 10 item 6: a package too heavy for the rotors to hover (3 kg: the hover trim is ~1.05 of
// the rotor limit) is infeasible before flying, with the numbers; committed (summary,
// report.html), exit 1.
TEST(MissionCli, AStartBeyondTheRotorLimitIsInfeasibleAndExit1) {
  const fs::path out = FreshDir("infeasible");
  const Cli r = RunCli("run package-delivery --payload-kg 3 --no-plots --out '" + out.string() +
                       "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const nlohmann::json s = ReadJson(out / "summary.json");
  EXPECT_EQ(s["status"], "infeasible");
  EXPECT_EQ(s["stop"], "hover-beyond-rotor-limit");
  EXPECT_EQ(s["completed"], false);
  EXPECT_GT(s["start_hover_rotor_speed_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(s["max_position_error_m"].is_null());
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_NE(r.out.find("FAILED (infeasible): the start's hover trim needs a rotor at"),
            std::string::npos)
      << r.out;
}

// Ran to the end without finishing its mission: unfinished, with the waypoint, exit 1.
TEST(MissionCli, AnUnfinishedMissionSaysWhereAndExit1) {
  const fs::path dir = FreshDir("unfinished-file");
  fs::create_directories(dir);
  std::string yaml = ShippedDeliveryYaml();
  const std::string key = "duration_s: 60";
  ASSERT_NE(yaml.find(key), std::string::npos);
  yaml.replace(yaml.find(key), key.size(), "duration_s: 3");
  std::ofstream(dir / "short.yaml") << yaml;
  const fs::path out = FreshDir("unfinished");
  const Cli r = RunCli("run '" + (dir / "short.yaml").string() + "' --no-plots --no-report --out '" +
                       out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const nlohmann::json s = ReadJson(out / "summary.json");
  EXPECT_EQ(s["status"], "unfinished");
  EXPECT_EQ(s["completed"], false);
  EXPECT_NE(r.out.find("FAILED (unfinished): waypoint 1 of 4 not reached; closest "),
            std::string::npos)
      << r.out;
}

TEST(MissionCli, NegativePayloadIsAUsageError) {
  const fs::path out = FreshDir("negative");
  EXPECT_EQ(RunCli("run package-delivery --payload-kg -1 --out '" + out.string() + "'").exit_code,
            2);
  EXPECT_FALSE(fs::exists(out));
}

// SIGINT during the flight: exit 130, the target never appears, the staging directory keeps the
// log so far and a summary with status aborted. The signal is sent once the staging directory
// exists (the handler is installed before it is created), so the run is mid-flight.
TEST(MissionCli, SigintLeavesOnlyTheStagingDirectory) {
  const fs::path out = FreshDir("interrupted");
  // The staging directory is .interrupted.partial-<pid>-<random>, unique per process.
  auto find_staging = [&]() -> fs::path {
    for (const auto& e : fs::directory_iterator(out.parent_path())) {
      if (e.path().filename().string().rfind(".interrupted.partial-", 0) == 0) return e.path();
    }
    return {};
  };
  for (fs::path old = find_staging(); !old.empty(); old = find_staging()) fs::remove_all(old);
  fs::path staging;
  const fs::path text = out.parent_path() / "interrupted.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(text.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(ARCLMI_CLI_PATH, ARCLMI_CLI_PATH, "run", "package-delivery", "--no-plots", "--out",
            out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 2000 && (staging = find_staging()).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(staging));
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  std::ifstream in(text);
  const std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << said;  // exited, not killed (no core dump)
  EXPECT_EQ(WEXITSTATUS(status), 130) << said;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(said.find(staging.filename().string()), std::string::npos) << said;
  ASSERT_TRUE(fs::exists(staging / "log.csv")) << said;
  EXPECT_EQ(ReadJson(staging / "summary.json")["status"], "aborted");
  fs::remove_all(staging);
}

// On a terminal the run shows a `\r` percentage line on stderr (piped it does not: the tests
// above capture into a file and find no '\r').
TEST(MissionCli, ProgressLineOnATerminal) {
  const fs::path out = FreshDir("tty");
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(ARCLMI_CLI_PATH, ARCLMI_CLI_PATH, "run", "package-delivery", "--no-plots",
            "--no-report", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string seen;
  char buf[512];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) seen.append(buf, n);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ::close(master);
  ASSERT_TRUE(WIFEXITED(status)) << seen;
  EXPECT_EQ(WEXITSTATUS(status), 0) << seen;  // the shipped delivery completes
  EXPECT_NE(seen.find("\rpackage-delivery:"), std::string::npos) << seen;
  EXPECT_NE(seen.find(" %"), std::string::npos) << seen;
}

// Issue 5 item 1: `arclmi run scenarios/package-delivery.yaml` gives the built-in's result.
TEST(MissionCli, ShippedFileGivesTheBuiltInResult) {
  const fs::path by_name = FreshDir("by_name"), by_file = FreshDir("by_file");
  const std::string flags = " --no-plots --no-report --out '";
  ASSERT_EQ(RunCli("run package-delivery" + flags + by_name.string() + "'").exit_code, 0);
  const std::string file = std::string(ARCLMI_SOURCE_DIR) + "/scenarios/package-delivery.yaml";
  const Cli r = RunCli("run '" + file + "'" + flags + by_file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json a = ReadJson(by_name / "summary.json"), b = ReadJson(by_file / "summary.json");
  for (const char* machine : {"wall_time_s", "cpu_time_s"}) a.erase(machine), b.erase(machine);
  EXPECT_EQ(a, b);
}

TEST(MissionCli, BadMissionFileIsExit3MissingIsExit4) {
  const fs::path dir = FreshDir("files");
  fs::create_directories(dir);
  { std::ofstream(dir / "bad.yaml") << "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\nwnd: {}\n"; }
  const fs::path out = dir / "out";
  const Cli bad = RunCli("run '" + (dir / "bad.yaml").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(bad.exit_code, 3) << bad.out;
  EXPECT_NE(bad.out.find("bad.yaml:3:1"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("wind"), std::string::npos) << bad.out;  // the suggestion
  EXPECT_EQ(
      RunCli("run '" + (dir / "none.yaml").string() + "' --out '" + out.string() + "'").exit_code,
      4);
  EXPECT_EQ(RunCli("run no-such-mission --out '" + out.string() + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(MissionCli, ListShowsEveryShippedMission) {
  const Cli r = RunCli("list");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* name :
       {"manipulator", "package-delivery", "controller-comparison", "building-inspection"}) {
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + name + " "), std::string::npos)
        << name << r.out;
  }
}

TEST(MissionCli, MissingOutIsAUsageError) {
  EXPECT_EQ(RunCli("run package-delivery").exit_code, 2);
}

}  // namespace
