#pragma once
// Damage: the cumulative fracture model of Johnson & Cook (1985, "Fracture
// characteristics of three metals subjected to various strains, strain rates,
// temperatures and pressures", Eng. Fract. Mech. 21, 31, eqs. 1-2), for a
// material with strength (physics/strength.hpp):
//   (D1) eps_f = [D1 + D2 exp(D3 sigma*)] [1 + D4 ln eps_dot*] [1 + D5 T*]
//        sigma* = sigma_m / sigma_eq = -P / sigma_eq  (the stress triaxiality),
//        eps_dot* = max(eps_dot_p / eps_dot_0, 1) and T* as in (S7)
//   (D2) D += delta eps_p / eps_f  over each step's plastic strain increment (D = 0 at rest);
//        eps_f <= 0 (a negative D1 at high triaxiality) fails at the first plastic increment
//   (D3) D >= 1: the particle fails for good (Particles::failed = 1, D = 1): from then on
//        it carries no shear (Y = 0) and no tension (P >= 0, physics/state_update.hpp)
// Johnson & Cook fit (D1) for sigma* <= 1.5 and leave higher triaxialities,
// where the fracture strain is that of spall, to a separate tensile
// criterion; LS-DYNA's *MAT_JOHNSON_COOK likewise pairs the D1-D5 failure with
// a pressure cut-off. Here that criterion is the spall cut-off
// (physics/spall.hpp, material.minimum_pressure), which a deck may give
// beside the damage model: either fails the particle, and D = 1 then. The
// damage does not soften the intact material (JC 1985: the stress is that of
// the undamaged material until D = 1).
#include <algorithm>
#include <cmath>

#include "physics/choice.hpp"

namespace sph::physics {

struct NoDamage {
  static constexpr Choice choice{"none", "no fracture model: only the spall cut-off, if given, fails a particle"};
};
struct JohnsonCookDamage {
  static constexpr Choice choice{
      "johnson_cook",
      "Johnson & Cook (1985) cumulative fracture: D = sum d eps_p / eps_f(triaxiality, rate, T); D = 1 fails"};
};
/// Every damage model a deck can name (material.damage); the first is the default.
using DamageModels = TypeList<NoDamage, JohnsonCookDamage>;

/// One material's fracture model and constants (D1)-(D3).
struct Damage {
  enum class Model { none, johnson_cook };  ///< in the order of DamageModels
  Model model = Model::none;
  double d1 = 0.0, d2 = 0.0, d3 = 0.0, d4 = 0.0, d5 = 0.0;  ///< D1-D5 of (D1)

  bool active() const { return model != Model::none; }

  /// (D1): the fracture strain at triaxiality sigma_star, rate ratio
  /// rate_star = max(eps_dot_p / eps_dot_0, 1) and homologous temperature T_star.
  double fracture_strain(double sigma_star, double rate_star, double T_star) const {
    return (d1 + d2 * std::exp(d3 * sigma_star)) * (1.0 + d4 * std::log(rate_star)) * (1.0 + d5 * T_star);  // (D1)
  }

  /// (D2)-(D3): the damage after a plastic increment d_eps_p at fracture strain eps_f.
  static double accumulate(double D, double d_eps_p, double eps_f) {
    if (d_eps_p <= 0.0) return D;
    return eps_f <= 0.0 ? 1.0 : std::min(1.0, D + d_eps_p / eps_f);  // (D2)
  }
};

}  // namespace sph::physics
