// `arclmi wind` end to end: exit codes, the CSV header, the summary, error messages.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "arclmi/report/time_series_log.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string err;
};

// 'path' for the shell (appended piecewise: GCC 12 warns falsely on "'" + std::string).
std::string Quote(const fs::path& p) {
  std::string q(1, '\'');
  q.append(p.string());
  q.push_back('\'');
  return q;
}

Result RunWindCli(const std::string& args) {
  const fs::path err =
      fs::temp_directory_path() / ("arclmi_wind_cli_stderr_" + std::to_string(::getpid()) + ".txt");
  std::string cmd = Quote(ARCLMI_CLI_PATH);
  cmd.append(" wind ").append(args).append(" >/dev/null 2>").append(Quote(err));
  const int rc = std::system(cmd.c_str());
  std::stringstream s;
  s << std::ifstream(err).rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

class WindCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per process: CTest runs the tests of this fixture in parallel.
    dir_ = fs::temp_directory_path() / ("arclmi_wind_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(WindCli, WritesCsvAndSummary) {
  const std::string example = std::string(ARCLMI_SOURCE_DIR) + "/examples/wind-example2.yaml";
  const fs::path out = dir_ / "out";
  const Result r =
      RunWindCli(Quote(example) + " --duration-s 20 --dt-s 0.05 --altitude-m 10 --out " +
                 Quote(out) + " --no-plots");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto log = arclmi::report::TimeSeriesLog::ReadCsv(out / "wind.csv");
  ASSERT_GE(log.columns().size(), 4U);
  EXPECT_EQ(log.columns()[0], "t_s");
  EXPECT_EQ(log.columns()[1], "wind_n_mps");
  EXPECT_EQ(log.columns()[2], "wind_e_mps");
  EXPECT_EQ(log.columns()[3], "wind_d_mps");
  EXPECT_EQ(log.rows(), 401U);  // t = 0, 0.05, ..., 20
  // The 7 m/s downward gust holds between 7 s and 12 s (rise 6-7 s): D is dominated by it.
  const auto d = log.Column("wind_d_mps");
  const auto gust = log.Column("gust_d_mps");
  EXPECT_DOUBLE_EQ(gust[200], 7.0);  // t = 10 s
  EXPECT_DOUBLE_EQ(gust[0], 0.0);
  EXPECT_NE(d[200], gust[200]);  // turbulence on top
  nlohmann::json summary;
  std::ifstream(out / "summary.json") >> summary;
  EXPECT_EQ(summary["samples"], 401);
  EXPECT_EQ(summary["wind_std_ned_mps"].size(), 3U);
  EXPECT_NEAR(summary["turbulence"]["low_altitude_bank"]["l_w_m"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(summary["turbulence"]["low_altitude_bank"]["sigma_w_mps"].get<double>(), 0.77, 1e-12);
  EXPECT_FALSE(fs::exists(out / "wind.png"));  // --no-plots
}

TEST_F(WindCli, BadFilesAndFlags) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad)
      << "wind:\n  constant: {speed_mps: 1}\n  turbulence: {model: dryden, w20_mp: 7}\n";
  const std::string out = Quote(dir_ / "o");
  Result r = RunWindCli(Quote(bad) + " --out " + out);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'w20_mps'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  r = RunWindCli(Quote(dir_ / "missing.yaml") + " --out " + out);
  EXPECT_EQ(r.code, 4) << r.err;
  const std::string example = std::string(ARCLMI_SOURCE_DIR) + "/examples/wind-example1.yaml";
  EXPECT_EQ(RunWindCli(Quote(example) + " --out " + out + " --dt-s -1").code, 2);
  EXPECT_EQ(RunWindCli(Quote(example) + " --out " + out + " --dt-s 5 --duration-s 1").code, 2);
  EXPECT_EQ(RunWindCli(Quote(example)).code, 2);  // --out is required
}

}  // namespace
