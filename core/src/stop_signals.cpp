#include "docksight/stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace docksight::core {

namespace {

std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void onStopSignal(int signal_number) { stop_signal.store(signal_number); }

}  // namespace

void installStopSignals() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a read or sleep in progress returns early; SA_RESETHAND: a second signal
  // takes the default action.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return stop_signal.load() != 0; }

int stopExitCode() {
  const int signal_number = stop_signal.load();
  return signal_number == 0 ? 0 : 128 + signal_number;
}

}  // namespace docksight::core
