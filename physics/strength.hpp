#pragma once
// Material strength: the deviatoric stress S of an elastic-plastic solid, in
// the rate form of Libersky & Petschek (1991, "Smooth particle hydrodynamics
// with strength of materials", LNP 395, 248) and Libersky, Petschek, Carney,
// Hipp & Allahdadi (JCP 109 (1993) 67), as written by Gray, Monaghan & Swift
// (CMAME 190 (2001) 6641, eqs. 2-6):
//   (S1) sigma = -P I + S                       total stress, S symmetric and traceless
//   (S2) dS/dt = 2G (eps' ) + Omega S - S Omega  Hooke's law with the Jaumann rate,
//        eps' = eps - tr(eps)/3 I,  eps = (L + L^T)/2,  Omega = (L - L^T)/2,  L_ab = dv_a/dx_b
//   (S3)-(S5) the SPH sums: physics/strength_rates.hpp
//   (S6) von Mises: sigma_eq = sqrt(3/2 S:S) <= Y; beyond it the radial return
//        of Wilkins (1964, "Calculation of elastic-plastic flow", Methods in
//        Computational Physics 3, 211): S <- (Y / sigma_eq) S, and the
//        equivalent plastic strain grows by (sigma_eq - Y) / (3G)
//   (S7) Johnson & Cook (1983, 7th Int. Symp. Ballistics, The Hague, 541):
//        Y = (A + B eps_p^n) (1 + C ln max(eps_dot / eps_dot_0, 1)) (1 - T*^m),
//        eps_dot the plastic strain rate of the last step (or, chosen, the total one),
//        T* = (T - T_room) / (T_melt - T_room) clamped to [0, 1]
//   (S8) T = T_room + max(e, 0) / c_v: e counts from the reference state at
//        T_room (the Mie-Grueneisen e = 0 at rho0), all of it taken as heat;
//        the cold compression energy is not subtracted (it is < 10 % of e at
//        the pressures of the paper's impacts), so T is an upper estimate
//   (S9) the signal speed of the solid, c_L = sqrt(c^2 + 4G/(3 rho)): the
//        Courant step and the viscosity take it in place of the bulk c where
//        the material carries shear (Y > 0)
// Y = 0 (S = 0: no shear) where the material is melted (T >= T_melt) or the
// particle has failed: by the spall cut-off (physics/spall.hpp) or by the
// damage model (physics/damage.hpp, (D1)-(D3), accumulated in apply_yield).
//
// Out of plane. The table holds S in Dim dimensions; the strain is uniaxial
// (1D) or plane (2D), so eps_zz (and eps_yy in 1D) is 0, Omega has no
// out-of-plane part, and S stays traceless: the out-of-plane diagonal is
// -tr(S)/(3 - Dim) each (S_zz = -(S_xx + S_yy) in 2D; S_yy = S_zz = -S_xx/2 in
// 1D), carried exactly by the in-plane components. The contractions below
// (S:S, eps':eps') include it. Axisymmetric RZ: the out-of-plane axis is the
// hoop direction theta, S_thetatheta = -(S_rr + S_zz) the same way, and its
// strain rate eps_thetatheta = g v_r / r is not 0: deviatoric_rate takes it
// (S2a)-(S2b); physics/axisymmetric.hpp (A9)-(A12).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "physics/choice.hpp"
#include "physics/damage.hpp"
#include "physics/particles.hpp"
#include "physics/sym_tensor.hpp"

