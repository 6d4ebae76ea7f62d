// The output-directory contract (README "Output directories", report/output_directory.hpp) and
// the failures of a run, tried through the `arclmi` executable as a user would: the findings of
// issue "Results never destroy what was there, and every failure says so".
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/required_tool.hpp"
#include "arclmi/report/gnuplot.hpp"

namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(Slurp(p)); }

// A scratch directory of its own for each test (tests of this binary run in parallel).
fs::path Scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("arclmi_contract_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Child {
  pid_t pid = -1;
  fs::path output;  // stdout and stderr
};

// Starts `arclmi ARGS` in `cwd` (own process group if `group`), its output into a file.
Child Start(const std::vector<std::string>& args, const fs::path& cwd, bool group = false,
            const std::vector<std::string>& env = {}) {
  Child c;
  c.output =
      cwd.parent_path() / (cwd.filename().string() + "-" + std::to_string(std::rand()) + ".out");
  c.pid = ::fork();
  if (c.pid == 0) {
    if (group) ::setpgid(0, 0);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int fd = ::open(c.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(ARCLMI_CLI_PATH));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ARCLMI_CLI_PATH, argv.data());
    ::_exit(127);
  }
  return c;
}

struct Done {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
};

Done Wait(const Child& c) {
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  Done d{WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(c.output)};
  fs::remove(c.output);
  return d;
}

Done RunArclmi(const std::vector<std::string>& args, const fs::path& cwd,
               const std::vector<std::string>& env = {}) {
  return Wait(Start(args, cwd, false, env));
}

// A package-delivery mission file cut to `duration_s` (the shipped file with another duration).
fs::path ShortMission(const fs::path& dir, double duration_s, const std::string& name = "short") {
  std::string text = Slurp(fs::path(ARCLMI_SOURCE_DIR) / "scenarios" / "package-delivery.yaml");
  const std::string key = "duration_s:";
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  const std::size_t end = text.find_first_of(",}\n", at);
  text.replace(at, end - at, key + " " + std::to_string(duration_s));
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

// Every entry below `dir` with its content: to prove a refused attempt changed nothing.
std::vector<std::pair<std::string, std::string>> Snapshot(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.emplace_back(e.path().lexically_relative(dir).string(),
                     e.is_regular_file() ? Slurp(e.path()) : std::string("<dir>"));
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The staging directories (.NAME.partial-*) beside `target`.
std::vector<fs::path> StagingDirs(const fs::path& target) {
  std::vector<fs::path> out;
  std::string prefix = ".";  // appended: GCC 12 warns falsely on "." + name + "..."
  prefix += target.filename().string();
  prefix += ".partial";
  for (const auto& e : fs::directory_iterator(target.parent_path())) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  }
  return out;
}

// CPU seconds (user + system) the process `pid` has used so far, from /proc/PID/stat; a child
// that has used some is past its start (the signal handlers are installed before the work).
double CpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end_of_name = stat.rfind(')');
  if (end_of_name == std::string::npos) return 0.0;
  std::istringstream fields(stat.substr(end_of_name + 2));
  std::string f;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(f);  // utime, stime
  }
  return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// Waits (up to `timeout_s`) until `ready()`; false if it never became true.
