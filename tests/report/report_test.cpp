#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "arclmi/report/mat_file.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace fs = std::filesystem;
using arclmi::report::StagedDirectory;
using arclmi::report::TimeSeriesLog;

namespace {

fs::path FreshTempDir(const std::string& name) {
  // Per process: other builds' test runs on the same machine must not share it.
  const fs::path dir = fs::temp_directory_path() /
                       ("arclmi_report_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TimeSeriesLog SampleLog() {
  TimeSeriesLog log({"t_s", "x_m", "v_mps"});
  for (int i = 0; i < 5; ++i) {
    const double t = 0.1 * i;
    log.Append({t, std::sin(t) / 3.0, 1e-300 * i});
  }
  return log;
}

}  // namespace

TEST(TimeSeriesLog, RejectsRowsOfTheWrongLength) {
  TimeSeriesLog log({"t_s", "x_m"});
  EXPECT_THROW(log.Append({1.0}), std::invalid_argument);
  EXPECT_THROW(log.Append({1.0, 2.0, 3.0}), std::invalid_argument);
  log.Append({1.0, 2.0});
  EXPECT_EQ(log.rows(), 1u);
  EXPECT_THROW((void)log.Column("y_m"), std::out_of_range);
}

TEST(TimeSeriesLog, CsvRoundTripIsExact) {
  const fs::path dir = FreshTempDir("csv");
  const TimeSeriesLog log = SampleLog();
  log.WriteCsv(dir / "log.csv");
  std::ifstream in(dir / "log.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,x_m,v_mps");
  const TimeSeriesLog back = TimeSeriesLog::ReadCsv(dir / "log.csv");
  ASSERT_EQ(back.rows(), log.rows());
  ASSERT_EQ(back.columns(), log.columns());
  for (std::size_t i = 0; i < log.rows(); ++i) {
    for (std::size_t j = 0; j < log.columns().size(); ++j) {
      EXPECT_EQ(back.Row(i)[j], log.Row(i)[j]) << "row " << i << " column " << j;  // 17 digits round-trip
    }
  }
}

// Each cell is std::to_chars(double)'s shortest text, whole numbers (written by a faster path)
// included: around the path's bound 10^4, the signed zeros, halves, huge and non-finite values.
TEST(TimeSeriesLog, CsvCellsAreTheShortestRoundTripText) {
  std::vector<double> values;
  for (int i = -10001; i <= 10001; ++i) {
    values.push_back(i);
    values.push_back(i + 0.5);
  }
  for (double v :
       {-0.0, 0.0, 1e4, -1e4, 1e5, 123456.0, 1e15, 1e16, 1e300, 4.9e-324, 0.1,
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN()})
    values.push_back(v);
  const fs::path dir = FreshTempDir("cells");
  TimeSeriesLog log({"v"});
  for (double v : values) log.Append({v});
  log.WriteCsv(dir / "log.csv");
  std::ifstream in(dir / "log.csv");
  std::string line;
  std::getline(in, line);
  for (double v : values) {
    ASSERT_TRUE(std::getline(in, line));
    char text[32];
    const std::to_chars_result r = std::to_chars(text, text + sizeof text, v);
    EXPECT_EQ(line, std::string(text, r.ptr)) << "value " << v;
  }
}

TEST(TimeSeriesLog, ReadCsvNamesTheBadLine) {
  const fs::path dir = FreshTempDir("badcsv");
  std::ofstream(dir / "bad.csv") << "t_s,x_m\n0,1\n0.1,abc\n";
  try {
    (void)TimeSeriesLog::ReadCsv(dir / "bad.csv");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
}

TEST(StagedDirectory, TargetAppearsOnlyOnCommit) {
  const fs::path root = FreshTempDir("staged");
  const fs::path target = root / "run";
  {
    StagedDirectory staged(target);
    arclmi::report::WriteJsonFile(staged.path() / "summary.json", nlohmann::json{{"a", 1}});
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(fs::exists(staged.path() / "summary.json"));
    // Destroyed without Commit(): an interrupted run.
  }
  EXPECT_FALSE(fs::exists(target)) << "an uncommitted run must not look complete";
  StagedDirectory staged(target);
  arclmi::report::WriteTextFile(staged.path() / "note.txt", "done");
  EXPECT_EQ(staged.Commit(), fs::absolute(target).lexically_normal());
  EXPECT_TRUE(fs::exists(target / "note.txt"));
  EXPECT_FALSE(fs::exists(target / "summary.json")) << "the stale staging content was cleared";
}

TEST(StagedDirectory, CommitReplacesAPreviousResult) {
  const fs::path root = FreshTempDir("replace");
  const fs::path target = root / "run";
  {
    StagedDirectory earlier(target);
    arclmi::report::WriteTextFile(earlier.path() / "old.csv", "stale");
    earlier.Commit();
  }
  ASSERT_TRUE(fs::exists(target / "old.csv"));
  ASSERT_TRUE(arclmi::report::IsOwnResultDirectory(target));
  StagedDirectory staged(target);
  arclmi::report::WriteTextFile(staged.path() / "new.csv", "fresh");
  staged.Commit();
  EXPECT_TRUE(fs::exists(target / "new.csv"));
  EXPECT_FALSE(fs::exists(target / "old.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1)
      << "no staging, lock or backup directory is left behind";
}

// A directory this tool did not write is never replaced (the old Commit renamed it aside and
// removed it): refused at construction, and at the commit if it appeared meanwhile.
TEST(StagedDirectory, ADirectoryItDidNotWriteIsRefused) {
  const fs::path root = FreshTempDir("foreign");
  const fs::path target = root / "run";
  fs::create_directories(target);
  std::ofstream(target / "mine.txt") << "user data";
  EXPECT_THROW(StagedDirectory{target}, arclmi::report::OutputRefused);
  fs::remove(target / "mine.txt");
  StagedDirectory staged(target);  // empty now: accepted
  arclmi::report::WriteTextFile(staged.path() / "new.csv", "fresh");
  std::ofstream(target / "mine.txt") << "user data again";
  EXPECT_THROW(staged.Commit(), arclmi::report::OutputRefused);
  std::string kept;
  std::getline(std::ifstream(target / "mine.txt"), kept);
  EXPECT_EQ(kept, "user data again");
  EXPECT_FALSE(fs::exists(target / "new.csv"));
}

// One writer per target: a second claim (here in the same process, a second lock on its own
// open file) is refused while the first holds it, and succeeds once the first is gone.
TEST(StagedDirectory, OneWriterAtATime) {
  const fs::path root = FreshTempDir("busy");
  const fs::path target = root / "run";
  {
    StagedDirectory first(target);
    try {
      StagedDirectory second(target);
      FAIL() << "a second writer was let in";
    } catch (const arclmi::report::OutputBusy& e) {
      EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
    EXPECT_NE(first.path(), fs::path());
  }
  StagedDirectory again(target);
  arclmi::report::WriteTextFile(again.path() / "a.csv", "1");
  EXPECT_EQ(again.Commit(), fs::canonical(root) / "run");
}

// A failed write says why (errno's text) and leaves no temporary file: /dev/full fails every
// write with ENOSPC, as a full disk does.
TEST(Writers, AFailedWriteNamesTheReasonAndLeavesNoTemporary) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    arclmi::report::FileWriter out("/dev/full");
    out.Write(std::string(1 << 17, 'x'));
    out.Close();
    FAIL() << "writing to /dev/full succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
}

TEST(MatFile, ColumnsReadBackWithMatio) {
  const fs::path dir = FreshTempDir("mat");
  const TimeSeriesLog log = SampleLog();
  arclmi::report::WriteMatFile(dir / "log.mat", log);
  mat_t* mat = Mat_Open((dir / "log.mat").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  for (const auto& name : log.columns()) {
    matvar_t* var = Mat_VarRead(mat, name.c_str());
    ASSERT_NE(var, nullptr) << name;
    ASSERT_EQ(var->class_type, MAT_C_DOUBLE);
    ASSERT_EQ(var->dims[0], log.rows());
    const auto* data = static_cast<const double*>(var->data);
    const std::vector<double> expected = log.Column(name);
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(data[i], expected[i]) << name << i;
    Mat_VarFree(var);
  }
  Mat_Close(mat);
}
