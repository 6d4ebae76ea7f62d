// gnuplot as a child process: posix_spawnp (no shell, no system(): the caller keeps its signals),
// the script on its stdin, its stderr kept for the message, every PNG checked afterwards.
#include "arclmi/report/gnuplot.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "arclmi/report/interrupt.hpp"

extern char** environ;

namespace arclmi::report {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxKeptStderrBytes = 4096;

std::string Errno(int err) { return std::strerror(err); }

// The directories of PATH that hold an executable `name`.
bool OnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p)) return true;
  }
  return false;
}

// The figure files a script writes: its `set output '<file>'` lines.
std::vector<std::string> OutputFiles(const std::string& script) {
  static const std::regex kSetOutput(R"(set\s+output\s+['"]([^'"]+)['"])");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), kSetOutput);
       it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

// Why `png` is not a complete PNG file (signature, an IHDR, and an IEND chunk at the end), or "".
std::string PngProblem(const fs::path& png) {
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                              '\r', '\n', 0x1a, '\n'};
  static constexpr std::array<unsigned char, 12> kIend = {0,   0,   0,    0,    'I',  'E',
                                                          'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::error_code ec;
  if (!fs::is_regular_file(png, ec)) return "was not written";
  const std::uintmax_t size = fs::file_size(png, ec);
  if (ec || size < kSignature.size() + kIend.size() + 25)
    return "is incomplete (" + std::to_string(size) + " bytes)";
  std::ifstream in(png, std::ios::binary);
  std::array<unsigned char, 8> head{};
  std::array<unsigned char, 12> tail{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  in.seekg(-static_cast<std::streamoff>(tail.size()), std::ios::end);
  in.read(reinterpret_cast<char*>(tail.data()), tail.size());
  if (!in) return "cannot be read back";
  if (head != kSignature) return "is not a PNG file";
  if (tail != kIend) return "is truncated (" + std::to_string(size) + " bytes, no IEND chunk)";
  return "";
}

std::string FreeSpace(const fs::path& dir) {
  struct statvfs vfs {};
  if (::statvfs(dir.c_str(), &vfs) != 0) return "";
  const unsigned long long free_bytes =
      static_cast<unsigned long long>(vfs.f_bavail) * static_cast<unsigned long long>(vfs.f_frsize);
  return "; " + std::to_string(free_bytes) + " bytes free on its file system";
}

// gnuplot's stderr, trimmed, with the script line it names ("/dev/stdin" line N: ...).
std::string Detail(const std::string& err, const std::string& script) {
  std::string text = err;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  while (!text.empty() && text.front() == '\n') text.erase(0, 1);
  static const std::regex kLine(R"(line (\d+):)");
  std::smatch m;
  if (std::regex_search(text, m, kLine)) {
    const long n = std::strtol(m[1].str().c_str(), nullptr, 10);
    std::stringstream lines(script);
    std::string line;
    for (long i = 1; std::getline(lines, line); ++i) {
      if (i == n) {
        text += " [script line " + std::to_string(n) + ": " + line + "]";
        break;
      }
    }
  }
  if (text.empty()) return "(gnuplot printed nothing on stderr)";
  std::string one_line;
  for (char c : text) one_line += c == '\n' ? ' ' : c;
  return one_line;
}

// SIGPIPE blocked in this thread while we write to the child (it may exit early on an error):
// the write then fails with EPIPE instead of killing the process. A pending SIGPIPE is consumed.
class BlockSigpipe {
 public:
  BlockSigpipe() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockSigpipe() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    const timespec zero{0, 0};
    while (sigtimedwait(&set, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  BlockSigpipe(const BlockSigpipe&) = delete;
  BlockSigpipe& operator=(const BlockSigpipe&) = delete;

 private:
  sigset_t old_{};
};

struct Fd {
  int fd = -1;
  Fd() = default;
  Fd(Fd&& o) noexcept : fd(std::exchange(o.fd, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) Close(), fd = std::exchange(o.fd, -1);
    return *this;
  }
  ~Fd() { Close(); }
  void Close() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

// One gnuplot process: its script on stdin (fed as it reads), its stderr kept for the message.
struct Child {
  std::string script;
  pid_t pid = -1;
  Fd in;   // our end of its stdin; closed once the script is written
  Fd err;  // our end of its stderr; closed at its end of file
  std::size_t written = 0;
  std::string stderr_text;
  int status = 0;
  bool reaped = false;
};

// The children of one RunGnuplot call: whatever ends the call (an error, an exception, a stop
// signal), none is left running or unreaped.
class Children {
 public:
  explicit Children(std::vector<std::string> scripts) {
    list_.resize(scripts.size());
    for (std::size_t i = 0; i < scripts.size(); ++i) list_[i].script = std::move(scripts[i]);
  }
  ~Children() {
    for (Child& c : list_) {
      if (c.pid > 0 && !c.reaped) {
        ::kill(c.pid, SIGTERM);
        while (::waitpid(c.pid, nullptr, 0) < 0 && errno == EINTR) {
        }
      }
    }
  }
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;
  std::vector<Child>& list() { return list_; }
  void TerminateAll() {
    for (Child& c : list_)
      if (c.pid > 0 && !c.reaped) ::kill(c.pid, SIGTERM);
  }

 private:
  std::vector<Child> list_;
};

// Spawns gnuplot reading `child.script` from a pipe in `workdir`, its stdout to /dev/null, its
// stderr to a pipe; SIGINT, SIGTERM and SIGPIPE at their defaults and none blocked in it.
void Spawn(Child& child, const fs::path& workdir) {
  Fd in_read, err_write;
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::runtime_error("cannot start gnuplot: " + Errno(errno));
  in_read.fd = p[0], child.in.fd = p[1];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::runtime_error("cannot start gnuplot: " + Errno(errno));
  child.err.fd = p[0], err_write.fd = p[1];
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_read.fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_write.fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, workdir.c_str());
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  char arg0[] = "gnuplot";
  char arg1[] = "/dev/stdin";  // a file argument: its errors name the line
  char* argv[] = {arg0, arg1, nullptr};
  const int spawned = ::posix_spawnp(&child.pid, "gnuplot", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (spawned != 0) {
    child.pid = -1;
    throw std::runtime_error("cannot start gnuplot: " + Errno(spawned));
  }
  ::fcntl(child.in.fd, F_SETFL, O_NONBLOCK);
}

// Writes what the child's stdin takes now; closes it when the script is written or the child
// stopped reading (EPIPE: its stderr says why).
void FeedScript(Child& c) {
  const ssize_t n = ::write(c.in.fd, c.script.data() + c.written, c.script.size() - c.written);
  if (n > 0) c.written += static_cast<std::size_t>(n);
  if ((n < 0 && errno != EAGAIN && errno != EINTR) || c.written == c.script.size()) c.in.Close();
}

// Reads what the child wrote on stderr, keeping the last kMaxKeptStderrBytes or so.
void CollectStderr(Child& c) {
  char buf[4096];
  const ssize_t n = ::read(c.err.fd, buf, sizeof buf);
  if (n > 0) {
    c.stderr_text.append(buf, static_cast<std::size_t>(n));
    if (c.stderr_text.size() > 2 * kMaxKeptStderrBytes)
      c.stderr_text.erase(0, c.stderr_text.size() - kMaxKeptStderrBytes);
  } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
    c.err.Close();
  }
}

// Feeds every script and collects every stderr until all children closed it. A stop signal
// terminates them all; the poll wakes at least every kPollMs so that a signal delivered to
// another thread of the process is seen too.
void Pump(Children& children) {
  constexpr int kPollMs = 100;
  bool stopped = false;
  std::vector<pollfd> fds;
  std::vector<std::pair<Child*, bool>> owner;  // (child, is its stdin)
  for (;;) {
    if (StopSignal() != 0 && !stopped) children.TerminateAll(), stopped = true;
    fds.clear(), owner.clear();
    for (Child& c : children.list()) {
      if (c.err.fd >= 0) fds.push_back({c.err.fd, POLLIN, 0}), owner.emplace_back(&c, false);
      if (c.in.fd >= 0) fds.push_back({c.in.fd, POLLOUT, 0}), owner.emplace_back(&c, true);
    }
    if (fds.empty()) return;
    if (::poll(fds.data(), fds.size(), kPollMs) < 0) {
      if (errno == EINTR) continue;
      children.TerminateAll();
      return;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      auto [c, is_stdin] = owner[i];
      if (is_stdin) {
        FeedScript(*c);
      } else {
        CollectStderr(*c);
      }
    }
  }
}

// Waits for every child (a stop signal meanwhile terminates those still running).
void Reap(Children& children) {
  for (Child& c : children.list()) {
    c.in.Close();
    while (::waitpid(c.pid, &c.status, 0) < 0) {
      if (errno != EINTR) throw std::runtime_error("cannot wait for gnuplot: " + Errno(errno));
      if (StopSignal() != 0) children.TerminateAll();
    }
    c.reaped = true;
  }
}

// Throws if the child failed, or exited 0 leaving a figure it names incomplete.
void CheckOutcome(Child& c, const fs::path& workdir) {
  std::string& err = c.stderr_text;
  if (err.size() > kMaxKeptStderrBytes) err.erase(0, err.size() - kMaxKeptStderrBytes);
  if (WIFSIGNALED(c.status)) {
    throw std::runtime_error("gnuplot was killed by signal " + std::to_string(WTERMSIG(c.status)) +
                             ": " + Detail(err, c.script));
  }
  if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) {
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(WEXITSTATUS(c.status)) +
                             "): " + Detail(err, c.script));
  }
  // gnuplot's cairo terminals do not report a failed write (a full disk): check every figure.
  for (const std::string& file : OutputFiles(c.script)) {
    if (fs::path(file).extension() != ".png") continue;
    if (const std::string problem = PngProblem(workdir / file); !problem.empty()) {
      throw std::runtime_error("figure " + (workdir / file).string() + " " + problem +
                               " after gnuplot exited 0" + FreeSpace(workdir));
    }
  }
}

// Runs each script in its own gnuplot process, all at once, in `workdir`.
void RunProcesses(std::vector<std::string> scripts, const fs::path& workdir) {
  ThrowIfInterrupted("drawing the figures");
  BlockSigpipe no_sigpipe;
  Children children(std::move(scripts));
  for (Child& c : children.list()) Spawn(c, workdir);
  Pump(children);
  Reap(children);
  ThrowIfInterrupted("drawing the figures");
  for (Child& c : children.list()) CheckOutcome(c, workdir);  // the first failure in order
}

// Several figure scripts as one script for one process, each from gnuplot's defaults.
std::string Batch(const std::vector<const std::string*>& scripts) {
  std::string all;
  for (const std::string* script : scripts) {
    if (!all.empty()) all += "\nunset output\nreset\n";
    all += *script;
  }
  return all + "\nunset output\n";
}

}  // namespace