template <class F>
bool WaitFor(F ready, int timeout_s = 60) {
  for (int i = 0; i < timeout_s * 200; ++i) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// ------------------------------------------------------------------ finding 1: what --out may be

TEST(OutputContract, ANonEmptyDirectoryItDidNotWriteIsRefusedAndLeftByteIdentical) {
  const fs::path root = Scratch("user-dir");
  const fs::path user = root / "thesis";
  fs::create_directories(user / "figures");
  std::ofstream(user / "thesis.tex") << "\\chapter{Results}\n";
  std::ofstream(user / "figures" / "plot.csv") << "1,2\n";
  const auto before = Snapshot(user);
  const Done d = RunArclmi(
      {"run", "manipulator", "--no-plots", "--no-report", "--duration-s", "0.1", "--out", "thesis"},
      root);
  EXPECT_EQ(d.exit_code, 2) << d.out;
  EXPECT_TRUE(Contains(d.out, "thesis")) << d.out;
  EXPECT_TRUE(Contains(d.out, "arclmi-manifest.json")) << d.out;
  EXPECT_EQ(Snapshot(user), before);
  EXPECT_TRUE(StagingDirs(user).empty());
}

TEST(OutputContract, AFileIsRefused) {
  const fs::path root = Scratch("file");
  std::ofstream(root / "notes.txt") << "keep me\n";
  const Done d = RunArclmi({"run", "manipulator", "--no-plots", "--no-report", "--duration-s",
                            "0.1", "--out", "notes.txt"},
                           root);
  EXPECT_EQ(d.exit_code, 2) << d.out;
  EXPECT_TRUE(Contains(d.out, "notes.txt") && Contains(d.out, "is a file")) << d.out;
  EXPECT_EQ(Slurp(root / "notes.txt"), "keep me\n");
}

// `--out .` would have deleted the working directory with the mission file being flown in it,
// `--out ..` its parent: refused before the flight (the mission would take seconds).
TEST(OutputContract, TheWorkingDirectoryAndItsParentAreRefused) {
  const fs::path root = Scratch("cwd");
  const fs::path work = root / "work";
  fs::create_directories(work);
  const fs::path mission = ShortMission(work, 30.0, "mine");
  std::ofstream(work / "mine.txt") << "keep\n";
  const auto before = Snapshot(root);
  for (const char* out : {".", "..", "./", "../work"}) {
    const Done d = RunArclmi({"run", "mine.yaml", "--no-plots", "--no-report", "--out", out}, work);
    EXPECT_EQ(d.exit_code, 2) << out << ": " << d.out;
    EXPECT_TRUE(Contains(d.out, "working directory")) << out << ": " << d.out;
    EXPECT_FALSE(Contains(d.out, "completed")) << "refused after flying: " << d.out;
  }
  EXPECT_EQ(Snapshot(root), before);
}

TEST(OutputContract, TheDirectoryOfTheInputFileIsRefused) {
  const fs::path root = Scratch("input-dir");
  const fs::path missions = root / "missions";
  fs::create_directories(missions);
  const fs::path mission = ShortMission(missions, 1.0);
  const auto before = Snapshot(missions);
  const Done d =
      RunArclmi({"run", mission.string(), "--no-plots", "--no-report", "--out", missions.string()},
                fs::temp_directory_path());
  EXPECT_EQ(d.exit_code, 2) << d.out;
  EXPECT_TRUE(Contains(d.out, "input file")) << d.out;
  EXPECT_EQ(Snapshot(missions), before);
  // The wind command protects its input file's directory too.
  const fs::path wind = missions / "wind.yaml";
  std::ofstream(wind) << "wind: {constant: {speed_mps: 1.0, from_deg: 0}}\n";
  const Done w = RunArclmi({"wind", wind.string(), "--no-plots", "--out", root.string()}, missions);
  EXPECT_EQ(w.exit_code, 2) << w.out;
}

// Finding 4: `--out /` flew the whole mission, then exited 4 and left `/..partial` behind.
TEST(OutputContract, TheRootAndTheHomeDirectoryAreRefusedBeforeAnyWork) {
  const fs::path root = Scratch("root-home");
  const fs::path home = root / "home";
  fs::create_directories(home);
  const fs::path mission = ShortMission(root, 30.0);
  const Done r =
      RunArclmi({"run", mission.string(), "--no-plots", "--no-report", "--out", "/"}, root);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Contains(r.out, "root directory")) << r.out;
  EXPECT_FALSE(Contains(r.out, "completed")) << r.out;
  EXPECT_FALSE(fs::exists("/..partial"));
  for (const auto& e : fs::directory_iterator("/"))
    EXPECT_EQ(e.path().filename().string().rfind("..partial", 0), std::string::npos) << e.path();
  // HOME (empty here, so only the home rule can refuse it), and an ancestor of it.
  for (const fs::path& out : {home, root}) {
    const Done h = RunArclmi({"run", "manipulator", "--no-plots", "--no-report", "--duration-s",
                              "0.1", "--out", out.string()},
                             fs::temp_directory_path(), {"HOME=" + home.string()});
    EXPECT_EQ(h.exit_code, 2) << out << ": " << h.out;
    EXPECT_TRUE(Contains(h.out, "home directory")) << h.out;
  }
  EXPECT_TRUE(fs::is_empty(home));
}

