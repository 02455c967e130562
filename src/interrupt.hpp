#pragma once
// Clean stops on SIGINT, SIGTERM and SIGHUP: while an InterruptGuard lives,
// the first such signal only sets a flag, which the run loop reads after each
// cycle (it then writes a checkpoint, a last snapshot and summary.json, and
// sph exits with 128 + the signal's number: 130, 143, 129). A second signal
// stops the process at once, as if no guard were there (the signal's default
// action): files written so far stay valid, because every file is written to
// a temporary and renamed (output/atomic_file.hpp).

namespace sph::driver {

class InterruptGuard {
 public:
  InterruptGuard();   ///< install the handlers (and clear any earlier request)
  ~InterruptGuard();  ///< put the previous handlers back
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The signal that asked the run to stop, or 0.
  static int requested();
};

/// "SIGINT", "SIGTERM", "SIGHUP", else "signal N".
const char* signal_name(int signal);

}  // namespace sph::driver
