#include "src/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>

namespace sph::driver {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
// An atomic, not a volatile sig_atomic_t: the signal may be handled on an
// OpenMP worker thread while the main thread reads the flag (lock-free, so
// async-signal-safe; ThreadSanitizer sees the synchronisation).
std::atomic<int> g_requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "a flag a signal handler may set");
struct sigaction g_previous[3];

extern "C" void on_stop_signal(int signal) {
  if (g_requested.load() != 0) {  // the second: stop now, with the signal's default action
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_requested.store(signal);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_requested.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress goes on: the files stay whole
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &action, &g_previous[k]);
}

InterruptGuard::~InterruptGuard() {
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &g_previous[k], nullptr);
}

int InterruptGuard::requested() { return g_requested.load(); }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: {
      static char other[24];
      std::snprintf(other, sizeof other, "signal %d", signal);
      return other;
    }
  }
}

}  // namespace sph::driver