TEST(OutputContract, ReRunningIntoItsOwnResultsReplacesThem) {
  const fs::path root = Scratch("rerun");
  const std::vector<std::string> args = {"run", "manipulator", "--no-plots",         "--duration-s",
                                         "0.5", "--out",       "results/manipulator"};
  const Done first = RunArclmi(args, root);
  ASSERT_EQ(first.exit_code, 0) << first.out;
  const fs::path out = root / "results" / "manipulator";
  ASSERT_TRUE(fs::exists(out / "arclmi-manifest.json"));
  const nlohmann::json manifest = ReadJson(out / "arclmi-manifest.json");
  std::vector<std::string> listed;
  for (const auto& f : manifest["files"]) listed.push_back(f["path"]);
  for (const char* f : {"log.csv", "summary.json", "report.html"})
    EXPECT_NE(std::find(listed.begin(), listed.end(), f), listed.end()) << f;
  // `arclmi report` rewrites report.html in place; the directory stays replaceable.
  const Done rep = RunArclmi({"report", out.string()}, root);
  ASSERT_EQ(rep.exit_code, 0) << rep.out;
  const Done second = RunArclmi(args, root);
  EXPECT_EQ(second.exit_code, 0) << second.out;
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  // Nothing is left beside it: no staging, no lock, no old copy.
  std::vector<std::string> beside;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    beside.push_back(e.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"manipulator"});
}

TEST(OutputContract, ItsOwnResultsWithAUserFileAddedAreRefused) {
  const fs::path root = Scratch("own-plus-user");
  const std::vector<std::string> args = {"run",          "manipulator", "--no-plots", "--no-report",
                                         "--duration-s", "0.2",         "--out",      "r"};
  ASSERT_EQ(RunArclmi(args, root).exit_code, 0);
  std::ofstream(root / "r" / "my-notes.md") << "important\n";
  const auto before = Snapshot(root / "r");
  const Done d = RunArclmi(args, root);
  EXPECT_EQ(d.exit_code, 2) << d.out;
  EXPECT_TRUE(Contains(d.out, "my-notes.md")) << d.out;
  EXPECT_EQ(Snapshot(root / "r"), before);
}

TEST(OutputContract, AnEmptyDirectoryIsUsed) {
  const fs::path root = Scratch("empty");
  fs::create_directories(root / "r");
  const Done d = RunArclmi(
      {"run", "manipulator", "--no-plots", "--no-report", "--duration-s", "0.2", "--out", "r"},
      root);
  EXPECT_EQ(d.exit_code, 0) << d.out;
  EXPECT_TRUE(fs::exists(root / "r" / "summary.json"));
}

// Finding 5: a symlinked --out was replaced by a real directory. The results now land where the
// link points, and the link stays; a dangling link is refused.
TEST(OutputContract, ASymlinkToADirectoryReceivesTheResultsAndStaysALink) {
  const fs::path root = Scratch("symlink");
  fs::create_directories(root / "disk" / "results");
  fs::create_directory_symlink(root / "disk" / "results", root / "link");
  const Done d = RunArclmi(
      {"run", "manipulator", "--no-plots", "--no-report", "--duration-s", "0.2", "--out", "link"},
      root);
  EXPECT_EQ(d.exit_code, 0) << d.out;
  EXPECT_TRUE(fs::is_symlink(root / "link"));
  EXPECT_TRUE(fs::exists(root / "disk" / "results" / "summary.json"));
  // Again, into the same link: its earlier results are replaced.
  EXPECT_EQ(RunArclmi({"run", "manipulator", "--no-plots", "--no-report", "--duration-s", "0.2",
                       "--out", "link"},
                      root)
                .exit_code,
            0);
  EXPECT_TRUE(fs::is_symlink(root / "link"));
  fs::create_directory_symlink(root / "nowhere", root / "dangling");
  const Done g = RunArclmi({"run", "manipulator", "--no-plots", "--no-report", "--duration-s",
                            "0.2", "--out", "dangling"},
                           root);
  EXPECT_EQ(g.exit_code, 2) << g.out;
  EXPECT_TRUE(Contains(g.out, "does not exist")) << g.out;
  EXPECT_FALSE(fs::exists(root / "nowhere"));
}

// ------------------------------------------------------------------ finding 2: concurrent runs

