#pragma once
// Equations of state: pressure and adiabatic sound speed from (rho, e).
// An EOS knows nothing of particles; physics/state_update.hpp applies them.
// Sound speeds are the adiabatic c^2 = (dP/drho)_e + (P/rho^2)(dP/de)_rho.
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "physics/arithmetic.hpp"
#include "physics/choice.hpp"

namespace sph::physics {

/// Pressure and sound speed of one state (T = double), or of a pack of
/// states (T = 8 lanes: physics/eos_rows_avx512.cpp). Each EOS writes its
/// formulas once, as state<T>, with physics/arithmetic.hpp's operations, in
/// the same order of operations for both, so the packs are bitwise the
/// scalar results (that file is built without fused multiply-adds).
template <class T>
struct EosStateOf {
  T pressure;
  T sound_speed;
};
using EosState = EosStateOf<double>;

/// Ideal gas P = (gamma - 1) rho e (the paper's shock tube and explosion).
struct IdealGas {
  static constexpr Choice choice{"ideal_gas", "P = (gamma - 1) rho e (the paper's shock tube and explosion)"};
  static constexpr bool energy_from_zero = true;  ///< e >= 0 (physics/state_update.hpp: find_negative_energy)
  double gamma = 1.4;
  EosState operator()(double rho, double e) const { return state(rho, e); }
  template <class T>
  EosStateOf<T> state(T rho, T e) const {
    const T p = (gamma - 1.0) * rho * e, c2 = gamma * (gamma - 1.0) * e;
    return {p, sqrt(select(c2 < 0.0, T(0.0), c2))};  // std::max(c2, 0): a NaN stays NaN
  }
};

/// Isothermal gas P = P0 + c^2 (rho - rho0) (rho0 = P0 = 0 gives P = c^2 rho).
/// The offset form lets two fluids of different c share a contact pressure.
struct IsothermalGas {
  static constexpr Choice choice{"isothermal", "P = P0 + c^2 (rho - rho0) (the paper's Rayleigh-Taylor fluids)"};
  static constexpr bool energy_from_zero = false;  ///< P does not depend on e
  double sound_speed = 1.0;
  double reference_density = 0.0;
  double reference_pressure = 0.0;
  EosState operator()(double rho, double e) const { return state(rho, e); }
  template <class T>
  EosStateOf<T> state(T rho, T /*e*/) const {
    return {reference_pressure + sound_speed * sound_speed * (rho - reference_density), T(sound_speed)};
  }
};

/// Mie–Grüneisen, the paper's eq. (9): mu = rho/rho0 - 1,
///   P = (k1 mu + k2 mu^2 + k3 mu^3)(1 - Gamma mu / 2) + Gamma rho0 E.
/// Two readings (shared/reference/validation-notes.md §7.1):
///  - consistent (default): Gamma rho = Gamma0 rho0, the PUFF form, whose cold
///    factor is 1 - Gamma0 mu / (2 (1 + mu)); thermodynamically consistent;
///  - literal: Gamma constant, factor 1 - Gamma0 mu / 2, as printed.
/// In tension (mu < 0) the cold term is k1 mu alone (T1 = k1, T2 = 0).
/// c^2 is floored at (0.1 c0)^2 so that expanded states keep a sound speed.
struct MieGruneisen {
  static constexpr Choice choice{"mie_gruneisen", "the paper's eq. (9) with Table 1 metals (impacts, jet)"};
  static constexpr bool energy_from_zero = false;  ///< e counts from the reference state (rho0, e = 0)
  enum class Form { consistent, literal };
  double k1 = 0, k2 = 0, k3 = 0;  ///< [Pa]
  double gamma0 = 0;              ///< Grüneisen Gamma
  double rho0 = 0;                ///< reference density [kg/m^3]
  Form form = Form::consistent;

  double c0_squared() const { return k1 / rho0; }

  EosState operator()(double rho, double e) const { return state(rho, e); }
  template <class T>
  EosStateOf<T> state(T rho, T e) const {
    const T mu = rho / rho0 - 1.0;
    const auto compressed = mu >= 0.0;
    const T f = select(compressed, mu * (k1 + mu * (k2 + mu * k3)), k1 * mu);
    const T df = select(compressed, k1 + mu * (2.0 * k2 + 3.0 * mu * k3), T(k1));
    T G, dG;
    if (form == Form::consistent) {
      G = 1.0 - gamma0 * mu / (2.0 * (1.0 + mu));
      dG = -gamma0 / (2.0 * (1.0 + mu) * (1.0 + mu));
    } else {
      G = 1.0 - 0.5 * gamma0 * mu;
      dG = -0.5 * gamma0;
    }
    const T p = f * G + gamma0 * rho0 * e;  // eq. (9)
    const T c2 = (df * G + f * dG) / rho0 + gamma0 * rho0 * p / (rho * rho);
    const double floor =
        0.01 *
        (k1 /
         rho0);  // (0.1 c0)^2; not c0_squared(): no inline function of the 8-lane file may stand in for a scalar copy
    return {p, sqrt(select(c2 < floor, T(floor), c2))};  // std::max(c2, floor): a NaN c2 stays NaN, for the state check
  }
};

using EquationOfState = std::variant<IdealGas, IsothermalGas, MieGruneisen>;

/// Table 1 of the paper in SI (1 kbar = 1e8 Pa, 1 g/cm^3 = 1000 kg/m^3).
/// Zinc: the printed 11.346 g/cm^3 is lead's density; zinc's 7.14 is used (it
/// gives c0 = 3.05 km/s, zinc's Hugoniot intercept; reference/README.md).
/// Returns false for an unknown name.
bool table1_material(const std::string& name, MieGruneisen& out);

}  // namespace sph::physics
