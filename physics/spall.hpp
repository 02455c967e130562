#pragma once
// Spall cut-off: a hydrodynamic tensile limit with failure, per material.
// Hydro-only Mie-Grueneisen material holds any tension, so a plate pulled
// apart by release waves stays stuck together. Here a particle whose pressure
// falls below the material's minimum pressure P_min (< 0, minus its spall
// strength) fails, for good: from then on its pressure is max(P, 0), so it
// takes compression but no tension, and debris separates where the material
// spalled. Intact particles keep the EOS pressure. No P_min (the default) is
// the paper's hydro-only method.
//
// When a particle fails (material.spall_model):
//  - "sustained" (the default): once its pressure has stayed below P_min for
//    `delay` kernel sound-crossing times, sum of dt c_i / h_i over the steps
//    (material.spall_delay, default 2: the support radius 2h crossed once).
//    A tension pulse shorter than that is not resolved by the kernel: at a
//    free surface SPH smears the release fan over ~2h, and the outer rows
//    overshoot the free-surface velocity and go into a tension of several GPa
//    for about 2 h/c while the bulk pulls them back; the exact surface is at
//    P = 0 throughout. Failing there freezes the overshoot (a 1D aluminium
//    breakout: the rear particle +9.8 % fast instead of +0.8 %, issue 15;
//    validation/cases/breakout). Genuine spall, where two release waves cross
//    inside the material, holds its tension for many kernel crossing times and
//    fails a few crossing times later.
//  - "instant": at the first evaluation below P_min (the cut-off as it was
//    before; the breakout overshoot stays).
#include <algorithm>
#include <limits>

#include "physics/choice.hpp"

namespace sph::physics {

struct SustainedTension {
  static constexpr Choice choice{"sustained",
                                 "fails once P < P_min has lasted spall_delay kernel crossing times h/c (no failure "
                                 "in the unresolved tension pulse of a free-surface release)"};
};
struct InstantFailure {
  static constexpr Choice choice{"instant", "fails at the first evaluation with P < P_min (the earlier cut-off)"};
};
/// Every spall model a deck can name (material.spall_model); the first is the default.
using SpallModels = TypeList<SustainedTension, InstantFailure>;

struct SpallCutoff {
  enum class Model { sustained, instant };                             ///< in the order of SpallModels
  double minimum_pressure = -std::numeric_limits<double>::infinity();  ///< P_min [Pa]
  Model model = Model::sustained;
  double delay = 2.0;  ///< sustained: kernel crossing times h/c below P_min before failure

  bool active() const { return minimum_pressure > -std::numeric_limits<double>::infinity(); }

  /// The pressure a particle carries, given its EOS pressure. `failed` (0
  /// intact, 1 failed) is set when the model fails the particle; `clock` is
  /// the crossing times h/c it has spent below P_min in a row, advanced by
  /// `crossings` = dt c / h (0 at an evaluation that ends no step) and reset
  /// when the pressure is back above P_min. Without a cut-off (inactive) the
  /// pressure is the EOS's, max(P, 0) for a particle failed otherwise (by damage).
  double apply(double pressure, double& failed, double& clock, double crossings) const {
    if (failed == 0.0 && active()) {
      if (pressure >= minimum_pressure) {
        clock = 0.0;
      } else if (model == Model::instant) {
        failed = 1.0;
      } else {
        clock += crossings;
        if (clock >= delay) failed = 1.0;
      }
    }
    return failed != 0.0 ? std::max(pressure, 0.0) : pressure;
  }
};

}  // namespace sph::physics
