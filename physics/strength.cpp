#include "physics/strength.hpp"

#include <cmath>
#include <limits>

namespace sph::physics {

// Named strength data (material.strength_library). Sources:
//  [S96]  D. J. Steinberg, "Equation of state and strength properties of
//         selected materials", LLNL UCRL-MA-106439 Change 1 (1996): the
//         Steinberg-Guinan G0 and Y0 (room temperature, zero pressure), Cp.
//  [JC83] G. R. Johnson & W. H. Cook, "A constitutive model and data for metals
//         subjected to large strains, high strain rates and high temperatures",
//         Proc. 7th Int. Symp. Ballistics, The Hague (1983) 541, Table 1.
//  [L01]  D. R. Lesuer, G. J. Kay & M. M. LeBlanc, "Modeling large-strain,
//         high-rate deformation in metals", LLNL UCRL-JC-134118 (2001): the
//         6061-T6 Johnson-Cook set (strength and fracture).
//  [JC85] G. R. Johnson & W. H. Cook, "Fracture characteristics of three metals
//         subjected to various strains, strain rates, temperatures and
//         pressures", Eng. Fract. Mech. 21 (1985) 31: OFHC copper D1-D5.
// The primaries were not at hand here; the numbers were read from codes that
// transcribe them and agree: Uintah's MPM material files
// (src/StandAlone/inputs/MPM/MaterialData: SCG_*.xml from [S96],
// JohnsonCookPlastic*.xml, MatConst*.xml; JohnsonCookDamageOFHCCopper.xml and
// JCDamage6061T6Al.xml for D1-D5), Spheral's Taylor-impact test (Cu [S96]),
// LAMMPS's machdyn aluminium example (6061-T6 [L01]).
// Zinc has no published Johnson-Cook set that we found: its entry gives the
// elastic-perfectly plastic data only, and a Johnson-Cook zinc deck gives its own.
bool strength_library(const std::string& name, Strength& out) {
  constexpr double GPa = 1e9, MPa = 1e6, none = std::numeric_limits<double>::quiet_NaN();
  struct Row {
    const char* name;
    double G, Y0;               // [GPa]
    double A, B, n, C, m;       // Johnson-Cook [MPa, MPa, -, -, -]; NaN: none
    double T_melt, c_heat;      // [K], [J/kg/K]
    double D1, D2, D3, D4, D5;  // Johnson-Cook fracture (D1); NaN: none
  };
  static const Row table[] = {
      // OFHC copper: G0 47.7 GPa, Y0 0.12 GPa [S96]; A 90 MPa, B 292 MPa, n 0.31, C 0.025, m 1.09,
      // T_melt 1356 K, c 383 J/kg/K [JC83]; D1-D5 0.54, 4.89, -3.03, 0.014, 1.12 [JC85]
      {"copper", 47.7, 0.12, 90, 292, 0.31, 0.025, 1.09, 1356, 383, 0.54, 4.89, -3.03, 0.014, 1.12},
      // 6061-T6 aluminium: G0 27.6 GPa, Y0 0.29 GPa [S96]; A 324 MPa, B 114 MPa, n 0.42, C 0.002,
      // m 1.34, T_melt 925 K, c 896 J/kg/K [L01] (as in Uintah's JCPlastic6061T6Al.xml, MatConst6061T6Al.xml);
      // D1-D5 -0.77, 1.45, -0.47, 0, 1.60 [L01] (Uintah's JCDamage6061T6Al.xml)
      {"aluminium", 27.6, 0.29, 324, 114, 0.42, 0.002, 1.34, 925, 896, -0.77, 1.45, -0.47, 0.0, 1.60},
      // zinc: G0 39.5 GPa, Y0 0.15 GPa, Cp 389 J/kg/K [S96]; T_melt 692.7 K, the melting point at 1 bar
      // (CRC Handbook of Chemistry and Physics), not [S96]'s melt-law Tm0 900 K
      {"zinc", 39.5, 0.15, none, none, none, none, none, 692.7, 389, none, none, none, none, none},
  };
  for (const Row& r : table) {
    if (name != r.name && !(name == "aluminum" && std::string(r.name) == "aluminium")) continue;
    const bool jc = out.model == Strength::Model::johnson_cook;
    out.shear_modulus = r.G * GPa;
    out.yield_stress = jc ? r.A * MPa : r.Y0 * GPa;  // NaN: no Johnson-Cook A
    out.hardening_modulus = r.B * MPa;
    out.hardening_exponent = r.n;
    out.strain_rate_coefficient = r.C;
    out.thermal_softening_exponent = r.m;
    out.reference_strain_rate = 1.0;
    out.room_temperature = 294.0;
    out.melting_temperature = r.T_melt;
    out.specific_heat = r.c_heat;
    out.damage.d1 = r.D1;
    out.damage.d2 = r.D2;
    out.damage.d3 = r.D3;
    out.damage.d4 = r.D4;
    out.damage.d5 = r.D5;
    return true;
  }
  return false;
}

}  // namespace sph::physics
