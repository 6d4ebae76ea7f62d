// Figures through gnuplot: one process for several figures, or several processes sharing them,
// draw exactly what each script draws alone (every script starts from gnuplot's defaults); a
// failing script is an error; a stop signal terminates every process.
#include "arclmi/report/gnuplot.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include "../support/required_tool.hpp"
#include "arclmi/report/interrupt.hpp"

namespace fs = std::filesystem;

namespace {

fs::path FreshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("arclmi_gnuplot_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A figure that changes lasting state (log scale, range, an object, multiplot) and one that does
// not set them: drawn after the first in the same process, the second must not inherit them.
std::string StatefulFigure(const std::string& png) {
  return arclmi::report::GnuplotPngPreamble(png, 400, 300) +
         "set logscale y\nset yrange [0.1:100]\nset object 1 rect from 1,1 to 2,2\n"
         "set multiplot layout 2,1\nplot 'data.csv' using 1:2 with lines\n"
         "plot 'data.csv' using 1:3 with lines\nunset multiplot\n";
}
std::string PlainFigure(const std::string& png) {
  return arclmi::report::GnuplotPngPreamble(png, 400, 300) +
         "plot 'data.csv' using 1:2 with lines title 'x^2'\n";
}

void WriteData(const fs::path& dir) {
  std::ofstream f(dir / "data.csv");
  f << "t,a,b\n";
  for (int i = 1; i <= 20; ++i) f << i << "," << i * i << "," << 100.0 / i << "\n";
}

TEST(Gnuplot, OneProcessDrawsWhatEachScriptDrawsAlone) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path alone = FreshDir("alone"), batch = FreshDir("batch");
  WriteData(alone);
  WriteData(batch);
  arclmi::report::RunGnuplot(StatefulFigure("a.png"), alone);
  arclmi::report::RunGnuplot(PlainFigure("b.png"), alone);
  arclmi::report::RunGnuplot({StatefulFigure("a.png"), PlainFigure("b.png")}, batch, 1);
  for (const char* png : {"a.png", "b.png"}) {
    ASSERT_TRUE(fs::exists(batch / png)) << png;
    EXPECT_GT(fs::file_size(batch / png), 1000u) << png;
    EXPECT_EQ(Bytes(alone / png), Bytes(batch / png)) << png << " differs when drawn in a batch";
  }
  // The plain figure really differs from one drawn with the first one's state left over.
  const fs::path leftover = FreshDir("leftover");
  WriteData(leftover);
  arclmi::report::RunGnuplot(StatefulFigure("a.png") + PlainFigure("b.png"), leftover);
  EXPECT_NE(Bytes(alone / "b.png"), Bytes(leftover / "b.png"));
  EXPECT_FALSE(fs::exists(batch / ".figure.gp"));  // the script file is removed
}

// Shared by several processes, each drawing several (stateful ones among them), the figures are
// those each script draws alone, whatever the number of processes.
TEST(Gnuplot, SeveralProcessesDrawWhatEachScriptDrawsAlone) {
  ARCLMI_REQUIRE_GNUPLOT();
  const std::vector<std::string> scripts = {StatefulFigure("a.png"), PlainFigure("b.png"),
                                            StatefulFigure("c.png"), PlainFigure("d.png"),
                                            PlainFigure("e.png")};
  const fs::path alone = FreshDir("alone5");
  WriteData(alone);
  for (const std::string& script : scripts) arclmi::report::RunGnuplot(script, alone);
  for (std::size_t processes : {2u, 3u, 5u}) {
    const fs::path dir = FreshDir("shared" + std::to_string(processes));
    WriteData(dir);
    arclmi::report::RunGnuplot(scripts, dir, processes);
    for (const char* png : {"a.png", "b.png", "c.png", "d.png", "e.png"}) {
      ASSERT_TRUE(fs::exists(dir / png)) << png << " with " << processes << " processes";
      EXPECT_EQ(Bytes(alone / png), Bytes(dir / png)) << png << " with " << processes;
    }
  }
}

TEST(Gnuplot, TheScriptsAreSharedByCostEachOnce) {
  using arclmi::report::ShareGnuplotScripts;
  // Two large figures and three small: the large ones go to different processes.
  const std::string big(200000, '#'), small(100, '#');
  const std::vector<std::string> scripts = {small, big, small, big, small};
  const auto shares = ShareGnuplotScripts(scripts, 2);
  ASSERT_EQ(shares.size(), 2u);
  std::vector<int> seen(scripts.size(), 0);
  for (const auto& share : shares) {
    EXPECT_FALSE(share.empty());
    EXPECT_TRUE(std::is_sorted(share.begin(), share.end()));
    int bigs = 0;
    for (std::size_t i : share) ++seen.at(i), bigs += scripts[i].size() == big.size();
    EXPECT_EQ(bigs, 1) << "each process draws one of the two large figures";
  }
  EXPECT_EQ(seen, std::vector<int>(scripts.size(), 1)) << "every script exactly once";
  EXPECT_EQ(ShareGnuplotScripts(scripts, 2), shares) << "deterministic";
  EXPECT_EQ(ShareGnuplotScripts(scripts, 9).size(), scripts.size()) << "at most one per script";
  EXPECT_TRUE(ShareGnuplotScripts({}, 0).empty());
  EXPECT_THROW((void)ShareGnuplotScripts(scripts, 0), std::invalid_argument);
  EXPECT_GE(arclmi::report::GnuplotProcessCount(8), 1u);
  EXPECT_LE(arclmi::report::GnuplotProcessCount(3), 3u);
  EXPECT_EQ(arclmi::report::GnuplotProcessCount(0), 0u);
}

// A stop signal while the processes draw terminates every one of them: each script writes
// started_<i> and then waits 30 s before writing late_<i>; the call returns only once its
// processes are gone, so a late_<i> file after it would be a process that was not stopped.
TEST(Gnuplot, AStopSignalTerminatesEveryProcess) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path dir = FreshDir("stop");
  std::vector<std::string> scripts;
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i);
    scripts.push_back("set print 'started_" + n + "'\nprint 1\nunset print\npause 30\n" +
                      "set print 'late_" + n + "'\nprint 1\nunset print\n");
  }
  std::optional<arclmi::report::StopSignals> stop_signals(std::in_place);
  const pthread_t caller = ::pthread_self();
  std::thread signaller([&] {
    // Once both processes run (a 60 s limit for a loaded machine), SIGINT to the drawing thread.
    for (int k = 0; k < 6000; ++k) {
      if (fs::exists(dir / "started_0") && fs::exists(dir / "started_1")) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::pthread_kill(caller, SIGINT);
  });
  try {
    arclmi::report::RunGnuplot(scripts, dir, 2);
    signaller.join();
    FAIL() << "no Interrupted";
  } catch (const arclmi::report::Interrupted& e) {
    signaller.join();
    EXPECT_EQ(e.signal(), SIGINT);
  }
  EXPECT_TRUE(fs::exists(dir / "started_0") && fs::exists(dir / "started_1"))
      << "both processes ran";
  EXPECT_FALSE(fs::exists(dir / "late_0")) << "process 0 was not terminated";
  EXPECT_FALSE(fs::exists(dir / "late_1")) << "process 1 was not terminated";
  stop_signals.emplace();  // a new one starts with no signal recorded: later tests draw
}

