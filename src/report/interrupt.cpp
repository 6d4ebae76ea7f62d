#include "arclmi/report/interrupt.hpp"

#include <signal.h>

#include <csignal>

namespace arclmi::report {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void OnStopSignal(int sig) { g_stop_signal = sig; }

}  // namespace

int StopSignal() noexcept { return g_stop_signal; }

const volatile std::sig_atomic_t& StopSignalFlag() noexcept { return g_stop_signal; }

const char* SignalName(int signal) noexcept { return signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

struct StopSignals::Saved {
  struct sigaction old_int {};
  struct sigaction old_term {};
};

StopSignals::StopSignals() : saved_(std::make_unique<Saved>()) {
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &saved_->old_int);
  sigaction(SIGTERM, &sa, &saved_->old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &saved_->old_int, nullptr);
  sigaction(SIGTERM, &saved_->old_term, nullptr);
}

Interrupted::Interrupted(int signal, std::string_view during)
    : std::runtime_error(std::string("interrupted by ") + SignalName(signal) + " while " +
                         std::string(during)),
      signal_(signal) {}

void ThrowIfInterrupted(std::string_view during) {
  if (const int sig = StopSignal(); sig != 0) throw Interrupted(sig, during);
}

}  // namespace arclmi::report
