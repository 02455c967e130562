#pragma once
// The progress of a run, for the person waiting on it (sph run / restart):
//   on a terminal: one live line, redrawn at most every `redraw_seconds`
//     (0.25 s: 4 times a second) in place;
//   otherwise (a pipe, CI, a batch queue's log): a plain line every
//     `log_seconds` of wall time (5 s);
//   --progress N: a plain line every N cycles instead (scripts that wait for
//     a cycle); --quiet: nothing.
// Each line: step, simulated time against the end time (%), dt, cycles per
// second and simulated time per wall second over the last `window_seconds`,
// particles, wall time so far and the ETA. The first line comes after the
// first cycle. Per cycle the cost is one clock read and a comparison.
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <iosfwd>
#include <string>

namespace sph::driver {

struct ProgressSettings {
  bool quiet = false;
  bool terminal = false;  ///< redraw one live line (stdout is a terminal)
  long every_cycles = 0;  ///< > 0: a plain line every N cycles, whatever the output is
  double redraw_seconds = 0.25;
  double log_seconds = 5.0;
  double window_seconds = 30.0;  ///< the rates (and so the ETA) are measured over this much wall time
};

/// What one line says.
struct ProgressState {
  long step = 0;
  double time = 0, end_time = 0, dt = 0;
  std::size_t particles = 0;
  double elapsed = 0;  ///< wall seconds since the run began
  double cycles_per_second = 0;
  double eta = -1;      ///< wall seconds to the end; < 0: not known yet
  double fraction = 0;  ///< done, 0..1: the larger of t / end_time and the cycles' share of max_steps
};

/// The text of one line (no newline, no terminal codes).
std::string progress_text(const ProgressState& s);
/// Simulated time with an SI prefix: 3.21 µs, 0 s, 1.5 ms.
std::string show_simulated_time(double seconds);
/// A wall-clock duration: 12 s, 3 min 05 s, 1 h 02 min.
std::string show_duration(double seconds);

class ProgressLine {
 public:
  using Clock = std::function<double()>;  ///< wall seconds (a test's clock; default: steady_clock)

  /// The run begins at cycle `first_step`, simulated time `start_time` (a restart's are not 0).
  ProgressLine(std::ostream& out, ProgressSettings settings, double end_time, long max_steps, long first_step,
               double start_time, std::size_t particles, Clock clock = {});
  /// After each cycle; draws when a line is due.
  void cycle(long step, double time, double dt) {
    if (settings_.quiet) return;
    if (settings_.every_cycles > 0) {
      if (step % settings_.every_cycles == 0) draw(step, time, dt, now());
      return;
    }
    const double wall = now();
    if (wall >= next_draw_) draw(step, time, dt, wall);
  }
  /// At the end of the run: the live line's last state, and a newline.
  void finish(long step, double time, double dt);
  /// Lines drawn so far.
  long lines() const { return lines_; }

 private:
  struct Sample {
    double wall, time;
    long step;
  };
  double now() const;
  void draw(long step, double time, double dt, double wall);
  ProgressState state(long step, double time, double dt, double wall) const;

  std::ostream& out_;
  ProgressSettings settings_;
  double end_time_;
  long max_steps_;
  std::size_t particles_;
  Clock clock_;
  std::chrono::steady_clock::time_point start_;
  double next_draw_ = 0.0;  ///< 0: the first cycle draws
  std::deque<Sample> window_;
  long lines_ = 0;
  bool live_ = false;  ///< a live line is on the terminal without its newline
};

}  // namespace sph::driver