// Two runs into one --out shared `.NAME.partial`: one could exit 0 with --out missing. Now the
// second is refused at once, naming the first, and the first commits complete results.
TEST(OutputContract, ASecondRunIntoTheSameOutIsRefusedAndTheFirstCommits) {
  const fs::path root = Scratch("concurrent");
  const fs::path out = root / "same";
  const Child first = Start({"run", "package-delivery", "--no-plots", "--out", out.string()}, root);
  ASSERT_TRUE(WaitFor([&] { return !StagingDirs(out).empty(); }));
  const Done second =
      RunArclmi({"run", "package-delivery", "--no-plots", "--out", out.string()}, root);
  const Done done = Wait(first);
  EXPECT_EQ(second.exit_code, 4) << second.out;
  EXPECT_TRUE(Contains(second.out, "pid " + std::to_string(first.pid))) << second.out;
  EXPECT_EQ(done.exit_code, 0) << done.out;
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "arclmi-manifest.json"));
  EXPECT_TRUE(StagingDirs(out).empty());
}

// ------------------------------------------------------------------ finding 3: a full disk

// Runs `arclmi ARGS` in a private mount namespace with a tmpfs of `size` mounted on `dir`, so the
// disk fills while the run writes. nullopt if this machine cannot mount one (no root and no user
// namespaces): the caller skips with the reason.
std::optional<Done> RunOnSmallTmpfs(const fs::path& dir, const std::string& size,
                                    const std::string& args) {
  const fs::path probe = dir.parent_path() / "probe.out";
  const std::string mount = "mount -t tmpfs -o size=" + size + " tmpfs '" + dir.string() + "'";
  // As root: a mount namespace of our own; otherwise a user namespace mapping us to root in it.
  for (const char* unshare : {"unshare -m", "unshare -rm"}) {
    const std::string test =
        std::string(unshare) + " sh -c \"" + mount + "\" > '" + probe.string() + "' 2>&1";
    if (std::system(test.c_str()) != 0) continue;
    const fs::path out = dir.parent_path() / "tmpfs-run.out";
    const std::string cmd = std::string(unshare) + " sh -c \"" + mount + " && cd '" + dir.string() +
                            "' && '" + ARCLMI_CLI_PATH + "' " + args +
                            "; echo exit=\\$?; ls -aR '" + dir.string() + "'; ls -a '" +
                            dir.string() + "'/r 2>&1\" > '" + out.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    Done d{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, Slurp(out)};
    const std::size_t at = d.out.find("exit=");
    d.exit_code = at == std::string::npos ? -1 : std::atoi(d.out.c_str() + at + 5);
    return d;
  }
  return std::nullopt;
}

TEST(OutputContract, ADiskFullWhileFiguresAreDrawnFailsAndCommitsNothing) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path root = Scratch("full-figures");
  const fs::path disk = root / "disk";
  fs::create_directories(disk);
  // Sized from the same run on the real disk: room for every other file (in 4 KiB pages, with
  // four to spare for the lock and the staging marker) and half of the figures, so the log and
  // the summary fit and a PNG does not (gnuplot exits 0 with a truncated file).
  const std::string args = "run manipulator --duration-s 2 --no-report --out r";
  const fs::path sized = root / "sized";
  fs::create_directories(sized);
  ASSERT_EQ(RunArclmi({"run", "manipulator", "--duration-s", "2", "--no-report", "--out", "r"},
                      sized)
                .exit_code,
            0);
  std::uintmax_t other_pages = 4, figure_bytes = 0;
  for (const auto& e : fs::directory_iterator(sized / "r")) {
    if (e.path().extension() == ".png") {
      figure_bytes += e.file_size();
    } else {
      other_pages += (e.file_size() + 4095) / 4096;
    }
  }
  ASSERT_GT(figure_bytes, 3u * 4096u) << "three figures of several pages each";
  const std::string size = std::to_string(other_pages * 4 + figure_bytes / 2 / 1024) + "k";
  const auto d = RunOnSmallTmpfs(disk, size, args);
  if (!d) GTEST_SKIP() << "cannot mount a tmpfs here (needs root or user namespaces)";
  EXPECT_EQ(d->exit_code, 4) << d->out;
  EXPECT_TRUE(Contains(d->out, "No space left on device") || Contains(d->out, "truncated") ||
              Contains(d->out, "incomplete"))
      << d->out;
  EXPECT_TRUE(Contains(d->out, "partial")) << "the leftovers are named: " << d->out;
  EXPECT_TRUE(Contains(d->out, "cannot access")) << "r must not exist: " << d->out;
}

