#pragma once
// Width of a smeared discontinuity in a 1D particle profile: the 10-90 % rise.
//
// Walking from `x_from` (on the side where the profile has the value f_from)
// towards `x_to` (value f_to), x10 and x90 are the first positions where the
// profile, linearly interpolated between neighbouring particles, has passed
// f_from + 0.1 (f_to - f_from) and f_from + 0.9 (f_to - f_from). The width is
// |x90 - x10|; `particles` counts the particles with x in [x10, x90] - the
// kind of number the paper quotes for its shock and contact widths
// (validation/cases/sod_runs/reference.toml).
#include <cstddef>
#include <vector>

namespace sph::validation {

struct TransitionWidth {
  bool found = false;
  double x10 = 0, x90 = 0, width = 0;
  std::size_t particles = 0;
};

/// `x` must be sorted ascending, `f` the field at those positions.
TransitionWidth transition_width(const std::vector<double>& x, const std::vector<double>& f, double x_from,
                                 double x_to, double f_from, double f_to);

}  // namespace sph::validation
