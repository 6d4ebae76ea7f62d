#pragma once
/// @file
/// Stop requests (SIGINT, SIGTERM) for the commands' long work: the handlers only record the
/// signal; the flight loop (through its progress callback), gnuplot's wait, the writers and the
/// commit poll it and stop, so that an interrupted run commits nothing and exits 128 + signal.

#include <csignal>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace arclmi::report {

/// The stop signal received since a StopSignals was installed (SIGINT or SIGTERM), else 0.
[[nodiscard]] int StopSignal() noexcept;
/// The same as a flag to poll (e.g. handed to a campaign's workers).
[[nodiscard]] const volatile std::sig_atomic_t& StopSignalFlag() noexcept;

/// "SIGINT" or "SIGTERM".
[[nodiscard]] const char* SignalName(int signal) noexcept;

/// While alive, SIGINT and SIGTERM set StopSignal() instead of killing the process. SA_RESETHAND:
/// a second signal kills at once. No SA_RESTART, so a blocking wait (poll, waitpid) returns EINTR
/// and can stop. Restores the previous handlers on destruction. One at a time per process.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;
};

/// Thrown by long I/O (figures, reports, writers, the commit) once a stop signal arrived.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, std::string_view during);
  [[nodiscard]] int signal() const { return signal_; }

 private:
  int signal_;
};

/// Throws Interrupted("... while <during>") if a stop signal arrived.
void ThrowIfInterrupted(std::string_view during);

}  // namespace arclmi::report