// The report on a full disk: it was a warning, the run committed without report.html (and with
// report.html.tmp) and exited 0. Now a file of the run that cannot be written fails the run.
TEST(OutputContract, ADiskFullWhileTheReportIsWrittenFailsAndCommitsNothing) {
  const fs::path root = Scratch("full-report");
  const fs::path disk = root / "disk";
  fs::create_directories(disk);
  // 2 MiB: the log (~700 KB) and the summary fit, report.html (Plotly alone ~3.5 MB) does not.
  const auto d = RunOnSmallTmpfs(disk, "2m", "run manipulator --duration-s 2 --no-plots --out r");
  if (!d) GTEST_SKIP() << "cannot mount a tmpfs here (needs root or user namespaces)";
  EXPECT_EQ(d->exit_code, 4) << d->out;
  EXPECT_TRUE(Contains(d->out, "No space left on device")) << d->out;
  EXPECT_TRUE(Contains(d->out, "partial")) << "the leftovers are named: " << d->out;
  const std::string listing = d->out.substr(d->out.find("exit="));  // after the run's message
  EXPECT_FALSE(Contains(listing, "report.html")) << "no temporary left: " << listing;
  EXPECT_TRUE(Contains(listing, "log.csv")) << "the staging directory keeps the log: " << listing;
  EXPECT_TRUE(Contains(d->out, "cannot access")) << "r must not exist: " << d->out;
}

// ------------------------------------------------------------------ finding 9: non-finite metrics

// A waypoint at n_m: 1e300 was accepted and the log held `inf` errors while summary.json said
// max and rms errors of 0.0 (the maximum skipped the steps whose error was not finite). Every
// error metric is now null, with the reason, never a number over the finite steps only.
TEST(Metrics, ANonFiniteErrorIsNeverSummarisedAsANumber) {
  const fs::path root = Scratch("non-finite");
  const fs::path mission = root / "far.yaml";
  std::ofstream(mission) << "name: far\nvehicle: iris\ncontroller: {type: arc-lmi}\n"
                            "waypoints:\n  - {n_m: 1e300, e_m: 0, h_m: 10}\n"
                            "start: {n_m: 0, e_m: 0, h_m: 10, psi_deg: 0}\n"
                            "simulation: {duration_s: 0.5}\n";
  const Done d =
      RunArclmi({"run", mission.string(), "--no-plots", "--no-report", "--out", "r"}, root);
  ASSERT_TRUE(fs::exists(root / "r" / "summary.json")) << d.out;
  const nlohmann::json s = ReadJson(root / "r" / "summary.json");
  for (const char* key : {"max_position_error_m", "rms_position_error_m", "max_altitude_error_m",
                          "max_path_deviation_m", "rms_path_deviation_m"}) {
    ASSERT_TRUE(s.contains(key)) << key;
    EXPECT_TRUE(s[key].is_null()) << key << " = " << s[key];
    ASSERT_TRUE(s.contains("null_metrics")) << s.dump(2);
    EXPECT_TRUE(Contains(s["null_metrics"].value(key, ""), "not a finite number"))
        << s["null_metrics"].dump();
  }
  // Every number in the summary is finite (JSON has no inf; nlohmann writes NaN as null).
  for (const auto& [key, v] : s.items()) {
    if (v.is_number_float()) {
      EXPECT_TRUE(std::isfinite(v.get<double>())) << key;
    }
  }
}

// ------------------------------------------------------------------ finding 6: a FIFO

