#pragma once
// Axisymmetric (RZ) SPH: a 2D run whose x[0] is the cylindrical radius r >= 0
// and x[1] the axial coordinate z, every particle a ring about the z axis of
// mass m = 2 pi r rho dA (deck: [case] geometry = "axisymmetric").
//
// Formulation: the Lagrangian one of Brookshaw (2003, ANZIAM J. 44(E), C114)
// and García-Senz, Relaño, Cabezón & Bravo (2009, MNRAS 392, 346), written in
//   eta = 2 pi r rho,
// the mass per unit area of the (r, z) half-plane. With rho_i = eta_i / (2 pi r_i)
// in L = sum_i m_i (v_i^2/2 - e(rho_i)), the Euler–Lagrange equations are the
// planar SPH equations in eta with the pressure P~ = 2 pi r P (P_i/(rho_i eta_i)
// = P~_i/eta_i^2), plus hoop terms from the explicit r in rho_i. So this mode
// runs the planar pair loop (physics/equations.hpp, every pressure form,
// viscosity and artificial stress) unchanged on (eta, P~), and adds:
//   (A1) eta_i = 2 pi R_i rho_i,  P~_i = 2 pi R_i P_i    (every row; images at -r: |r|;
//        an image's mass the ring mass at its own radius)
//   (A2) the planar rates in (eta, P~): d eta_i/dt, the pair accelerations and de_i/dt
//   (A3) g_i = sum_j (m_j/eta_j) R_j dW_ij/dr_i          (physics/gradient_sum.hpp)
//   (A3a) g_i clamped to [0, 1]: beyond 2h of the axis it is 1 in the continuum; above 1 it
//        is the kernel sum's error at a free surface or in sparse debris (unclamped, it drove
//        spalled rings of the Cu/Al and zinc RZ decks to rho < 0 through (A6)). At a free
//        surface the sum holds -R_i sum_j (m_j/eta_j) dW_ij/dr_i, the missing neighbours'
//        share: measured -4.5 and -1.5 in the outer two columns of a lattice (h = 2
//        spacings), clamped to 0, so the hoop terms (A4)-(A6) and (A9)-(A10) vanish
//        within ~2h of an outer free surface (the Taylor bar's foot rim spreads as a thin
//        lip: RZ foot +10, +12, +20 % at 15, 30, 60 rings across the radius).
//   (A3b) [case] axis_factor_difference = true: g_i = sum_j (m_j/eta_j) (R_j - R_i) dW_ij/dr_i,
//        zero for a constant R in any neighbourhood: the same as (A3) inside (a uniform P
//        balances to round-off as before, tested), the kernel's one-sided first moment
//        (~0.5) at a free surface (Taylor foot +3 %). Not the default: the validated hydro
//        decks were measured with (A3), and the zinc RZ deck without a density floor then
//        stopped at 9.9 us with rho < 0 in a failed axis ring (v_r ~ 0: its planar
//        continuity, not a hoop term); with the strength deck's floor rho0/100 it ran to
//        25.9 us (cone vertex 90.25, 128.59 mm at 18.2, 25.9 us, hole 11.21 mm; with (A3)
//        93.60, 126.19, 11.59 mm).
//   (A4) dv_r,i/dt += g_i P_i / (rho_i R_i)              (hoop stress)
//   (A5) de_i/dt  -= g_i P_i v_r,i / (rho_i R_i)
//   (A6) drho_i/dt = (d eta_i/dt) / (2 pi R_i) - g_i rho_i v_r,i / R_i
//   with R_i = |r_i| when rho is integrated (continuity), R_i = <r>_i of (A7)
//   with summation density, so that (A1)'s eta_i is the summed one and m_j/eta_j
//   a particle's area of the half-plane either way (a rest state balances).
//   (A7) summation density: rho_i = eta_i / (2 pi <r>_i), eta_i = sum_j m_j W_ij,
//        <r>_i = h_i f(r_i/h_i) = the kernel average of |r'| about x_i (A8)
//   (A8) f(zeta) = zeta + 2 int_zeta^S (u - zeta) K(u) du,  K(u) = int W(sqrt(u^2 + t^2), 1) dt
//        (K the kernel projected on r; f = zeta for zeta >= S, the support)
// Material strength (physics/strength.hpp, the pass physics/strength_rates.hpp).
// The total stress sigma = -P I + S with S_thetatheta = -(S_rr + S_zz) (S
// traceless, the table holding (rr, rz, zz)). The cylindrical momentum equation
//   rho dv_r/dt = d sigma_rr/dr + d sigma_rz/dz + (sigma_rr - sigma_thetatheta)/r
//   rho dv_z/dt = d sigma_rz/dr + d sigma_zz/dz + sigma_rz/r
// is the planar divergence of sigma~ = 2 pi r sigma over eta = 2 pi r rho,
// (1/eta) div~(2 pi r sigma) = (1/rho)(div sigma + sigma_r./r), less the hoop
// stress sigma_thetatheta/(rho r) in r (whose pressure part is (A4)). So the
// strength pass runs on the planar state beside (A2), with S~ = 2 pi R S
// (the R_i of (A1)), and adds:
//   (A9)  dv_r,i/dt -= g_i S_thetatheta,i / (rho_i R_i)    (hoop deviatoric stress)
//   (A10) eps_thetatheta,i = g_i v_r,i / R_i                 (hoop strain rate)
//   (A11) (S2) with the out-of-plane rate (A10): eps' = eps - tr/3 I, tr = eps_rr + eps_zz
//         + eps_thetatheta; dS_thetatheta/dt = 2G (eps_thetatheta - tr/3) by tracelessness
//   (A12) de_i/dt += S_i:eps_i / rho_i, the sum including S_thetatheta eps_thetatheta
// (S3)'s velocity gradient is the planar sum in eta (m_j/eta_j the half-plane
// area), in the (r, z) plane, without a theta part (no swirl: Omega has none).
// (A9) and (A10) carry the g_i of (A3a), as (A4)-(A6) do, so the hoop work of
// (A9), m v_r (A9), is exactly -m times the S_thetatheta eps_thetatheta part of
// (A12): total energy stays conserved to round-off; and a uniform S with
// S_rr = S_thetatheta, S_rz = 0 exerts no radial force (sigma_rr = sigma_thetatheta:
// the pair sum's g_i S_rr/(rho R) is cancelled by (A9)), as a uniform P does.
// The continuum equations are those of Wilkins' HEMP in cylindrical
// coordinates (1964, "Calculation of elastic-plastic flow", Methods in
// Computational Physics 3, 211: the hoop stress in (sigma_rr - sigma_thetatheta)/r,
// the hoop strain rate v_r/r); for cylindrical SPH with strength see Petschek &
// Libersky (1993, "Cylindrical smoothed particle hydrodynamics", JCP 109, 76).
// Neither paper was at hand: the terms above are derived here, not checked
// against theirs; the g_i factors are ours (see the axis below). The tensor artificial
// stress (T1)-(T5) has no RZ form here (the deck refuses it in RZ).
// The order of a cycle (src/simulation.cpp): to_planar (A1), the pair rates
// (A2), axis_factor (A3) on the planar state, the strength pass (S3)-(S5) with
// (A9)-(A12), the body force and the h rule, finish_rates (A4)-(A6).
//
// The h rules see (eta, d eta/dt): h follows the area per particle, m/eta, of the
// half-plane (Dim = 2), which is what the particle spacing in (r, z) does.
//
// The axis. The axis is a mirror (images at -r, v_r reversed; src/setup.hpp
// adds it), so the kernel sums see a full neighbourhood. What is left is the
// imbalance García-Senz et al. correct with analytic kernel factors: the pair
// sum's pressure gradient of a uniform state is -(P/(rho r)) g_i, not
// -P/(rho r), because the smoothed |r| has slope g < 1 within 2h of the axis
// (g -> 1 beyond). Our remedy, instead of their tabulated factors: the hoop
// terms carry the same g_i, measured by the same kernel sum (A3), so a uniform
// pressure exerts no force on any particle (tested to round-off on a lattice,
// where the uncorrected hoop term pushes the first rows off the axis), for any
// kernel and any particle arrangement. (A4)-(A6) carry one factor, so energy
// is conserved exactly (the hoop work m v_r (A4) is -m (A5)) and de = P/rho^2
// drho holds in the hoop part too. Where g < 1 the density rate of a radial
// compression is lowered by (1 - g) rho v_r / r: a smoothing of the axis over
// 2h, the price of the exact rest state. Summation density (A7): with the
// mirror's images eta_i = sum_j m_j W_ij estimates 2 pi rho <|r|>_i, the kernel
// average of |r|, which exceeds 2 pi rho r_i within 2h of the axis:
// eta_i / (2 pi r_i) would make a density spike on the axis (measured on a
// lattice with h = 2 spacings: 2.04 rho0 at r = h/4, src/tests/test_axisymmetric.cpp;
// with (A8) 1.027 rho0 there, the lattice sum of |r|'s kink). Dividing by the kernel average of |r| of a
// uniform medium instead (A8; García-Senz et al. correct with such factors,
// computed here for the deck's kernel by quadrature at set-up) removes it. (A
// Shepard ratio sum m W / sum (m/rho) W would not do: it is blind to a
// uniform compression.) Energy and axial momentum are conserved by every pair (and by the
// mirror, whose images come in pairs that cancel); radial momentum is not a
// conserved quantity in RZ.
//
// 1/r: r_i = max(|x_i[0]|, r_min_factor h_i); particles are kept at r > 0 by
// the mirror (Boundaries::enforce_walls), so the floor only guards a particle
// that lands on the axis.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "neighbour/pair_list.hpp"
#include "physics/arithmetic.hpp"
#include "physics/boundaries.hpp"
#include "physics/choice.hpp"
#include "physics/particles.hpp"
#include "physics/rate_evaluator.hpp"
#include "physics/strength.hpp"

