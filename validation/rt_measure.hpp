#pragma once
// Figures of merit for the Rayleigh-Taylor instability (notes §3): heavy fluid
// above y = 0, light below, gravity along -y, a single seeded mode cos(k x).
//
// Pure functions on plain per-particle arrays; no dependency on the engine.
// Mismatched array sizes throw std::invalid_argument.
#include <cstddef>
#include <vector>

namespace sph::validation {

/// Mass-weighted projection of the vertical velocity on the cos(k x) mode:
///     a = 2 sum(m_i vy_i cos(k x_i)) / sum(m_i).
/// For vy = a cos(kx) on a uniform lattice spanning whole periods it returns a
/// (sin(kx) and other lattice-resolved modes project to zero). The sign is kept:
/// a < 0 means fluid at cos(kx) = 1 moves down. Pass only the particles of a
/// band around the interface to avoid diluting the amplitude by quiescent fluid.
/// Throws std::invalid_argument if sum(m) == 0.
double mode_amplitude_vy(const std::vector<double>& x, const std::vector<double>& vy,
                         const std::vector<double>& m, double k);

/// sum(1/2 m_i vy_i^2).
double vertical_kinetic_energy(const std::vector<double>& vy, const std::vector<double>& m);

/// spike  = lowest y of a heavy particle (heavy fluid sinking),
/// bubble = highest y of a light particle (light fluid rising),
/// amplitude = (bubble - spike) / 2. For an unperturbed lattice the spike lies
/// above the bubble and the amplitude is about -dy/2 (not zero).
struct InterfaceExtent {
  double spike = 0, bubble = 0, amplitude = 0;
};

/// `extreme` uses the true minimum / maximum. `robust` discards the
/// floor(q * n) most extreme particles of each fluid (n = that fluid's count):
/// spike = the (floor(q n)+1)-th lowest heavy y, bubble = the (floor(q n)+1)-th
/// highest light y, so a handful of isolated particles cannot set the result.
enum class ExtentMode { extreme, robust };

/// Particles with material == heavy_material are heavy, all others light.
/// x is only size-checked. Throws std::invalid_argument if either fluid has no
/// particle or q is outside [0, 1).
InterfaceExtent interface_extent(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<int>& material, int heavy_material,
                                 ExtentMode mode = ExtentMode::robust, double q = 0.005);

/// Least-squares fit ln a = ln a0 + sigma t over every sample with
/// a_lo <= a <= a_hi (and a > 0) - the linear phase; samples need not be
/// contiguous or sorted. t_start / t_end are the smallest / largest t used, r2
/// the coefficient of determination of the fit in ln a (1 if ln a is constant
/// and fitted exactly). Throws std::invalid_argument with fewer than 3 samples
/// in the window, if all their times coincide, or on mismatched sizes.
struct GrowthFit {
  double sigma = 0, t_start = 0, t_end = 0, r2 = 0;
};
GrowthFit fit_exponential_growth(const std::vector<double>& t, const std::vector<double>& a, double a_lo,
                                 double a_hi);

/// Incompressible, inviscid, sharp-interface growth rate sqrt(A k g),
/// A = (rho_heavy - rho_light)/(rho_heavy + rho_light). Throws
/// std::invalid_argument for non-positive densities or A k g < 0 (stable).
double linear_theory_sigma(double rho_heavy, double rho_light, double k, double g);

}  // namespace sph::validation