// The design file as a FIFO whose writer writes once, 0.3 s after the reader opened it, and is
// gone: a tool that opens the file twice (a probe, then the read) waits forever on the second
// open. Opened once, it reads the file and designs.
TEST(InputFiles, AFifoIsReadThroughOneOpen) {
  // The finding: a writer that writes the whole file at once and closes (`cat f > fifo`) does so
  // while the first open is held; that open is closed unread, the data are gone, and a second
  // open waits forever for a writer (16 of 20 tries). Each try here: the same writer, and the
  // design must finish (it takes milliseconds; 20 s allows for a loaded machine).
  const fs::path root = Scratch("fifo");
  const std::string text =
      Slurp(fs::path(ARCLMI_SOURCE_DIR) / "examples" / "manipulator-design.yaml");
  for (int attempt = 0; attempt < 5; ++attempt) {
    const fs::path fifo = root / ("design-" + std::to_string(attempt) + ".yaml");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const pid_t writer = ::fork();
    if (writer == 0) {
      ::signal(SIGPIPE, SIG_IGN);
      const int fd = ::open(fifo.c_str(), O_WRONLY);  // waits for the reader's first open
      const ssize_t n = ::write(fd, text.data(), text.size());
      ::close(fd);
      ::_exit(n == static_cast<ssize_t>(text.size()) ? 0 : 1);
    }
    const Child design = Start({"design", fifo.string()}, root);
    int status = 0;
    const bool finished =
        WaitFor([&] { return ::waitpid(design.pid, &status, WNOHANG) == design.pid; }, 20);
    if (!finished) {
      ::kill(design.pid, SIGKILL);
      ::waitpid(design.pid, nullptr, 0);
    }
    ::kill(writer, SIGKILL);
    ::waitpid(writer, nullptr, 0);
    const std::string out = Slurp(design.output);
    ASSERT_TRUE(finished) << "arclmi design hung on the FIFO (try " << attempt + 1 << "): " << out;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
    EXPECT_TRUE(Contains(out, "optimal (verified)")) << out;
  }
}

// ------------------------------------------------------------------ finding 7: signals

// During the report: the staging directory has the summary and the log, the report is next.
TEST(Signals, SigtermWhileTheReportIsWritten) {
  const fs::path root = Scratch("report-term");
  const fs::path mission = ShortMission(root, 20.0);
  const fs::path out = root / "r";
  const Child c = Start({"run", mission.string(), "--no-plots", "--out", out.string()}, root);
  ASSERT_TRUE(WaitFor([&] {
    const auto s = StagingDirs(out);
    return !s.empty() && fs::exists(s.front() / "release.csv");
  }));
  ::kill(c.pid, SIGTERM);
  const Done d = Wait(c);
  EXPECT_EQ(d.exit_code, 143) << d.out;
  EXPECT_FALSE(fs::exists(out)) << d.out;
  const auto staging = StagingDirs(out);
  ASSERT_EQ(staging.size(), 1u) << d.out;
  EXPECT_EQ(ReadJson(staging.front() / "summary.json")["status"], "aborted");
}