namespace sph::physics {

/// The geometry of a run ([case] geometry).
struct PlanarGeometry {
  static constexpr Choice choice{"planar",
                                 "Cartesian: a line (1D, per unit area), a plane (2D, per unit depth) or space"};
};
struct AxisymmetricGeometry {
  static constexpr Choice choice{
      "axisymmetric",
      "RZ: x = (r, z), particles are rings of mass 2 pi r rho dA about the z axis (physics/axisymmetric.hpp)",
      dimensions(2)};
};
using Geometries = TypeList<PlanarGeometry, AxisymmetricGeometry>;

class Axisymmetric {
 public:
  using Vec = Particles<2>::Vec;
  static constexpr double two_pi = physics::two_pi;
  static constexpr double r_min_factor = 1e-3;  ///< the floor of r in units of h

  /// The table of (A8) for the kernel of `rates`.
  /// The table of (A8) for the kernel of `rates`; `summation`: rho comes from (A7), and R_i
  /// of (A1)-(A6) is <r>_i instead of r_i.
  /// `difference`: (A3) in the difference form (A3b) instead of the plain sum.
  Axisymmetric(const RateEvaluator<2>& rates, bool summation, bool difference = false)
      : summation_(summation), difference_(difference), support_(rates.support()) {
    // K(u) on a fine grid (Simpson in t), then f by the trapezoid rule in u; f is smooth
    // (the kernel is C2), so linear interpolation of the table is good to ~1e-6.
    const int nu = 4000, nt = 400;
    const double du = support_ / nu;
    std::vector<double> K(nu + 1);
    for (int m = 0; m <= nu; ++m) {
      const double u = m * du, t_max = std::sqrt(std::max(0.0, support_ * support_ - u * u));
      double sum = 0.0;
      for (int k = 0; k <= nt; ++k) {
        const double t = t_max * k / nt, w = (k == 0 || k == nt) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += w * rates.kernel_value(std::sqrt(u * u + t * t), 1.0);
      }
      K[m] = 2.0 * sum * t_max / (3.0 * nt);  // both signs of t
    }
    mean_radius_.resize(table_points + 1);
    for (int k = 0; k <= table_points; ++k) {
      const double zeta = support_ * k / table_points;
      double integral = 0.0;  // int_zeta^S (u - zeta) K(u) du
      for (int m = 0; m < nu; ++m) {
        const double u0 = m * du, u1 = u0 + du;
        if (u1 <= zeta) continue;
        const double a = std::max(u0, zeta);
        const double ka = K[m] + (K[m + 1] - K[m]) * (a - u0) / du;
        integral += 0.5 * ((a - zeta) * ka + (u1 - zeta) * K[m + 1]) * (u1 - a);
      }
      mean_radius_[k] = zeta + 2.0 * integral;  // (A8)
    }
  }