namespace sph::physics {

struct NoStrength {
  static constexpr Choice choice{"none", "a fluid: no deviatoric stress (the paper's hydrodynamics)"};
};
struct VonMises {
  static constexpr Choice choice{"von_mises",
                                 "elastic-perfectly plastic: Hooke + Jaumann, von Mises yield Y0, radial return"};
};
struct JohnsonCook {
  static constexpr Choice choice{
      "johnson_cook", "elastic-plastic with Johnson-Cook flow stress (hardening, strain rate, thermal softening)"};
};
/// Every strength model a deck can name (material.strength); the first is the default.
using StrengthModels = TypeList<NoStrength, VonMises, JohnsonCook>;

/// One material's strength, SI. The Johnson-Cook constants keep their defaults
/// (no hardening, no rate or thermal term) for von Mises.
struct Strength {
  enum class Model { none, von_mises, johnson_cook };  ///< in the order of StrengthModels
  Model model = Model::none;
  double shear_modulus = 0.0;               ///< G [Pa]
  double yield_stress = 0.0;                ///< Y0 (von Mises) or A (Johnson-Cook) [Pa]
  double hardening_modulus = 0.0;           ///< B [Pa]
  double hardening_exponent = 1.0;          ///< n
  double strain_rate_coefficient = 0.0;     ///< C
  double thermal_softening_exponent = 1.0;  ///< m
  double reference_strain_rate = 1.0;       ///< eps_dot_0 [1/s]
  /// The rate of (S7): the equivalent plastic strain rate of the last step
  /// (Johnson & Cook's own definition, "the dimensionless plastic strain
  /// rate"; zero where the material is elastic; LS-DYNA's *MAT_JOHNSON_COOK
  /// VP = 1) or the equivalent total strain rate of the velocity gradient
  /// (LS-DYNA's default VP = 0).
  enum class RateMeasure { plastic, total };  ///< in the order of strain_rate_measures()
  RateMeasure rate_measure = RateMeasure::plastic;
  double room_temperature = 293.0;                                       ///< T_room [K]
  double melting_temperature = std::numeric_limits<double>::infinity();  ///< T_melt [K]
  double specific_heat = std::numeric_limits<double>::infinity();        ///< c_v [J/kg/K]
  Damage damage;  ///< the fracture model (D1)-(D3), none by default (physics/damage.hpp)

  bool active() const { return model != Model::none; }

  /// (S8)
  double temperature(double e) const { return room_temperature + std::max(e, 0.0) / specific_heat; }
  /// T* of (S7) and (D1), clamped to [0, 1].
  double homologous_temperature(double e) const {
    return std::clamp((temperature(e) - room_temperature) / (melting_temperature - room_temperature), 0.0, 1.0);
  }
  /// eps_dot* of (S7) and (D1): the rate over eps_dot_0, at least 1 (no strengthening below eps_dot_0).
  double rate_ratio(double eps_dot_eq) const { return std::max(eps_dot_eq / reference_strain_rate, 1.0); }

  /// The flow stress Y for plastic strain eps_p, equivalent strain rate
  /// eps_dot_eq [1/s] and specific internal energy e; 0 when melted.
  double flow_stress(double eps_p, double eps_dot_eq, double e) const {
    const double T = temperature(e);
    if (T >= melting_temperature) return 0.0;
    if (model != Model::johnson_cook) return yield_stress;  // (S6)
    const double hardening = yield_stress + hardening_modulus * std::pow(std::max(eps_p, 0.0), hardening_exponent);
    const double rate = 1.0 + strain_rate_coefficient * std::log(rate_ratio(eps_dot_eq));
    return hardening * rate * (1.0 - std::pow(homologous_temperature(e), thermal_softening_exponent));  // (S7)
  }
};

/// The named entry `name` of physics/strength.cpp's table (copper, aluminium,
/// zinc), each value with its source there; the yield stress is Y0 for von
/// Mises, A for Johnson-Cook (out.model must be set first), and the
/// Johnson-Cook fracture constants D1-D5 go to out.damage. An entry without
/// Johnson-Cook constants (zinc) gives NaN for them. False for an unknown name.
bool strength_library(const std::string& name, Strength& out);

/// The full (3x3) double contraction A:B of two tensors held in Dim
/// dimensions, out-of-plane diagonal -tr/(3 - Dim) each for a traceless one.
template <int Dim>
double contraction(const SymTensor<Dim>& a, const SymTensor<Dim>& b) {
  double sum = 0.0;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) sum += a(r, c) * b(r, c);
  return sum;
}
template <int Dim>
double traceless_contraction(const SymTensor<Dim>& s) {
  double trace = 0.0;
  for (int r = 0; r < Dim; ++r) trace += s(r, r);
  return contraction(s, s) + (Dim < 3 ? trace * trace / (3 - Dim) : 0.0);
}
/// sigma_eq = sqrt(3/2 S:S) of (S6).
template <int Dim>
double von_mises_stress(const SymTensor<Dim>& S) {
  return std::sqrt(1.5 * traceless_contraction(S));
}

/// What (S2) gives for one particle from its velocity gradient L (L_ab = dv_a/dx_b).
template <int Dim>
struct DeviatoricRate {
  SymTensor<Dim> dS_dt;           ///< (S2)
  double work = 0.0;              ///< S:eps (times 1/rho: the (S5) de/dt)
  double equivalent_strain_rate;  ///< sqrt(2/3 eps':eps') [1/s], the rate of (S7)
};

