#include "src/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace sph::driver {

namespace {

// A limit this large is "no limit" (numerics.max_steps defaults to 1e9): the ETA comes from the time alone.
constexpr long kNoStepLimit = 100000000;

std::string format(const char* fmt, double v) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, v);
  return text;
}

}  // namespace

std::string show_simulated_time(double seconds) {
  const double a = std::fabs(seconds);
  if (a == 0.0) return "0 s";
  struct Prefix {
    double scale;
    const char* unit;
  };
  static const Prefix prefixes[] = {{1.0, "s"}, {1e-3, "ms"}, {1e-6, "µs"}, {1e-9, "ns"}, {1e-12, "ps"}};
  for (const Prefix& p : prefixes)
    if (a >= p.scale * 0.9995) return format("%.4g", seconds / p.scale) + " " + p.unit;
  return format("%.4g", seconds) + " s";
}

std::string show_duration(double seconds) {
  if (!(seconds >= 0.0)) return "?";
  char text[48];
  if (seconds < 9.95) return format("%.1f", seconds) + " s";
  const long s = std::lround(seconds);
  if (s < 60) std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600) std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return text;
}

std::string progress_text(const ProgressState& s) {
  std::string line = "step " + std::to_string(s.step) + "  t = " + show_simulated_time(s.time) + " / " +
                     show_simulated_time(s.end_time) + " (" + format("%.1f", 100.0 * s.fraction) + " %)" +
                     "  dt = " + show_simulated_time(s.dt) + "  " + format("%.4g", s.cycles_per_second) +
                     " cycles/s  " + std::to_string(s.particles) + " particles  elapsed " + show_duration(s.elapsed) +
                     "  ETA " + (s.eta < 0.0 ? std::string("?") : show_duration(s.eta));
  return line;
}

ProgressLine::ProgressLine(std::ostream& out, ProgressSettings settings, double end_time, long max_steps,
                           long first_step, double start_time, std::size_t particles, Clock clock)
    : out_(out),
      settings_(settings),
      end_time_(end_time),
      max_steps_(max_steps),
      particles_(particles),
      clock_(std::move(clock)),
      start_(std::chrono::steady_clock::now()) {
  window_.push_back(Sample{now(), start_time, first_step});
}

double ProgressLine::now() const {
  if (clock_) return clock_();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

ProgressState ProgressLine::state(long step, double time, double dt, double wall) const {
  ProgressState s;
  s.step = step;
  s.time = time;
  s.end_time = end_time_;
  s.dt = dt;
  s.particles = particles_;
  s.elapsed = wall;
  const Sample& old = window_.front();
  const double span = wall - old.wall;
  const bool steps_bound = max_steps_ < kNoStepLimit;
  s.fraction = end_time_ > 0.0 ? std::clamp(time / end_time_, 0.0, 1.0) : 0.0;
  if (steps_bound && max_steps_ > 0) s.fraction = std::max(s.fraction, std::clamp(double(step) / max_steps_, 0.0, 1.0));
  if (span > 0.0 && step > old.step) {
    s.cycles_per_second = (step - old.step) / span;
    const double time_rate = (time - old.time) / span;  // simulated seconds per wall second
    double eta = time_rate > 0.0 ? (end_time_ - time) / time_rate : -1.0;
    if (steps_bound) {
      const double by_steps = (max_steps_ - step) / s.cycles_per_second;
      eta = eta < 0.0 ? by_steps : std::min(eta, by_steps);
    }
    s.eta = eta < 0.0 ? -1.0 : std::max(eta, 0.0);
  }
  return s;
}

void ProgressLine::draw(long step, double time, double dt, double wall) {
  const std::string text = progress_text(state(step, time, dt, wall));
  if (settings_.terminal && settings_.every_cycles == 0) {
    out_ << "\r" << text << "\x1b[K" << std::flush;  // (erase what a longer line left)
    live_ = true;
    next_draw_ = wall + settings_.redraw_seconds;
  } else {
    out_ << text << "\n" << std::flush;
    next_draw_ = wall + settings_.log_seconds;
  }
  ++lines_;
  window_.push_back(Sample{wall, time, step});
  while (window_.size() > 2 && window_[1].wall <= wall - settings_.window_seconds) window_.pop_front();
}

void ProgressLine::finish(long step, double time, double dt) {
  if (settings_.quiet || !live_) return;
  out_ << "\r" << progress_text(state(step, time, dt, now())) << "\x1b[K\n" << std::flush;
  live_ = false;
}

}  // namespace sph::driver
