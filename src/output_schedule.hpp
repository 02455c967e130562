#pragma once
// When a run writes snapshots and how its steps meet those times: every
// output.interval, plus the deck's output.times, up to end_time. A step that
// would end within a tolerance of the next output time is clipped to land on
// it; the tolerance is relative to the step (and a few ulps of the time
// itself, so that a clipped step is seen to have arrived), never to end_time,
// so a step is never stretched past its Courant limit by more than 1e-12 of
// itself however long the run (a tolerance of 1e-12 end_time stretched steps
// of long runs without bound and blew them up). The output counter jumps to
// the next due output directly (it counted up by one, in an int), so an
// interval far below the step costs nothing per step; the deck refuses one
// that would write more than output.max_snapshots.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace sph::driver {

class OutputSchedule {
 public:
  OutputSchedule(double end, double interval, std::vector<double> extra_times)
      : end_(end), interval_(interval), extra_(std::move(extra_times)) {
    std::sort(extra_.begin(), extra_.end());
    while (next_extra_ < extra_.size() && extra_[next_extra_] <= 0.0) ++next_extra_;
  }

  /// How close to a time counts as at it, for a step dt ending near t.
  static double tolerance(double dt, double t) { return std::max(1e-12 * dt, 4.0 * DBL_EPSILON * std::abs(t)); }

  /// Whether the run has reached its end time.
  bool finished(double time) const { return time >= end_ - tolerance(0.0, end_); }
  /// The next time a snapshot is due (end_time at the latest).
  double next() const {
    double t = next_output_ < kLargestCount ? std::min(end_, next_output_ * interval_) : end_;
    if (next_extra_ < extra_.size()) t = std::min(t, extra_[next_extra_]);
    return t;
  }
  /// The step to take from `time` when the Courant limit is dt: dt, or
  /// exactly what is left to next() when time + dt would reach within the
  /// tolerance of it (so at most dt (1 + 1e-12) plus a few ulps of next()).
  double step(double time, double dt) const {
    const double target = next();
    return time + dt > target - tolerance(dt, target) ? target - time : dt;
  }
  /// Whether a step of length dt that ended at `time` has arrived at next().
  bool due(double time, double dt) const {
    const double target = next();
    return time >= target - tolerance(dt, target);
  }
  /// Move past the outputs due at `time` (after a step of length dt).
  void passed(double time, double dt) {
    const double reached = time + tolerance(dt, time);
    // the first whole k with k interval > reached: estimated by division,
    // then corrected by the same products the comparisons use; past 2^53 the
    // counts are no longer whole numbers and the interval's outputs end
    double k = std::max(next_output_, std::floor(reached / interval_));
    while (k < kLargestCount && k * interval_ <= reached) k += 1.0;
    while (k > next_output_ && k < kLargestCount && (k - 1.0) * interval_ > reached) k -= 1.0;
    next_output_ = k;
    while (next_extra_ < extra_.size() && extra_[next_extra_] <= reached) ++next_extra_;
  }

  /// Where the schedule stands (a checkpoint keeps it): the next multiple of
  /// the interval, and how many of the extra times have passed.
  double next_output() const { return next_output_; }
  std::size_t next_extra() const { return next_extra_; }
  void restore(double next_output, std::size_t next_extra) {
    next_output_ = next_output;
    next_extra_ = std::min(next_extra, extra_.size());
  }

 private:
  double end_, interval_;
  std::vector<double> extra_;
  static constexpr double kLargestCount = 9007199254740992.0;  ///< 2^53
  double next_output_ = 1.0;                                   ///< the next multiple of the interval (a whole number)
  std::size_t next_extra_ = 0;
};

}  // namespace sph::driver
