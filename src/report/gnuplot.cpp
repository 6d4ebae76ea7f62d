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

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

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
  ~Fd() { Close(); }
  void Close() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

}  // namespace

bool GnuplotAvailable() { return OnPath("gnuplot"); }

void RunGnuplot(const std::string& script, const fs::path& workdir) {
  ThrowIfInterrupted("drawing the figures");
  Fd in_read, in_write, err_read, err_write;
  {
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0)
      throw std::runtime_error("cannot start gnuplot: " + Errno(errno));
    in_read.fd = p[0];
    in_write.fd = p[1];
    if (::pipe2(p, O_CLOEXEC) != 0)
      throw std::runtime_error("cannot start gnuplot: " + Errno(errno));
    err_read.fd = p[0];
    err_write.fd = p[1];
  }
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
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  char arg0[] = "gnuplot";
  char arg1[] = "/dev/stdin";  // a file argument: its errors name the line
  char* argv[] = {arg0, arg1, nullptr};
  pid_t pid = -1;
  BlockSigpipe no_sigpipe;
  const int spawned = ::posix_spawnp(&pid, "gnuplot", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (spawned != 0) throw std::runtime_error("cannot start gnuplot: " + Errno(spawned));
  in_read.Close();
  err_write.Close();
  ::fcntl(in_write.fd, F_SETFL, O_NONBLOCK);

  // Feed the script and collect stderr until both are done; a stop signal ends the child.
  std::string err;
  std::size_t written = 0;
  bool stopped = false;
  while (err_read.fd >= 0) {
    if (StopSignal() != 0 && !stopped) {
      ::kill(pid, SIGTERM);
      stopped = true;
    }
    pollfd fds[2];
    nfds_t count = 0;
    fds[count++] = {err_read.fd, POLLIN, 0};
    if (in_write.fd >= 0) fds[count++] = {in_write.fd, POLLOUT, 0};
    if (::poll(fds, count, -1) < 0) {
      if (errno == EINTR) continue;
      ::kill(pid, SIGTERM);
      break;
    }
    if (count == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP)) != 0) {
      const ssize_t n = ::write(in_write.fd, script.data() + written, script.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == script.size())
        in_write.Close();  // done, or gnuplot stopped reading (EPIPE): its stderr says why
    }
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      char buf[4096];
      const ssize_t n = ::read(err_read.fd, buf, sizeof buf);
      if (n > 0) {
        err.append(buf, static_cast<std::size_t>(n));
        if (err.size() > 2 * kMaxKeptStderrBytes) err.erase(0, err.size() - kMaxKeptStderrBytes);
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        err_read.Close();
      }
    }
  }
  in_write.Close();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("cannot wait for gnuplot: " + Errno(errno));
    if (StopSignal() != 0 && !stopped) {
      ::kill(pid, SIGTERM);
      stopped = true;
    }
  }
  ThrowIfInterrupted("drawing the figures");
  if (err.size() > kMaxKeptStderrBytes) err.erase(0, err.size() - kMaxKeptStderrBytes);
  if (WIFSIGNALED(status)) {
    throw std::runtime_error("gnuplot was killed by signal " + std::to_string(WTERMSIG(status)) +
                             ": " + Detail(err, script));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(WEXITSTATUS(status)) +
                             "): " + Detail(err, script));
  }
  // gnuplot's cairo terminals do not report a failed write (a full disk): check every figure.
  for (const std::string& file : OutputFiles(script)) {
    if (fs::path(file).extension() != ".png") continue;
    if (const std::string problem = PngProblem(workdir / file); !problem.empty()) {
      throw std::runtime_error("figure " + (workdir / file).string() + " " + problem +
                               " after gnuplot exited 0" + FreeSpace(workdir));
    }
  }
}

void RunGnuplot(const std::vector<std::string>& scripts, const fs::path& workdir) {
  std::string all;
  for (const std::string& script : scripts) {
    if (!all.empty()) all += "\nunset output\nreset\n";
    all += script;
  }
  if (!all.empty()) RunGnuplot(all + "\nunset output\n", workdir);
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
