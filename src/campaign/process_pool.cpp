#include "process_pool.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "arclmi/campaign/run_row.hpp"
#include "arclmi/lmi/synthesis_memo.hpp"

namespace arclmi::campaign::internal {
namespace {

constexpr unsigned kMaxJobs = 256;
static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

// Shared between the parent and its workers (an anonymous shared mapping).
struct Shared {
  std::atomic<std::uint64_t> next{0};           // the next index into todo to take
  std::atomic<std::uint64_t> done{0};           // rows written
  std::atomic<std::uint64_t> failed{0};         // rows not `completed`
  std::atomic<std::int64_t> current[kMaxJobs];  // the run a worker flies, -1 when none
};

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

// Writes all of `text` to fd; false on an error.
bool WriteAll(int fd, const std::string& text) {
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    off += static_cast<std::size_t>(n);
  }
  return true;
}

int OpenJournal(const std::filesystem::path& path, const std::string& header) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  if (!WriteAll(fd, header + "\n")) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// The worker's life: take runs until none is left or the parent says stop. Never returns.
[[noreturn]] void Work(const CampaignPlan& plan, const std::vector<std::uint64_t>& todo,
                       Shared* shared, unsigned slot, pid_t parent, const PoolOptions& options,
                       const std::filesystem::path& journal) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);  // the parent died before prctl
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  const int fd = OpenJournal(journal, options.header);
  if (fd < 0) {
    std::fprintf(stderr, "arclmi campaign: worker cannot write %s: %s\n", journal.c_str(),
                 std::strerror(errno));
    ::_exit(3);
  }
  // Every run of a campaign designs its controller: the same gains each time unless a drawn
  // value changes the design, so the worker keeps the LMI solutions (bit-identical results).
  const lmi::ScopedSynthesisMemo memo;
  for (;;) {
    if (options.stop != nullptr && *options.stop != 0) break;
    const std::uint64_t j = shared->next.fetch_add(1);
    if (j >= todo.size()) break;
    const std::uint64_t run = todo[j];
    shared->current[slot].store(static_cast<std::int64_t>(run));
    const FlownRun r = FlyRun(plan, run);
    if (!WriteAll(fd, r.row + "\n")) {
      std::fprintf(stderr, "arclmi campaign: worker cannot write %s: %s\n", journal.c_str(),
                   std::strerror(errno));
      ::_exit(3);
    }
    shared->current[slot].store(-1);
    if (r.status != "completed") shared->failed.fetch_add(1);
    shared->done.fetch_add(1);
  }
  ::close(fd);
  ::_exit(0);
}

std::string SignalName(int sig) {
  const char* s = ::strsignal(sig);
  return s != nullptr ? s : "unknown signal";
}

}  // namespace

unsigned UsableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<unsigned>(n) : 1U;
}

PoolResult FlyInProcesses(const CampaignPlan& plan, const std::vector<std::uint64_t>& todo,
                          const PoolOptions& options) {
  PoolResult result;
  if (todo.empty()) return result;
  const unsigned jobs = std::clamp<unsigned>(options.jobs, 1, kMaxJobs);
  const unsigned workers = static_cast<unsigned>(std::min<std::uint64_t>(jobs, todo.size()));

  void* mem =
      ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error(Errno("cannot map shared memory"));
  Shared* shared = new (mem) Shared();
  for (auto& c : shared->current) c.store(-1);
  struct Unmap {
    void* p;
    ~Unmap() { ::munmap(p, sizeof(Shared)); }
  } unmap{mem};

  const pid_t parent = ::getpid();
  std::vector<pid_t> pids(workers, -1);
  unsigned spawned = 0;  // journals are numbered by spawn, so a replacement writes a new file
  auto spawn = [&](unsigned slot) {
    const std::filesystem::path journal =
        options.journal_dir / (options.journal_prefix + "-" + std::to_string(spawned++) + ".csv");
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(Errno("cannot start a worker process"));
    if (pid == 0) Work(plan, todo, shared, slot, parent, options, journal);
    pids[slot] = pid;
  };
  for (unsigned w = 0; w < workers; ++w) spawn(w);

  int parent_fd = -1;  // the parent's journal, for the rows of runs whose process died
  unsigned alive = workers;
  std::string setup_error;
  while (alive > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = std::find(pids.begin(), pids.end(), pid);
      if (it == pids.end()) continue;
      const unsigned slot = static_cast<unsigned>(it - pids.begin());
      pids[slot] = -1;
      --alive;
      const std::int64_t run = shared->current[slot].exchange(-1);
      const bool died = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
        setup_error = "a worker could not write its journal in " + options.journal_dir.string();
        shared->next.store(todo.size());  // no more runs
      }
      if (died && run >= 0 && setup_error.empty()) {
        if (parent_fd < 0) {
          parent_fd = OpenJournal(options.journal_dir / (options.journal_prefix + "-parent.csv"),
                                  options.header);
          if (parent_fd < 0) throw std::runtime_error(Errno("cannot write the parent journal"));
        }
        const std::string why =
            WIFSIGNALED(status)
                ? std::string("the run's process was killed by signal ") +
                      std::to_string(WTERMSIG(status)) + " (" + SignalName(WTERMSIG(status)) + ")"
                : "the run's process exited with status " + std::to_string(WEXITSTATUS(status));
        const RunValues values = plan.Values(static_cast<std::uint64_t>(run));
        if (!WriteAll(parent_fd, FormatRow(plan, values, RunFailure{"error", why}) + "\n"))
          throw std::runtime_error(Errno("cannot write the parent journal"));
        shared->failed.fetch_add(1);
        shared->done.fetch_add(1);
      }
      const bool stopping = options.stop != nullptr && *options.stop != 0;
      if (died && setup_error.empty() && !stopping && shared->next.load() < todo.size()) {
        spawn(slot);
        ++alive;
      }
      continue;
    }
    if (pid < 0 && errno != EINTR) break;
    if (options.tick) options.tick(shared->done.load(), shared->failed.load());
    timespec pause{0, 100'000'000};
    ::nanosleep(&pause, nullptr);
  }
  if (parent_fd >= 0) ::close(parent_fd);
  if (!setup_error.empty()) throw std::runtime_error(setup_error);
  result.flown = shared->done.load();
  result.failed = shared->failed.load();
  result.interrupted = result.flown < todo.size();
  if (options.tick) options.tick(result.flown, result.failed);
  return result;
}

}  // namespace arclmi::campaign::internal