/// S:eps, eps = (L + L^T)/2 and the out-of-plane eps_out (0 in plane and uniaxial strain;
/// RZ's hoop rate, (A10)): the work of (S5) per unit volume (S2b).
template <int Dim>
double stress_power(const SymTensor<Dim>& S, const Eigen::Matrix<double, Dim, Dim>& L, double eps_out = 0.0) {
  const Eigen::Matrix<double, Dim, Dim> eps = 0.5 * (L + L.transpose());
  const Eigen::Matrix<double, Dim, Dim> s = S.matrix();
  // S_out = -tr(S) in 2D; the out-of-plane rates are 0 in 1D.
  return (s.array() * eps.array()).sum() + (Dim == 2 ? -s.trace() * eps_out : 0.0);
}

/// eps_out: the out-of-plane strain rate, 0 in plane strain (Dim = 2) and
/// uniaxial strain (Dim = 1); in RZ the hoop rate eps_thetatheta of (A10)
/// (physics/axisymmetric.hpp). Dim = 2 only: in 1D both out-of-plane rates are 0.
///   (S2a) eps'_ab = eps_ab - tr/3 delta_ab, tr = eps_aa + eps_out; the out-of-plane
///         dS_out/dt = 2G (eps_out - tr/3) is carried by tracelessness (Omega has no
///         out-of-plane part, and tr(Omega S - S Omega) = 0)
///   (S2b) S:eps and eps':eps' include S_out eps_out and (eps_out - tr/3)^2
template <int Dim>
DeviatoricRate<Dim> deviatoric_rate(const Eigen::Matrix<double, Dim, Dim>& L, const SymTensor<Dim>& S, double G,
                                    double eps_out = 0.0) {
  using Matrix = Eigen::Matrix<double, Dim, Dim>;
  const Matrix eps = 0.5 * (L + L.transpose()), Omega = 0.5 * (L - L.transpose());
  const double third_trace = (eps.trace() + eps_out) / 3.0;  // (S2a)
  const Matrix s = S.matrix(), jaumann = Omega * s - s * Omega;
  DeviatoricRate<Dim> out;
  // The out-of-plane eps': eps_out - tr/3 (2D), -tr/3 twice (1D, eps_out = 0).
  const double out_dev = eps_out - third_trace;
  double eps_dev2 = (3 - Dim) * out_dev * out_dev;  // (S2b)
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) {
      const double eps_dev = eps(a, b) - (a == b ? third_trace : 0.0);
      out.dS_dt(a, b) = 2.0 * G * eps_dev + jaumann(a, b);  // (S2)
      eps_dev2 += (a == b ? 1.0 : 2.0) * eps_dev * eps_dev;
    }
  out.work = stress_power(S, L, eps_out);  // (S2b)
  out.equivalent_strain_rate = std::sqrt(2.0 / 3.0 * eps_dev2);
  return out;
}

/// The RZ inputs of the strength pass (physics/axisymmetric.hpp): none in a planar run.
struct HoopStrength {
  const std::vector<double>* circumference = nullptr;  ///< 2 pi R_k of (A1), every row
  const std::vector<double>* axis_factor = nullptr;    ///< g_i of (A3a), the real rows
  bool active() const { return circumference != nullptr; }
};

/// (S6) on one particle: S returned to the yield surface of flow stress Y;
/// returns sigma_eq before the return.
template <int Dim>
double radial_return(SymTensor<Dim>& S, double Y) {
  const double sigma_eq = von_mises_stress(S);
  if (sigma_eq > Y) S = (sigma_eq > 0.0 ? Y / sigma_eq : 0.0) * S;
  return sigma_eq;
}

/// The history of a strength run, added to the table at set-up
/// (Particles::add_field) and walked like every field.
template <int Dim>
struct StrengthFields {
  std::vector<double>* plastic_strain;       ///< eps_p of (S6)-(S7), history, in snapshots
  std::vector<double>* strain_rate;          ///< eps_dot_eq of the last evaluation [1/s], derived
  std::vector<double>* plastic_strain_rate;  ///< d eps_p / dt over the last step [1/s], history, in snapshots
  std::vector<double>* von_mises;            ///< sigma_eq after the return [Pa], derived, in snapshots
  std::vector<double>*
      flow_stress;  ///< Y of the last return [Pa] (0: no shear: melted, failed, a fluid), derived, in snapshots
  std::vector<double>* shear_modulus;     ///< G of the particle's material [Pa], constant
  std::vector<double>* damage = nullptr;  ///< D of (D2), history, in snapshots (runs with a damage model only)
};

