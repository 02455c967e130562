#include "validation/transition_width.hpp"

#include <algorithm>
#include <cmath>

namespace sph::validation {

TransitionWidth transition_width(const std::vector<double>& x, const std::vector<double>& f, double x_from,
                                 double x_to, double f_from, double f_to) {
  TransitionWidth w;
  const double jump = f_to - f_from;
  const double level10 = f_from + 0.1 * jump, level90 = f_from + 0.9 * jump;
  // fraction of the jump reached at particle k (monotone in the jump's sign)
  auto reached = [&](std::size_t k, double level) { return (f[k] - level) * jump >= 0.0; };
  const bool leftward = x_to < x_from;
  const std::size_t n = x.size();
  // particle indices inside [min(x_from, x_to), max(...)], in walking order
  std::vector<std::size_t> path;
  for (std::size_t k = 0; k < n; ++k)
    if (x[k] >= std::min(x_from, x_to) && x[k] <= std::max(x_from, x_to)) path.push_back(k);
  if (leftward) std::reverse(path.begin(), path.end());
  if (path.size() < 2) return w;
  auto crossing = [&](double level, double& at) {
    if (reached(path[0], level)) return false;  // already past the level at the start
    for (std::size_t s = 1; s < path.size(); ++s) {
      const std::size_t a = path[s - 1], b = path[s];
      if (reached(b, level)) {
        const double t = (level - f[a]) / (f[b] - f[a]);
        at = x[a] + t * (x[b] - x[a]);
        return true;
      }
    }
    return false;
  };
  if (!crossing(level10, w.x10) || !crossing(level90, w.x90)) return w;
  w.found = true;
  w.width = std::abs(w.x90 - w.x10);
  const double lo = std::min(w.x10, w.x90), hi = std::max(w.x10, w.x90);
  for (double xk : x) w.particles += xk >= lo && xk <= hi;
  return w;
}

}  // namespace sph::validation