bool GnuplotAvailable() { return OnPath("gnuplot"); }

std::size_t GnuplotProcessCount(std::size_t script_count) {
  // A process beyond the first pays its start-up (~0.07 s CPU) for a core it finds idle: on a
  // busy machine it only adds that cost. Idle: the hardware threads the 1-minute load leaves.
  const long cores = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  long idle = cores;
  if (double load = 0.0; ::getloadavg(&load, 1) == 1 && std::isfinite(load))
    idle = std::clamp(cores - static_cast<long>(load), 1L, cores);
  return std::min(script_count, static_cast<std::size_t>(idle));
}

std::vector<std::vector<std::size_t>> ShareGnuplotScripts(const std::vector<std::string>& scripts,
                                                          std::size_t processes) {
  if (processes == 0 && !scripts.empty())
    throw std::invalid_argument("ShareGnuplotScripts: 0 processes for " +
                                std::to_string(scripts.size()) + " scripts");
  // The largest first, each to the least loaded process (ties: the lowest); a figure's cost
  // taken as its bytes plus a fixed kFigureBytes for its picture's rendering and PNG encoding.
  constexpr std::size_t kFigureBytes = 64 * 1024;
  std::vector<std::size_t> order(scripts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return scripts[a].size() > scripts[b].size();
  });
  std::vector<std::vector<std::size_t>> shares(std::min(processes, scripts.size()));
  std::vector<std::size_t> load(shares.size(), 0);
  for (std::size_t i : order) {
    const std::size_t p =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shares[p].push_back(i);
    load[p] += scripts[i].size() + kFigureBytes;
  }
  for (auto& share : shares) std::sort(share.begin(), share.end());  // drawn in the given order
  return shares;
}

void RunGnuplot(const std::string& script, const fs::path& workdir) {
  RunProcesses({script}, workdir);
}

void RunGnuplot(const std::vector<std::string>& scripts, const fs::path& workdir) {
  RunGnuplot(scripts, workdir, GnuplotProcessCount(scripts.size()));
}

void RunGnuplot(const std::vector<std::string>& scripts, const fs::path& workdir,
                std::size_t processes) {
  std::vector<std::string> batches;
  for (const auto& share : ShareGnuplotScripts(scripts, processes)) {
    std::vector<const std::string*> mine;
    for (std::size_t i : share) mine.push_back(&scripts[i]);
    batches.push_back(Batch(mine));
  }
  if (!batches.empty()) RunProcesses(std::move(batches), workdir);
}

std::string GnuplotPngPreamble(const std::string& png_file, int width_px, int height_px) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << width_px << "," << height_px
    << " enhanced font 'Sans,11' linewidth 1.5\n"
    << "set output '" << png_file << "'\n"
    << "set datafile separator ','\n"
    << "set key outside right top\n"
    << "set grid\n";
  return s.str();
}

}  // namespace arclmi::report