  /// <r> of (A7): the kernel average of |r'| about a point at radius r for smoothing length h.
  double mean_radius(double r, double h) const {
    const double zeta = std::abs(r) / h;
    if (zeta >= support_) return std::abs(r);
    const double at = zeta / support_ * table_points;
    const int k = std::min(static_cast<int>(at), table_points - 1);
    return h * (mean_radius_[k] + (mean_radius_[k + 1] - mean_radius_[k]) * (at - k));
  }

  /// The radius a particle's 1/r and 2 pi r use.
  static double radius(const Particles<2>& p, std::size_t i) {
    return std::max(std::abs(p.x[i][0]), r_min_factor * p.h[i]);
  }

  using Images = std::vector<Boundaries<2>::Image>;

  /// (A1): rho -> eta and P -> P~ on every row (real and image), and each
  /// image's mass the ring mass at its own radius (a copy of its source's:
  /// m |r_image| / |r_source|; 1 for the axis mirror and shifts along z); the
  /// physical values are kept for `restore`.
  void to_planar(Particles<2>& p, const Images& images) {
    const std::size_t rows = p.size();
    rho_.resize(rows);
    pressure_.resize(rows);
    R_.resize(rows);
    circumference_.resize(rows);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < rows; ++i) {
      R_[i] = summation_ ? std::max(mean_radius(p.x[i][0], p.h[i]), radius(p, i)) : radius(p, i);
      const double circumference = circumference_[i] = two_pi * R_[i];
      rho_[i] = p.rho[i];
      pressure_[i] = p.pressure[i];
      p.rho[i] *= circumference;
      p.pressure[i] *= circumference;
    }
    ring_image_masses(p, images);
  }