// During the flight: SIGINT and SIGTERM stop it at the next monitor step.
void StopDuringTheFlight(int sig, int expected_exit, const std::string& name) {
  const fs::path root = Scratch(name);
  const fs::path mission = ShortMission(root, 600.0);  // minutes of flight: stopped long before
  const fs::path out = root / "r";
  const Child c = Start({"run", mission.string(), "--no-plots", "--out", out.string()}, root);
  ASSERT_TRUE(WaitFor([&] { return !StagingDirs(out).empty(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // flying now
  ::kill(c.pid, sig);
  const Done d = Wait(c);
  EXPECT_EQ(d.exit_code, expected_exit) << d.out;
  EXPECT_FALSE(fs::exists(out)) << "nothing committed: " << d.out;
  const auto staging = StagingDirs(out);
  ASSERT_EQ(staging.size(), 1u) << d.out;
  EXPECT_TRUE(Contains(d.out, staging.front().filename().string())) << "named: " << d.out;
  EXPECT_FALSE(fs::exists(staging.front() / "arclmi-manifest.json"));
  EXPECT_EQ(ReadJson(staging.front() / "summary.json")["status"], "aborted");
}

TEST(Signals, SigintDuringTheFlight) { StopDuringTheFlight(SIGINT, 130, "flight-int"); }
TEST(Signals, SigtermDuringTheFlight) { StopDuringTheFlight(SIGTERM, 143, "flight-term"); }

// While gnuplot draws: system() ignored SIGINT in the caller while the child ran, so a SIGINT to
// the process was lost (exit 0, --out replaced), and one to the process group gave exit 4
// "gnuplot failed (exit 0): ". Now the signal is ours: 130, an aborted summary, nothing committed.
void StopDuringTheFigures(bool whole_group, const std::string& name) {
  ARCLMI_REQUIRE_GNUPLOT();
  const fs::path root = Scratch(name);
  const fs::path mission = ShortMission(root, 60.0);
  const fs::path out = root / "r";
  // Earlier results of its own in --out: an interrupted run must leave them as they were.
  ASSERT_EQ(RunArclmi({"run", "manipulator", "--no-plots", "--no-report", "--duration-s", "0.2",
                       "--out", "r"},
                      root)
                .exit_code,
            0);
  const auto before = Snapshot(out);
  const Child c =
      Start({"run", mission.string(), "--no-report", "--out", out.string()}, root, whole_group);
  // The figures are drawn after the log is written; the first PNG shows gnuplot at work.
  ASSERT_TRUE(WaitFor([&] {
    const auto s = StagingDirs(out);
    if (s.empty()) return false;
    for (const auto& e : fs::directory_iterator(s.front()))
      if (e.path().extension() == ".png") return true;
    return false;
  }));
  ::kill(whole_group ? -c.pid : c.pid, SIGINT);
  const Done d = Wait(c);
  EXPECT_EQ(d.exit_code, 130) << d.out;
  EXPECT_TRUE(Contains(d.out, "SIGINT")) << d.out;
  EXPECT_FALSE(Contains(d.out, "gnuplot failed")) << d.out;
  EXPECT_EQ(Snapshot(out), before) << "the earlier results were replaced: " << d.out;
  const auto staging = StagingDirs(out);
  ASSERT_EQ(staging.size(), 1u) << d.out;
  EXPECT_EQ(ReadJson(staging.front() / "summary.json")["status"], "aborted");
}

TEST(Signals, SigintToTheProcessWhileGnuplotDraws) { StopDuringTheFigures(false, "fig-pid"); }
TEST(Signals, SigintToTheProcessGroupWhileGnuplotDraws) { StopDuringTheFigures(true, "fig-pgrp"); }

// The manipulator's simulation stops at the signal too (it used to run to its end and write
// nothing): 130, its aborted summary in the staging directory, nothing committed.
TEST(Signals, SigintDuringTheManipulatorSimulation) {
  const fs::path root = Scratch("manip-int");
  const fs::path out = root / "r";
  // 2e7 control steps: many seconds of work, stopped long before.
  const Child c = Start({"run", "manipulator", "--duration-s", "20000", "--log-every", "100",
                         "--no-plots", "--no-report", "--out", out.string()},
                        root);
  ASSERT_TRUE(WaitFor([&] { return CpuSeconds(c.pid) >= 0.3; }));
  ::kill(c.pid, SIGINT);
  const Done d = Wait(c);
  EXPECT_EQ(d.exit_code, 130) << d.out;
  EXPECT_FALSE(fs::exists(out)) << "nothing committed: " << d.out;
  const auto staging = StagingDirs(out);
  ASSERT_EQ(staging.size(), 1u) << d.out;
  EXPECT_TRUE(Contains(d.out, staging.front().filename().string())) << "named: " << d.out;
  const nlohmann::json summary = ReadJson(staging.front() / "summary.json");
  EXPECT_EQ(summary["status"], "aborted");
  EXPECT_TRUE(Contains(summary["reason"].get<std::string>(), "SIGINT")) << summary["reason"];
}

// A comparison flies its flights one after the other: a signal during one stops it and the
// later ones are not flown; nothing is committed, the staging directory says aborted.
TEST(Signals, SigtermDuringAComparisonFliesNoFurtherFlight) {
  const fs::path root = Scratch("compare-term");
  const fs::path mission = ShortMission(root, 600.0);
  const fs::path out = root / "r";
  const std::vector<std::string> controllers = {"arc-lmi", "drc", "direct-adaptive", "px4"};
  const Child c = Start({"compare", mission.string(), "--controllers",
                         "arc-lmi,drc,direct-adaptive,px4", "--no-plots", "--no-report", "--out",
                         out.string()},
                        root);
  ASSERT_TRUE(WaitFor([&] { return CpuSeconds(c.pid) >= 0.2; }));
  ::kill(c.pid, SIGTERM);
  const Done d = Wait(c);
  EXPECT_EQ(d.exit_code, 143) << d.out;
  EXPECT_FALSE(fs::exists(out)) << "nothing committed: " << d.out;
  const auto staging = StagingDirs(out);
  ASSERT_EQ(staging.size(), 1u) << d.out;
  EXPECT_EQ(ReadJson(staging.front() / "summary.json")["status"], "aborted");
  std::size_t flown = 0;
  for (const std::string& name : controllers) flown += fs::exists(staging.front() / name) ? 1 : 0;
  EXPECT_LT(flown, controllers.size()) << "every flight was flown after the signal: " << d.out;
}

}  // namespace
