// Figures of merit for 1D profiles (particle data) against an exact Riemann
// solution, and CSV export for plotting (validation/plot_sod.py).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "validation/exact_riemann.hpp"

namespace sph::validation {

// Point-sampled L1 errors (validation notes, section 1.3):
//   L1(f) = (1/N) sum_{i : xmin <= x_i <= xmax} | f_i - f_exact(x_i, t) |,
// N = `particles` = number of particles inside the window.
struct ProfileErrors {
  double rho, u, p, e;
  std::size_t particles;
};

// All arrays must have the same length (std::invalid_argument otherwise);
// throws std::domain_error if no particle lies in [xmin, xmax].
ProfileErrors l1_errors(const std::vector<double>& x, const std::vector<double>& rho,
                        const std::vector<double>& u, const std::vector<double>& p,
                        const std::vector<double>& e, const ExactRiemann& exact, double t,
                        double xmin, double xmax);

// Writes the particle profile with the exact solution at each particle:
// header "x,rho,u,p,e,rho_exact,u_exact,p_exact,e_exact", rows sorted by x,
// values printed with %.17g. Throws std::runtime_error if the file cannot be
// written and std::invalid_argument on mismatched array lengths.
void write_profile_csv(const std::filesystem::path& file, const std::vector<double>& x,
                       const std::vector<double>& rho, const std::vector<double>& u,
                       const std::vector<double>& p, const std::vector<double>& e,
                       const ExactRiemann& exact, double t);

// Writes the exact solution on `samples` (>= 2) equally spaced points of
// [xmin, xmax], endpoints included: header "x,rho,u,p,e", %.17g.
void write_exact_csv(const std::filesystem::path& file, const ExactRiemann& exact, double t,
                     double xmin, double xmax, int samples = 2001);

}  // namespace sph::validation
