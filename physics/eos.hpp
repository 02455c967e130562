#pragma once
// Equations of state: pressure and adiabatic sound speed from (rho, e).
// An EOS knows nothing of particles; physics/state_update.hpp applies them.
// Sound speeds are the adiabatic c^2 = (dP/drho)_e + (P/rho^2)(dP/de)_rho.
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "physics/choice.hpp"

namespace sph::physics {

struct EosState {
  double pressure;
  double sound_speed;
};

/// Ideal gas P = (gamma - 1) rho e (the paper's shock tube and explosion).
struct IdealGas {
  static constexpr Choice choice{"ideal_gas", "P = (gamma - 1) rho e (the paper's shock tube and explosion)"};
  static constexpr bool energy_from_zero = true;  ///< e >= 0 (physics/state_update.hpp: find_negative_energy)
  double gamma = 1.4;
  EosState operator()(double rho, double e) const {
    const double p = (gamma - 1.0) * rho * e;
    return {p, std::sqrt(std::max(gamma * (gamma - 1.0) * e, 0.0))};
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
  EosState operator()(double rho, double /*e*/) const {
    return {reference_pressure + sound_speed * sound_speed * (rho - reference_density), sound_speed};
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

  EosState operator()(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    const bool compressed = mu >= 0.0;
    const double f = compressed ? mu * (k1 + mu * (k2 + mu * k3)) : k1 * mu;
    const double df = compressed ? k1 + mu * (2.0 * k2 + 3.0 * mu * k3) : k1;
    double G, dG;
    if (form == Form::consistent) {
      G = 1.0 - gamma0 * mu / (2.0 * (1.0 + mu));
      dG = -gamma0 / (2.0 * (1.0 + mu) * (1.0 + mu));
    } else {
      G = 1.0 - 0.5 * gamma0 * mu;
      dG = -0.5 * gamma0;
    }
    const double p = f * G + gamma0 * rho0 * e;  // eq. (9)
    const double c2 = (df * G + f * dG) / rho0 + gamma0 * rho0 * p / (rho * rho);
    return {p, std::sqrt(std::max(c2, 0.01 * c0_squared()))};  // a NaN c2 stays NaN (std::max), for the state check
  }
};

using EquationOfState = std::variant<IdealGas, IsothermalGas, MieGruneisen>;

/// Table 1 of the paper in SI (1 kbar = 1e8 Pa, 1 g/cm^3 = 1000 kg/m^3).
/// Zinc: the printed 11.346 g/cm^3 is lead's density; zinc's 7.14 is used (it
/// gives c0 = 3.05 km/s, zinc's Hugoniot intercept; reference/README.md).
/// Returns false for an unknown name.
bool table1_material(const std::string& name, MieGruneisen& out);

}  // namespace sph::physics