  /// The physical rho, P and image masses back (bitwise: the kept values).
  void restore(Particles<2>& p) const {
    const std::size_t rows = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < rows; ++i) {
      p.rho[i] = rho_[i];
      p.pressure[i] = pressure_[i];
    }
    restore_image_masses(p);
  }

  /// The axis factor (A3)-(A3a) on the planar state (eta, after to_planar):
  /// before the strength pass, which needs g_i for (A9)-(A10), and finish_rates.
  void axis_factor(const Particles<2>& p, const neighbour::HalfPairList& pairs, RateEvaluator<2>& rates) {
    const std::size_t rows = p.size(), n = p.real();
    weight_.resize(rows);
    g_.resize(n);
    if (difference_) {
#pragma omp parallel for schedule(static)
      for (std::size_t j = 0; j < rows; ++j) weight_[j] = p.m[j] / p.rho[j];  // m_j/eta_j
      rates.kernel_gradient_difference(p, pairs, weight_, R_, slope_);        // (A3b)
    } else {
#pragma omp parallel for schedule(static)
      for (std::size_t j = 0; j < rows; ++j) weight_[j] = p.m[j] / p.rho[j] * R_[j];  // (m_j/eta_j) R_j
      rates.kernel_gradient_sum(p, pairs, weight_, slope_);                           // (A3)
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) g_[i] = std::clamp(slope_[i][0], 0.0, 1.0);  // (A3a)
  }

  /// What the strength pass needs for (A9)-(A12): 2 pi R_k of the last to_planar
  /// and g_i of the last axis_factor.
  HoopStrength hoop_strength() const { return {&circumference_, &g_}; }

  /// After the planar rates (A2) on (eta, P~) and axis_factor (A3): the hoop
  /// terms (A4)-(A5), d eta/dt -> drho/dt (A6), and the physical rho, P back.
  void finish_rates(Particles<2>& p) {
    const std::size_t n = p.real();
    restore(p);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double r = R_[i], g = g_[i], v_r = p.v[i][0];
      const double hoop = g * p.pressure[i] / (p.rho[i] * r);
      p.dv_dt[i][0] += hoop;                                                // (A4)
      p.de_dt[i] -= hoop * v_r;                                             // (A5)
      p.drho_dt[i] = p.drho_dt[i] / (two_pi * r) - g * p.rho[i] * v_r / r;  // (A6)
    }
  }

  /// (A7) on the real particles (images take their source's rho after
  /// Boundaries::update_images).
  void summation_density(Particles<2>& p, const neighbour::HalfPairList& pairs, RateEvaluator<2>& rates,
                         const Images& images) {
    const std::size_t n = p.real();
    ring_image_masses(p, images);
    rates.summation_density(p, pairs);  // eta_i = sum_j m_j W_ij
    restore_image_masses(p);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) p.rho[i] /= two_pi * std::max(mean_radius(p.x[i][0], p.h[i]), radius(p, i));
  }

  /// The axis factor g_i of the last axis_factor (A3), unclamped, for tests and output.
  const std::vector<Vec>& slope() const { return slope_; }

 private:
  void ring_image_masses(Particles<2>& p, const Images& images) {
    const std::size_t n = p.real(), count = images.size();
    image_mass_.resize(count);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t g = n + k, s = images[k].source;
      image_mass_[k] = p.m[g];
      p.m[g] = p.m[s] * (radius(p, g) / radius(p, s));
    }
  }
  void restore_image_masses(Particles<2>& p) const {
    const std::size_t n = p.real(), count = image_mass_.size();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < count; ++k) p.m[n + k] = image_mass_[k];
  }

  static constexpr int table_points = 1024;
  bool summation_, difference_;
  double support_;
  std::vector<double> mean_radius_;    ///< (A8) at zeta = k S / table_points
  std::vector<double> R_;              ///< R_i of (A1)-(A6), every row, from the last to_planar
  std::vector<double> circumference_;  ///< 2 pi R_i of (A1), every row
  std::vector<double> g_;              ///< g_i of (A3a), the real rows
  std::vector<double> rho_, pressure_, weight_, image_mass_;
  std::vector<Vec> slope_;
};

}  // namespace sph::physics