TEST(Gnuplot, AFailingScriptInABatchIsAnError) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path dir = FreshDir("fail");
  WriteData(dir);
  try {
    arclmi::report::RunGnuplot({PlainFigure("ok.png"), "plot 'no-such-file.csv' using 1:2\n"}, dir);
    FAIL() << "a failing script was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-file.csv"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(arclmi::report::RunGnuplot(std::vector<std::string>{}, dir));  // nothing to do
}

// Finding 13: "gnuplot failed (exit 1): " carried no detail. gnuplot's own message is kept, with
// the script line it names.
TEST(Gnuplot, AFailureCarriesGnuplotsMessageAndTheScriptLine) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path dir = FreshDir("message");
  WriteData(dir);
  try {
    arclmi::report::RunGnuplot(PlainFigure("a.png") + "plot undefined_function_xyz(x)\n", dir);
    FAIL() << "a failing script was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("undefined function"), std::string::npos) << what;
    EXPECT_NE(what.find("plot undefined_function_xyz(x)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

// Finding 3: gnuplot's cairo terminal ignores a failed write and exits 0 with a truncated PNG.
// Each figure a script names is checked to be a complete PNG.
TEST(Gnuplot, AnIncompleteFigureIsAnError) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path dir = FreshDir("incomplete");
  WriteData(dir);
  // The script draws a.png, then replaces it with a truncated copy (as a full disk leaves it).
  const std::string script =
      PlainFigure("a.png") + "unset output\nsystem('head -c 100 a.png > b && mv b a.png')\n";
  try {
    arclmi::report::RunGnuplot(script, dir);
    FAIL() << "a truncated PNG was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a.png is truncated"), std::string::npos) << e.what();
  }
}

// The guard of the tests above: a missing tool is a failure when CI is set, never a silent skip.
void NeedsAMissingTool() { ARCLMI_REQUIRE_TOOL(false, "no-such-tool"); }

class ScopedCi {
 public:
  explicit ScopedCi(const char* value) {
    if (const char* old = std::getenv("CI")) saved_ = old, had_ = true;
    if (value) {
      ::setenv("CI", value, 1);
    } else {
      ::unsetenv("CI");
    }
  }
  ~ScopedCi() {
    if (had_) {
      ::setenv("CI", saved_.c_str(), 1);
    } else {
      ::unsetenv("CI");
    }
  }
  ScopedCi(const ScopedCi&) = delete;
  ScopedCi& operator=(const ScopedCi&) = delete;

 private:
  std::string saved_;
  bool had_ = false;
};

TEST(RequiredTool, AMissingToolFailsWhenCiIsSet) {
  {
    const ScopedCi ci("true");
    EXPECT_TRUE(arclmi::testing::InCi());
    EXPECT_FATAL_FAILURE(NeedsAMissingTool(), "no-such-tool is missing and CI is set");
  }
  {
    const ScopedCi ci("1");
    EXPECT_TRUE(arclmi::testing::InCi());
  }
  for (const char* off : {static_cast<const char*>(nullptr), "", "false", "0"}) {
    const ScopedCi ci(off);
    EXPECT_FALSE(arclmi::testing::InCi()) << (off ? off : "(unset)");
  }
}

}  // namespace