/// `with_damage`: some material has a damage model, and the table carries D.
template <int Dim>
StrengthFields<Dim> add_strength_fields(Particles<Dim>& p, bool with_damage = false) {
  return {&p.template add_field<double>("plastic_strain", "-", Role::history, true),
          &p.template add_field<double>("strain_rate", "1/s", Role::derived, false),
          &p.template add_field<double>("plastic_strain_rate", "1/s", Role::history, true),
          &p.template add_field<double>("von_mises_stress", "Pa", Role::derived, true),
          &p.template add_field<double>("flow_stress", "Pa", Role::derived, true),
          &p.template add_field<double>("shear_modulus", "Pa", Role::constant, false),
          with_damage ? &p.template add_field<double>("damage", "-", Role::history, true) : nullptr};
}
/// (S6)-(S7) over the real particles: S on the yield surface of its flow
/// stress, 0 for a failed or melted particle or a material without strength.
/// At a step's end (`step` > 0, the step's length) the plastic strain grows by
/// (sigma_eq - Y)/(3G) (S6) where Y > 0 (not in melt or failed material), and
/// the plastic strain rate is that growth over the step; inside a step
/// (`step` = 0: the predicted state) only S is returned. With a damage
/// field, the step's end also accumulates D (D2) at the triaxiality -P/Y of
/// the end state, fails the particle at D = 1 (D3; S = 0 at once), and sets
/// D = 1 where the spall cut-off has failed it. Per-particle work only:
/// bitwise the same for any thread count.
template <int Dim>
void apply_yield(Particles<Dim>& p, const StrengthFields<Dim>& f, const std::vector<Strength>& strength_of_material,
                 double step) {
  const std::size_t n = p.real();
  std::vector<double>& eps_p = *f.plastic_strain;
  std::vector<double>& plastic_rate = *f.plastic_strain_rate;
  const std::vector<double>& rate = *f.strain_rate;
  std::vector<double>& sigma_eq = *f.von_mises;
  std::vector<double>& Y_of = *f.flow_stress;
  std::vector<double>* const damage = f.damage;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Strength& m = strength_of_material[static_cast<std::size_t>(p.material[i])];
    const double eps_dot = m.rate_measure == Strength::RateMeasure::plastic ? plastic_rate[i] : rate[i];
    const double Y = m.active() && p.failed[i] == 0.0 ? m.flow_stress(eps_p[i], eps_dot, p.e[i]) : 0.0;
    const double before = radial_return(p.S[i], Y);
    if (step > 0.0) {
      const double d_eps_p = before > Y && Y > 0.0 && m.shear_modulus > 0.0 ? (before - Y) / (3.0 * m.shear_modulus)
                                                                            : 0.0;
      eps_p[i] += d_eps_p;
      plastic_rate[i] = d_eps_p / step;
      if (damage) {
        double& D = (*damage)[i];
        if (m.damage.active() && d_eps_p > 0.0) {
          const double sigma_star = -p.pressure[i] / Y;  // (D1)'s triaxiality, sigma_eq = Y on the yield surface
          const double eps_f = m.damage.fracture_strain(sigma_star, m.rate_ratio(plastic_rate[i]),
                                                        m.homologous_temperature(p.e[i]));
          D = Damage::accumulate(D, d_eps_p, eps_f);  // (D2)
          if (D >= 1.0) {                             // (D3)
            p.failed[i] = 1.0;
            p.S[i] = SymTensor<Dim>::Zero();
            sigma_eq[i] = Y_of[i] = 0.0;
            continue;
          }
        }
        if (p.failed[i] != 0.0) D = 1.0;  // failed by the spall cut-off
      }
    }
    sigma_eq[i] = std::min(before, Y);
    Y_of[i] = Y;
  }
}

/// (S9): the sound speed of every real particle that carries shear (flow
/// stress > 0 at the last return) raised to the longitudinal c_L, after the
/// EOS has set the bulk c. Melted or failed material has no shear wave: its
/// c stays the bulk one (else expanded debris, rho << rho0, would set the
/// Courant step with 4G/(3 rho)).
template <int Dim>
void longitudinal_sound_speed(Particles<Dim>& p, const StrengthFields<Dim>& f) {
  const std::size_t n = p.real();
  const std::vector<double>& shear_modulus = *f.shear_modulus;
  const std::vector<double>& Y = *f.flow_stress;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (shear_modulus[i] > 0.0 && Y[i] > 0.0)
      p.sound_speed[i] = std::sqrt(p.sound_speed[i] * p.sound_speed[i] + 4.0 * shear_modulus[i] / (3.0 * p.rho[i]));
}

}  // namespace sph::physics
