#include "src/deck_schema.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "physics/axisymmetric.hpp"
#include "physics/eos.hpp"
#include "physics/gradh.hpp"
#include "physics/pair_terms.hpp"
#include "physics/smoothing_length.hpp"
#include "physics/strength.hpp"
#include "src/block_shapes.hpp"

namespace sph::driver {

namespace {

using T = KeyType;
using Q = Quantity;

/// A Mie-Gruneisen constant from the Table 1 metal named by `library`.
// A strength constant from material.strength_library (physics/strength.cpp), for the model named;
// `needed`: without a library the key is required (else it stays absent: its default in physics::Strength).
DeriveRule from_strength_library(double physics::Strength::*member, bool needed) {
  return [member, needed](const Entry& e, const Deck&) -> Derived {
    physics::Strength s;
    s.model = e.text("strength") == physics::JohnsonCook::choice.name ? physics::Strength::Model::johnson_cook
                                                                      : physics::Strength::Model::von_mises;
    if (!e.has("strength_library") || !physics::strength_library(e.text("strength_library"), s))
      return {std::nullopt, needed ? "no strength_library to take it from" : ""};
    if (std::isnan(s.*member))
      return {std::nullopt, "strength_library '" + e.text("strength_library") + "' has no Johnson-Cook constants"};
    return {DeckValue(s.*member), ""};
  };
}

// A Johnson-Cook fracture constant D1-D5 from material.strength_library (physics/strength.cpp);
// without a library the key is required.
DeriveRule from_fracture_library(double physics::Damage::*member) {
  return [member](const Entry& e, const Deck&) -> Derived {
    physics::Strength s;
    s.model = physics::Strength::Model::johnson_cook;
    if (!e.has("strength_library") || !physics::strength_library(e.text("strength_library"), s))
      return {std::nullopt, "no strength_library to take it from"};
    if (std::isnan(s.damage.*member))
      return {std::nullopt,
              "strength_library '" + e.text("strength_library") + "' has no Johnson-Cook fracture constants"};
    return {DeckValue(s.damage.*member), ""};
  };
}

DeriveRule from_library(double physics::MieGruneisen::*member) {
  return [member](const Entry& e, const Deck&) -> Derived {
    physics::MieGruneisen mg;
    if (!e.has("library") || !physics::table1_material(e.text("library"), mg))
      return {std::nullopt, "no library to take it from"};
    return {DeckValue(mg.*member), ""};
  };
}

/// Every key, in the order the reader reads a table and `sph keys` lists them.
std::vector<KeySpec> declare_keys() {
  const char* mg = "mie_gruneisen";
  return {
      key("case", "title", T::string).by_default("''").doc("free-text title of the case"),
      key("case", "dimension", T::integer)
          .by_default("2")
          .range(within(1, 3, false, false))
          .doc("spatial dimension: 1, 2 (planar, per unit depth) or 3"),
      choice("case", "geometry", geometries())
          .doc("planar, or axisymmetric for a 2D deck in (r, z): x[0] = r >= 0 is the radius, x[1] = z the "
               "axis, particles are rings, the axis r = 0 a mirror (physics/axisymmetric.hpp)"),
      key("case", "axis_factor_difference", T::boolean)
          .by_default("false")
          .doc("RZ only (ignored in planar runs): the hoop terms' axis factor g in the difference form (A3b), sum_j "
               "V_j (R_j - R_i) dW/dr, "
               "instead of the plain sum (A3): the same inside, ~0.5 instead of 0 at a free surface (solids: "
               "the Taylor bar's foot); physics/axisymmetric.hpp"),

      choice("numerics", "scheme", schemes())
          .doc("the SPH equations (physics/gradh.hpp); gradh is the preset for strong gas shocks (README, "
               "\"Which scheme\"), with its parameters in [gradh]"),
      choice("numerics", "kernel", kernels()).doc("the smoothing kernel W (physics/kernel.hpp)"),
      choice("numerics", "smoothing_length_rule", smoothing_length_rules())
          .doc("how h evolves (physics/smoothing_length.hpp)"),
      key("numerics", "max_smoothing_length_factor", T::number)
          .by_default("0")
          .range(zero_or_at_least(1))
          .when("smoothing_length_rule", "density")
          .doc("h_i grows at most to this factor times its initial value (0: no limit); bounds the "
               "neighbour-list cutoff 2 h_max"),
      choice("numerics", "density", density_modes()).doc("how rho is found (physics/density.hpp)"),
      choice("numerics", "velocity_gradient", velocity_gradients())
          .doc("the velocity gradient of a material with strength (physics/strength_rates.hpp): the SPH sum, "
               "or normalised to be exact for a linear field (free surfaces)"),
      choice("numerics", "kernel_symmetrisation", symmetrisations())
          .derived("mean_kernel with smoothing_length_rule = steinmetz_muller, else mean_h",
                   [](const Entry& e, const Deck&) -> Derived {
                     const bool sm = e.text("smoothing_length_rule") ==
                                     physics::SteinmetzMullerSmoothingLength::choice.name;
                     return {DeckValue(std::string(sm ? physics::MeanKernel::choice.name
                                                      : physics::MeanSmoothingLength::choice.name)),
                             ""};
                   })
          .doc("the pair kernel for unequal h (physics/pair_terms.hpp)"),
      key("numerics", "target_neighbours", T::number)
          .by_default("0")
          .range(at_least(0))
          .when("smoothing_length_rule", "steinmetz_muller")
          .doc("target neighbour count N_s (0: the median count of the initial state)"),
      key("numerics", "background_pressure", T::number, Q::pressure)
          .by_default("0")
          .doc("uniform pressure subtracted from P in the pair terms of eqs. (4)-(5) (no force or net work in "
               "a closed domain; keeps lattices stable where P >> rho c^2)"),
      choice("numerics", "formulation", pressure_forms())
          .doc("the pressure terms of eqs. (4)-(5) (physics/pair_terms.hpp); interface gives hydrostatic rest "
               "across density jumps, but its energy term is not the p dV of eq. 3 across a jump: prefer "
               "volume for shocked solids"),
      key("numerics", "courant", T::number)
          .by_default("0.3")
          .range(within(0, 1, true, false))
          .doc("C in the time step dt = C h/(c + v_max)"),
      key("numerics", "end_time", T::number, Q::time)
          .required()
          .range(above(0))
          .doc("simulated time at which the run ends"),
      key("numerics", "max_steps", T::integer)
          .by_default("1000000000")
          .range(at_least(1))
          .doc("stop after this many cycles"),
      key("numerics", "neighbour_skin", T::number)
          .by_default("0.2")
          .range(within(0, 2, false, false))
          .doc("Verlet-list skin, as a fraction of the interaction radius 2 h_max"),

      key("viscosity", "alpha", T::number)
          .by_default("1.0")
          .range(at_least(0))
          .doc("alpha of the Monaghan viscosity, eq. (6)"),
      key("viscosity", "beta", T::number)
          .by_default("0.5")
          .range(at_least(0))
          .doc("beta of the Monaghan viscosity, eq. (6)"),
      key("viscosity", "epsilon", T::number)
          .by_default("0.01")
          .range(above(0, "(it keeps mu_ij finite for close pairs)"))
          .doc("epsilon of eq. (7)"),

      key("gradh", "alpha", T::number)
          .by_default("1.0")
          .range(at_least(0))
          .doc("alpha of the signal-velocity viscosity (G6); its ceiling alpha_max with the switch"),
      key("gradh", "switch", T::boolean)
          .by_default("true")
          .doc("Morris & Monaghan (1997) viscosity switch (G8): alpha_i between alpha_min and alpha, raised by "
               "compression"),
      key("gradh", "alpha_min", T::number)
          .by_default("0.1")
          .range(at_least(0))
          .doc("floor of alpha_i with the switch (G8)"),
      key("gradh", "decay", T::number)
          .by_default("0.1")
          .range(above(0))
          .doc("l of the switch's decay time tau = h/(l c) (G8)"),
      key("gradh", "balsara", T::boolean)
          .by_default("false")
          .doc("Balsara (1995) limiter of alpha in shear flows (G9)"),
      key("gradh", "beta", T::number)
          .by_default("3.0")
          .range(at_least(0))
          .doc("beta of v_sig = c_i + c_j - beta w_ij (G6)"),
      key("gradh", "conductivity", T::number)
          .by_default("1.0")
          .range(at_least(0))
          .doc("alpha_u of the artificial conductivity (G7), Price (2008); 0 = off"),
      key("gradh", "eta", T::number)
          .by_default("1.2")
          .range(zero_or_at_least(0.5))
          .doc("h_i = eta (m_i/rho_i)^(1/d) (G1), in particle spacings (Price 2012: 1.2 for the cubic spline); 0: "
               "h_i rho_i^(1/d) kept at its set-up value (the blocks' smoothing_length)"),
      key("gradh", "tolerance", T::number)
          .by_default("1e-8")
          .range(within(0, 0.01, false, true))
          .doc("the rho-h solve (G1) stops when every |dh|/h is below this"),

      choice("artificial_stress", "form", artificial_stress_forms())
          .doc("isotropic: Monaghan's R_i from P < 0 in the pressure terms; tensor: Gray, Monaghan & Swift's R_i "
               "from the tensile principal stresses of -P I + S, in the strength pass (physics/strength_rates.hpp)"),
      key("artificial_stress", "epsilon", T::number)
          .by_default("0")
          .range(at_least(0))
          .doc("Monaghan (2000) artificial stress against the tensile instability: R_i = epsilon |P_i|/rho_i^2 "
               "for P_i < 0 (0 = off, the paper's method; 0.2 for fluids, 0.3 for solids)"),
      key("artificial_stress", "exponent", T::integer)
          .by_default("4")
          .range(within(1, 8, false, false))
          .doc("n of the pair repulsion (R_i + R_j) f^n, f = W(r)/W(dp)"),
      key("artificial_stress", "spacing_over_h", T::number)
          .by_default("0.5")
          .range(within(0, 2, true, true))
          .doc("dp/h, the mean particle spacing in smoothing lengths used in f = W(r)/W(dp)"),

      key("output", "enabled", T::boolean).by_default("true").doc("write .vtu snapshots and the .pvd series"),
      key("output", "directory", T::string)
          .derived(
              "out/<deck file name>",
              [](const Entry&, const Deck& d) -> Derived {
                return {DeckValue((std::filesystem::path("out") / d.file.stem()).string()), ""};
              },
              true)
          .doc("output folder"),
      key("output", "interval", T::number, Q::time)
          .derived("end_time / 20",
                   [](const Entry&, const Deck& d) -> Derived {
                     return {DeckValue(d.end_time / 20.0), ""};
                   })
          .range(above(0))
          .doc("simulated time between snapshots"),
      key("output", "times", T::list, Q::time)
          .by_default("[]")
          .range(above(0))
          .doc("extra snapshot times (e.g. the paper's figure times)"),
      key("output", "max_snapshots", T::integer)
          .by_default("100000")
          .range(at_least(1))
          .doc("the most snapshots a run may write: an interval that would write more (end_time / interval) is refused "
               "(each snapshot also ends a step there, so a tiny interval would crawl)"),
      key("output", "history_every", T::integer)
          .by_default("10")
          .range(at_least(0))
          .doc("cycles between the rows of DIR/history.csv (conservation, extremes, impact observables; "
               "src/history.hpp); 0: no history file"),
      choice("output", "history_observables", history_observables())
          .doc("the observables history.csv adds to the totals (src/history.hpp)"),
      key("output", "history_observables_every", T::integer)
          .by_default("100")
          .range(at_least(1))
          .doc("cycles between measurements of the impact observables: the first row at or after each multiple "
               "measures them, the rows between repeat the last measurement (a measurement costs tens of rows)"),

      key("body_force", "gravity", T::vector, Q::acceleration)
          .by_default("0")
          .doc("constant body force per unit mass, one value per dimension"),

      choice("perturbation", "kind", perturbations())
          .optional("no perturbation")
          .doc("initial velocity perturbation added to the blocks' velocities"),
      key("perturbation", "u0", T::number, Q::velocity).required().when("kind", "rayleigh_taylor").doc("U0"),
      key("perturbation", "v0", T::number, Q::velocity)
          .required()
          .when("kind", "rayleigh_taylor")
          .doc("V0 (U0 = V0 makes the field divergence-free)"),
      key("perturbation", "wavelength", T::number, Q::length)
          .required()
          .range(above(0))
          .when("kind", "rayleigh_taylor")
          .doc("lambda, k = 2 pi / lambda"),
      key("perturbation", "interface", T::number, Q::length)
          .by_default("0")
          .when("kind", "rayleigh_taylor")
          .doc("height y0 of the contact"),

      choice("boundary", "type", boundary_types()).required().doc("the kind of boundary (physics/boundaries.hpp)"),
      key("boundary", "point", T::vector, Q::length)
          .required()
          .when("type", {"wall", "symmetry"})
          .doc("a point of the wall or the symmetry plane"),
      key("boundary", "normal", T::vector)
          .required()
          .when("type", {"wall", "symmetry"})
          .doc("normal pointing into the fluid (normalised on input); symmetry planes mutually orthogonal"),
      key("boundary", "centre", T::vector, Q::length)
          .required()
          .when("type", "circle_wall")
          .doc("centre of the circle"),
      key("boundary", "radius", T::number, Q::length)
          .required()
          .range(above(0))
          .when("type", "circle_wall")
          .doc("radius of the circle"),
      key("boundary", "axis", T::integer)
          .required()
          .range(an_axis())
          .when("type", "periodic")
          .doc("axis (0 = x, 1 = y, 2 = z)"),
      key("boundary", "lower", T::number, Q::length).required().when("type", "periodic").doc("lower end of the period"),
      key("boundary", "upper", T::number, Q::length).required().when("type", "periodic").doc("upper end of the period"),

      key("material", "name", T::string).required().doc("name the blocks refer to"),
      choice("material", "eos", equations_of_state()).required().doc("equation of state (physics/eos.hpp)"),
      key("material", "minimum_pressure", T::number, Q::pressure)
          .optional("no spall cut-off, the paper's hydro-only method")
          .range(below(0, "(a tension)"))
          .doc("spall cut-off P_min < 0 (minus the spall strength): a particle whose pressure falls below it "
               "fails and carries no tension from then on (physics/spall.hpp)"),
      choice("material", "spall_model", spall_models())
          .doc("when a particle below minimum_pressure fails (physics/spall.hpp)"),
      key("material", "spall_delay", T::number)
          .by_default("2")
          .range(at_least(0))
          .when("spall_model", "sustained")
          .doc("kernel sound-crossing times h/c the pressure must stay below minimum_pressure before the "
               "particle fails (sum of dt c / h; 0 fails at once)"),
      choice("material", "strength", strength_models())
          .doc("deviatoric stress of a solid (physics/strength.hpp); none: a fluid, the paper's hydrodynamics"),
      choice("material", "strength_library", strength_materials())
          .optional("shear_modulus and yield_stress (and the Johnson-Cook constants) given")
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("named strength data giving shear_modulus, yield_stress and the Johnson-Cook constants, each "
               "from its source (physics/strength.cpp)"),
      key("material", "shear_modulus", T::number, Q::pressure)
          .derived("from strength_library", from_strength_library(&physics::Strength::shear_modulus, true))
          .range(above(0))
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("shear modulus G of Hooke's law (S2)"),
      key("material", "yield_stress", T::number, Q::pressure)
          .derived("from strength_library", from_strength_library(&physics::Strength::yield_stress, true))
          .range(at_least(0))
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("von Mises: the yield stress Y0 (S6); Johnson-Cook: A of (S7)"),
      key("material", "hardening_modulus", T::number, Q::pressure)
          .derived("from strength_library", from_strength_library(&physics::Strength::hardening_modulus, true))
          .range(at_least(0))
          .when("strength", "johnson_cook")
          .doc("B of (S7)"),
      key("material", "hardening_exponent", T::number)
          .derived("from strength_library", from_strength_library(&physics::Strength::hardening_exponent, true))
          .range(above(0))
          .when("strength", "johnson_cook")
          .doc("n of (S7)"),
      key("material", "strain_rate_coefficient", T::number)
          .derived("from strength_library", from_strength_library(&physics::Strength::strain_rate_coefficient, true))
          .range(at_least(0))
          .when("strength", "johnson_cook")
          .doc("C of (S7)"),
      key("material", "thermal_softening_exponent", T::number)
          .derived("from strength_library", from_strength_library(&physics::Strength::thermal_softening_exponent, true))
          .range(above(0))
          .when("strength", "johnson_cook")
          .doc("m of (S7)"),
      key("material", "reference_strain_rate", T::number, Q::rate)
          .by_default("1")
          .range(above(0))
          .when("strength", "johnson_cook")
          .doc("eps_dot_0 of (S7)"),
      choice("material", "strain_rate_measure", strain_rate_measures())
          .when("strength", "johnson_cook")
          .doc("the strain rate of (S7): the plastic strain rate of the last step, or the velocity gradient's "
               "total equivalent rate"),
      key("material", "room_temperature", T::number, Q::temperature)
          .by_default("294")
          .range(above(0))
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("T_room of (S7)-(S8), the temperature at e = 0 (Johnson & Cook's 294 K)"),
      key("material", "melting_temperature", T::number, Q::temperature)
          .derived("from strength_library", from_strength_library(&physics::Strength::melting_temperature, false))
          .range(above(0))
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("T_melt: Y = 0 at and above it, and the T* of (S7); absent without a library: no melting"),
      key("material", "specific_heat", T::number, Q::specific_heat)
          .derived("from strength_library", from_strength_library(&physics::Strength::specific_heat, false))
          .range(above(0))
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("c_v of the temperature (S8); absent without a library: no heating (T = room_temperature)"),
      choice("material", "damage", damage_models())
          .when("strength", {"von_mises", "johnson_cook"})
          .doc("fracture model of a solid (physics/damage.hpp): D accumulates from the plastic strain, D = 1 "
               "fails the particle (no shear, no tension); beside it, minimum_pressure stays the tensile "
               "(spall) criterion"),
      key("material", "fracture_d1", T::number)
          .derived("from strength_library", from_fracture_library(&physics::Damage::d1))
          .when("damage", "johnson_cook")
          .doc("D1 of (D1): the fracture strain's constant term"),
      key("material", "fracture_d2", T::number)
          .derived("from strength_library", from_fracture_library(&physics::Damage::d2))
          .when("damage", "johnson_cook")
          .doc("D2 of (D1): the triaxiality term's factor"),
      key("material", "fracture_d3", T::number)
          .derived("from strength_library", from_fracture_library(&physics::Damage::d3))
          .when("damage", "johnson_cook")
          .doc("D3 of (D1): the triaxiality exponent (sigma* = -P / sigma_eq)"),
      key("material", "fracture_d4", T::number)
          .derived("from strength_library", from_fracture_library(&physics::Damage::d4))
          .when("damage", "johnson_cook")
          .doc("D4 of (D1): the strain-rate factor"),
      key("material", "fracture_d5", T::number)
          .derived("from strength_library", from_fracture_library(&physics::Damage::d5))
          .when("damage", "johnson_cook")
          .doc("D5 of (D1): the temperature factor"),
      key("material", "energy_floor", T::number, Q::specific_energy)
          .optional(
              "none: below 0 stops the run (exit 3) with the last good state written, for an ideal gas (e from 0)")
          .range(at_least(0))
          .doc("floor of the specific internal energy: a value below it after a step is raised to it (adds "
               "energy; summary.json counts the values raised)"),
      key("material", "density_floor", T::number, Q::density)
          .optional("none: a density <= 0 stops the run (exit 3) with the last good state written")
          .range(above(0))
          .doc("floor of the density: a value below it after a step is raised to it (adds mass density; "
               "summary.json counts the values raised)"),
      key("material", "gamma", T::number)
          .by_default("1.4")
          .range(above(1, "(gamma = 1 gives zero pressure)"))
          .when("eos", "ideal_gas")
          .doc("adiabatic index in P = (gamma - 1) rho e"),
      key("material", "sound_speed", T::number, Q::velocity)
          .required()
          .range(above(0))
          .when("eos", "isothermal")
          .doc("c in P = P0 + c^2 (rho - rho0)"),
      key("material", "reference_density", T::number, Q::density)
          .by_default("0")
          .range(at_least(0))
          .when("eos", "isothermal")
          .doc("rho0 in P = P0 + c^2 (rho - rho0); the blocks' default density (0: none)"),
      key("material", "reference_pressure", T::number, Q::pressure)
          .by_default("0")
          .when("eos", "isothermal")
          .doc("P0 in P = P0 + c^2 (rho - rho0)"),
      choice("material", "library", table1_materials())
          .optional("k1, k2, k3, gruneisen and reference_density given")
          .when("eos", mg)
          .doc("the paper's Table 1 metal giving k1, k2, k3, gruneisen and reference_density"),
      key("material", "k1", T::number, Q::pressure)
          .derived("from library", from_library(&physics::MieGruneisen::k1))
          .range(above(0))
          .when("eos", mg)
          .doc("k1 of eq. (9)"),
      key("material", "k2", T::number, Q::pressure)
          .derived("from library", from_library(&physics::MieGruneisen::k2))
          .when("eos", mg)
          .doc("k2 of eq. (9)"),
      key("material", "k3", T::number, Q::pressure)
          .derived("from library", from_library(&physics::MieGruneisen::k3))
          .when("eos", mg)
          .doc("k3 of eq. (9)"),
      key("material", "gruneisen", T::number)
          .derived("from library", from_library(&physics::MieGruneisen::gamma0))
          .range(at_least(0))
          .when("eos", mg)
          .doc("Gamma of eq. (9)"),
      key("material", "reference_density", T::number, Q::density)
          .derived("from library", from_library(&physics::MieGruneisen::rho0))
          .range(above(0))
          .when("eos", mg)
          .doc("rho0 of eq. (9); the blocks' default density"),
      choice("material", "form", mie_gruneisen_forms()).when("eos", mg).doc("the reading of eq. (9)"),

      [] {
        KeySpec k = key("block", "material", T::choice).required().doc("name of the block's material");
        k.names = [](const Deck& d) {
          std::vector<std::string> out;
          for (const MaterialSpec& m : d.materials) out.push_back(m.name);
          return out;
        };
        k.names_text = "a [[material]] name";
        return k;
      }(),
      choice("block", "shape", block_shapes()).doc("how the block's particles are laid (src/setup.hpp)"),
      key("block", "lower", T::vector, Q::length)
          .required()
          .when("shape", {"lattice", "box"})
          .doc("lower corner of the lattice or the box"),
      key("block", "count", T::integers)
          .required()
          .range(at_least(1))
          .when("shape", "lattice")
          .doc("particles along each axis"),
      key("block", "spacing", T::number, Q::length)
          .optional("lattice: give size instead; box, cylinder and sphere need it")
          .range(above(0))
          .when("shape", {"lattice", "box", "cylinder", "sphere"})
          .doc("lattice spacing (lattice: this or size; mass = density * spacing^dimension); box, cylinder, "
               "sphere: the nearest-neighbour distance of block.lattice"),
      key("block", "size", T::vector, Q::length)
          .optional("give spacing instead")
          .range(above(0))
          .when("shape", "lattice")
          .doc("extent along each axis instead of spacing: count[a] cells across size[a], spacing "
               "size[a]/count[a] per axis (mean spacing = geometric mean)"),
      key("block", "size", T::vector, Q::length)
          .required()
          .range(above(0))
          .when("shape", "box")
          .doc("extent of the box along each axis from lower"),
      choice("block", "lattice", block_lattices())
          .when("shape", {"box", "cylinder", "sphere"})
          .doc("the sites filling the shape (src/block_shapes.hpp); mass = density * site volume (cubic "
               "spacing^dimension, hcp spacing^3/sqrt(2), 2D spacing^2 sqrt(3)/2)"),
      key("block", "base", T::vector, Q::length)
          .required()
          .when("shape", "cylinder")
          .doc("centre of the cylinder's end face the axis points away from"),
      key("block", "axis", T::vector)
          .required()
          .when("shape", "cylinder")
          .doc("direction from the base into the cylinder (any length but 0; made a unit vector)"),
      key("block", "length", T::number, Q::length)
          .required()
          .range(above(0))
          .when("shape", "cylinder")
          .doc("length of the cylinder along its axis"),
      key("block", "radius", T::number, Q::length)
          .required()
          .range(above(0))
          .when("shape", {"cylinder", "sphere"})
          .doc("radius of the cylinder or the sphere (2D: the disk)"),
      key("block", "clip_lower", T::vector, Q::length)
          .optional("no lower limit")
          .when("shape", {"box", "cylinder", "sphere"})
          .doc("sites below this along any axis are not laid (cut a half, quarter or octant at symmetry planes; "
               "a large negative number leaves an axis uncut)"),
      key("block", "clip_upper", T::vector, Q::length)
          .optional("no upper limit")
          .when("shape", {"box", "cylinder", "sphere"})
          .doc("sites above this along any axis are not laid (a large number leaves an axis uncut)"),
      key("block", "rotation", T::number, Q::angle)
          .by_default("0")
          .when("shape", "lattice")
          .doc("rotation of the lattice about `lower` (2D only), e.g. \"72 deg\""),
      key("block", "file", T::string)
          .required()
          .path_from_deck()
          .when("shape", "file")
          .doc("the particles' file, relative to the deck's folder: a CSV table (header x, y, z, vx, vy, vz, "
               "density|rho, specific_internal_energy|e, smoothing_length|h, mass|m, volume) or a .vtu snapshot "
               "of a run (points; arrays velocity, density, specific_internal_energy, smoothing_length, mass); "
               "the block's keys give the fields it lacks"),
      choice("block", "format", block_file_formats())
          .derived("from the file's extension (.csv or .vtu)",
                   [](const Entry& e, const Deck&) -> Derived {
                     std::string ext = std::filesystem::path(e.text("file")).extension().string();
                     for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                     if (ext == ".csv" || ext == ".vtu") return {DeckValue(ext.substr(1)), ""};
                     return {std::nullopt, "the file's extension is neither .csv nor .vtu"};
                   })
          .when("shape", "file")
          .doc("the file's format"),
      key("block", "centre", T::vector, Q::length)
          .required()
          .when("shape", {"rings", "sphere"})
          .doc("centre of the rings or the sphere"),
      key("block", "inner_radius", T::number, Q::length)
          .by_default("0")
          .range(at_least(0))
          .when("shape", "rings")
          .doc("inner radius of the first ring's cell"),
      key("block", "outer_radius", T::number, Q::length)
          .required()
          .when("shape", "rings")
          .doc("outer radius of the last ring's cell"),
      key("block", "ring_spacing", T::number, Q::length)
          .required()
          .range(above(0))
          .when("shape", "rings")
          .doc("radial distance between rings"),
      key("block", "arc_spacing", T::number, Q::length)
          .required()
          .range(above(0))
          .when("shape", "rings")
          .doc("distance between particles along a ring"),
      key("block", "smoothing_length", T::number, Q::length)
          .derived("2 * mean spacing (spacing; with size the geometric mean of size/count; rings: "
                   "sqrt(ring_spacing arc_spacing); a file block: its file's h column)",
                   [](const Entry& e, const Deck&) -> Derived {
                     if (e.text("shape") == "file") return {std::nullopt, ""};  // the file's column
                     return {DeckValue(2.0 * block_mean_spacing(e)), ""};
                   })
          .range(above(0))
          .position_expression()
          .doc("initial smoothing length h"),
      key("block", "density", T::number, Q::density)
          .derived("the material's reference density (a file block: its file's density column first)",
                   [](const Entry& e, const Deck& d) -> Derived {
                     const std::string& name = e.text("material");
                     for (const MaterialSpec& m : d.materials)
                       if (m.name == name && m.reference_density > 0.0) return {DeckValue(m.reference_density), ""};
                     if (e.text("shape") == "file") return {std::nullopt, ""};  // the file's column
                     return {std::nullopt, "material '" + name + "' has no reference density"};
                   })
          .range(above(0))
          .position_expression()
          .doc("initial density"),
      key("block", "specific_internal_energy", T::number, Q::specific_energy)
          .by_default("0")
          .range(at_least(0, "(a negative energy gives a negative gas pressure)"))
          .position_expression()
          .doc("initial specific internal energy e"),
      key("block", "velocity", T::vector, Q::velocity)
          .by_default("0")
          .position_expression()
          .doc("initial velocity, one value per dimension"),
      key("block", "fixed", T::boolean)
          .by_default("false")
          .doc("hold the block's particles still (a clamp): v = 0 and no acceleration, while their density, "
               "energy and stress evolve (physics/fixed_particles.hpp); block.velocity is not used (v = 0)"),
      key("block", "hydrostatic", T::boolean)
          .by_default("false")
          .when("shape", "lattice")
          .doc("stratify the density for rest under [body_force] gravity (isothermal EOS: rho = density "
               "exp(g.(x - reference_point)/c^2))"),
      key("block", "reference_point", T::vector, Q::length)
          .by_default("0")
          .when("shape", "lattice")
          .doc("hydrostatic: where the density is `density`"),
  };
}

/// Bytes a particle takes in a run, with margin: the table (about 25 doubles in
/// 2D), the pair rates' per-particle factors and accumulators, and its share of
/// the neighbour list and the images.
constexpr double kBytesPerParticle = 1024.0;

/// How many particles this machine's physical memory holds at kBytesPerParticle.
double particle_ceiling() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const double memory = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 64e9;
  return memory / kBytesPerParticle;
}

/// What a block of `particles` would need, if more than this machine's memory holds.
std::optional<std::string> beyond_memory(double particles) {
  const double ceiling = particle_ceiling();
  if (particles <= ceiling) return std::nullopt;
  return show_number(particles) + " particles, about " + show_number(particles * kBytesPerParticle / 1e9) + " GB at ~" +
         show_number(kBytesPerParticle) + " bytes a particle, against " + show_number(ceiling) +
         " that fit in this machine's memory";
}

/// A rule: the direction `key` is not the zero vector (got its length).
std::function<std::optional<std::string>(const Entry&, const Deck&)> non_zero(const char* key) {
  return [key](const Entry& e, const Deck&) -> std::optional<std::string> {
    double len = 0.0;
    for (double c : e.numbers(key)) len += c * c;
    if (len > 0.0) return std::nullopt;
    return show_number(std::sqrt(len));
  };
}

std::vector<TableRule> declare_rules() {
  using Got = std::optional<std::string>;
  // A key the deck (or --set) gives, not a default.
  const auto given = [](const Entry& e, const char* key) {
    const EntryItem* item = e.find(key);
    return item && item->origin != "default" && item->origin.rfind("derived", 0) != 0;
  };
  // The grad-h scheme and the summation_density preset set rho and h themselves (grad-h also has its
  // own dissipation): a deck that also chooses them for the paper's equations cannot mean what it says.
  const auto left_to_scheme_key = [given](const char* key) {
    return [given, key](const Entry& e, const Deck&) -> Got {
      if (!given(e, key)) return std::nullopt;
      return "'" + e.text(key) + "'";
    };
  };
  const auto scheme_is_gradh = [](const Deck& d) { return d.scheme == physics::GradHScheme::choice.name; };
  const auto axisymmetric = [](const Deck& d) { return d.geometry == physics::AxisymmetricGeometry::choice.name; };
  // "constant" is what the shipped decks state for the paper's scheme: switching such a deck by one line keeps it.
  const auto rule_left_to_scheme = [given](const Entry& e, const Deck&) -> Got {
    if (!given(e, "smoothing_length_rule") || e.text("smoothing_length_rule") == "constant") return std::nullopt;
    return "'" + e.text("smoothing_length_rule") + "'";
  };
  return {
      {"numerics", "scheme", "gradh", "density", "left to the scheme (rho from the grad-h solve (G1))",
       left_to_scheme_key("density")},
      {"numerics", "scheme", "summation_density", "density", "left to the scheme (it sets summation)",
       left_to_scheme_key("density")},
      {"numerics", "scheme", "gradh", "formulation", "left to the scheme (its pressure terms are (G3)-(G4))",
       left_to_scheme_key("formulation")},
      {"numerics", "scheme", "gradh", "kernel_symmetrisation", "left to the scheme (each side's own h, (G3))",
       left_to_scheme_key("kernel_symmetrisation")},
      {"numerics", "scheme", "gradh", "smoothing_length_rule",
       "\"constant\" or left out (h from the grad-h solve (G1))", rule_left_to_scheme},
      {"numerics", "scheme", "summation_density", "smoothing_length_rule",
       "\"constant\" or left out (the scheme sets the density rule)", rule_left_to_scheme},
      {"viscosity", nullptr, nullptr, "alpha",
       "left out or at its default with numerics.scheme = \"gradh\" (its viscosity is [gradh])",
       [given, scheme_is_gradh](const Entry& e, const Deck& d) -> Got {
         if (!scheme_is_gradh(d)) return std::nullopt;
         for (const EntryItem& item : e.items)  // a paper-scheme deck switched by one line keeps its defaults
           if (given(e, item.spec->key) && std::get<double>(item.value) != std::stod(item.spec->fallback.text))
             return std::string("viscosity.") + item.spec->key + " = " + show_number(std::get<double>(item.value));
         return std::nullopt;
       }},
      {"gradh", nullptr, nullptr, "alpha", "given only with numerics.scheme = \"gradh\"",
       [given, scheme_is_gradh](const Entry& e, const Deck& d) -> Got {
         if (scheme_is_gradh(d)) return std::nullopt;
         for (const EntryItem& item : e.items)
           if (given(e, item.spec->key)) return std::string("gradh.") + item.spec->key + " given";
         return std::nullopt;
       }},
      {"artificial_stress", nullptr, nullptr, "epsilon", "0 with numerics.scheme = \"gradh\" (not in its equations)",
       [scheme_is_gradh](const Entry& e, const Deck& d) -> Got {
         if (!scheme_is_gradh(d) || e.number("epsilon") == 0.0) return std::nullopt;
         return show_number(e.number("epsilon"));
       }},
      {"material", nullptr, nullptr, "strength",
       "\"none\" with numerics.formulation = \"interface\" (its pair pressure has no deviatoric counterpart; "
       "use \"paper\" or \"volume\")",
       [](const Entry& e, const Deck& d) -> Got {
         if (e.text("strength") == physics::NoStrength::choice.name || d.formulation != "interface")
           return std::nullopt;
         return "'" + e.text("strength") + "'";
       }},
      {"material", nullptr, nullptr, "strength",
       "\"none\" with numerics.scheme = \"gradh\" (its rates have no deviatoric stress yet)",
       [scheme_is_gradh](const Entry& e, const Deck& d) -> Got {
         if (e.text("strength") == physics::NoStrength::choice.name || !scheme_is_gradh(d)) return std::nullopt;
         return "'" + e.text("strength") + "'";
       }},
      {"artificial_stress", nullptr, nullptr, "form",
       "\"isotropic\" with case.geometry = \"axisymmetric\" (the tensor form (T1)-(T5) has no RZ form: no hoop "
       "component; physics/axisymmetric.hpp)",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || e.text("form") != physics::TensorArtificialStress::choice.name) return std::nullopt;
         return std::string("\"tensor\"");
       }},
      {"boundary", "type", "wall", "normal", "a non-zero vector", non_zero("normal")},
      {"boundary", "type", "symmetry", "normal", "a non-zero vector", non_zero("normal")},
      {"boundary", "type", "symmetry", "normal", "orthogonal to every other symmetry plane's (their images compose)",
       [](const Entry& e, const Deck& d) -> Got {
         std::vector<double> n = e.numbers("normal");
         double len = 0.0;
         for (double c : n) len += c * c;
         for (std::size_t k = 0; k < d.boundaries.size(); ++k) {  // the entries before this one (unit normals)
           const BoundarySpec& b = d.boundaries[k];
           if (b.type != "symmetry") continue;
           double dot = 0.0;
           for (std::size_t a = 0; a < n.size() && a < b.normal.size(); ++a) dot += n[a] * b.normal[a];
           const double cosine = dot / std::sqrt(len);
           if (std::abs(cosine) > 1e-9)
             return "boundary." + std::to_string(k) + "'s normal at " +
                    show_number(std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / 3.14159265358979323846) +
                    " deg to it";
         }
         return std::nullopt;
       }},
      {"output", nullptr, nullptr, "interval", "at least end_time / output.max_snapshots",
       [](const Entry& e, const Deck& d) -> Got {
         if (!e.has("interval")) return std::nullopt;  // the default, end_time / 20
         const double snapshots = d.end_time / e.number("interval");
         if (snapshots <= static_cast<double>(e.integer("max_snapshots"))) return std::nullopt;
         return show_number(e.number("interval")) + " s, which would write " + show_number(snapshots) +
                " snapshots; raise output.max_snapshots to mean it";
       }},
      {"block", "shape", "lattice", "count", "a lattice this machine's memory can hold",
       [](const Entry& e, const Deck&) -> Got {
         double particles = 1.0;  // in double: a product of longs can overflow
         for (long c : e.integers("count")) particles *= static_cast<double>(c);
         return beyond_memory(particles);
       }},
      {"block", "shape", "rings", "arc_spacing",
       "wide enough for this machine's memory to hold the rings (with ring_spacing and the radii)",
       [](const Entry& e, const Deck&) -> Got {
         // at most one particle per arc_spacing of each ring, and at least one a ring (in double:
         // the counts of setup.hpp would overflow a long first)
         const double inner = e.number("inner_radius"), outer = e.number("outer_radius");
         const double rings = (outer - inner) / e.number("ring_spacing");
         const double pi = 3.14159265358979323846;
         return beyond_memory(rings + pi * (outer * outer - inner * inner) /
                                          (e.number("ring_spacing") * e.number("arc_spacing")));
       }},
      {"numerics", nullptr, nullptr, "scheme",
       "buruchenko2002 or summation_density with case.geometry = \"axisymmetric\" (physics/axisymmetric.hpp)",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || e.text("scheme") != "gradh") return std::nullopt;
         return std::string("\"gradh\"");
       }},
      {"numerics", nullptr, nullptr, "background_pressure",
       "0 with case.geometry = \"axisymmetric\" (the RZ pair loop runs on 2 pi r P)",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || e.number("background_pressure") == 0.0) return std::nullopt;
         return show_number(e.number("background_pressure"));
       }},
      {"body_force", nullptr, nullptr, "gravity",
       "along the axis (gravity[0] = 0) with case.geometry = \"axisymmetric\"",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || !e.has("gravity") || e.numbers("gravity").at(0) == 0.0) return std::nullopt;
         return "gravity[0] = " + show_number(e.numbers("gravity").at(0));
       }},
      {"boundary", "type", "periodic", "axis", "1 (z) with case.geometry = \"axisymmetric\"",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || e.integer("axis") != 0) return std::nullopt;
         return std::string("0 (r)");
       }},
      {"boundary", "type", "symmetry", "normal",
       "along z with case.geometry = \"axisymmetric\" (normal[0] = 0: orthogonal to the axis's own symmetry "
       "plane r = 0)",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d) || e.numbers("normal").at(0) == 0.0) return std::nullopt;
         return "normal[0] = " + show_number(e.numbers("normal").at(0));
       }},
      {"boundary", "type", "wall", "point",
       "off the axis with case.geometry = \"axisymmetric\" (the axis r = 0 is a mirror already)",
       [axisymmetric](const Entry& e, const Deck& d) -> Got {
         if (!axisymmetric(d)) return std::nullopt;
         const auto point = e.numbers("point"), normal = e.numbers("normal");
         if (point.at(0) != 0.0 || normal.at(1) != 0.0) return std::nullopt;
         return std::string("a wall along the axis r = 0");
       }},
      {"boundary", "type", "periodic", "upper", "> lower",
       [](const Entry& e, const Deck&) -> Got {
         if (e.number("upper") > e.number("lower")) return std::nullopt;
         return show_number(e.number("upper"));
       }},
      {"material", nullptr, nullptr, "name", "unique",
       [](const Entry& e, const Deck& d) -> Got {
         for (const MaterialSpec& m : d.materials)
           if (m.name == e.text("name")) return "'" + m.name + "' twice";
         return std::nullopt;
       }},
      {"block", "shape", "lattice", "size", "one of spacing or size",
       [](const Entry& e, const Deck&) -> Got {
         if (e.has("size") && e.has("spacing")) return std::string("both");
         return std::nullopt;
       }},
      {"block", "shape", "lattice", "spacing", "one of spacing or size",
       [](const Entry& e, const Deck&) -> Got {
         if (!e.has("size") && !e.has("spacing")) return std::string("neither");
         return std::nullopt;
       }},
      {"block", "shape", "lattice", "rotation", "0 outside 2D",
       [](const Entry& e, const Deck&) -> Got {
         if (e.number("rotation") == 0.0 || e.dimension == 2) return std::nullopt;
         return show_number(e.number("rotation"));
       }},
      {"block", nullptr, nullptr, "material",
       "of a deck with a material with strength when artificial_stress.form = \"tensor\" (the tensor form is "
       "summed in the strength pass)",
       [](const Entry&, const Deck& d) -> Got {
         if (d.pressure_terms.artificial_stress.form != physics::ArtificialStress::Form::tensor) return std::nullopt;
         for (const MaterialSpec& m : d.materials)
           if (m.strength.active()) return std::nullopt;
         return std::string("no material with strength");
       }},
      {"block", "shape", "lattice", "hydrostatic", "used with an isothermal material",
       [](const Entry& e, const Deck& d) -> Got {
         if (!e.flag("hydrostatic")) return std::nullopt;
         for (const MaterialSpec& m : d.materials)
           if (m.name == e.text("material") && std::holds_alternative<physics::IsothermalGas>(m.eos))
             return std::nullopt;
         return "material '" + e.text("material") + "'";
       }},
      {"block", "shape", "lattice", "density",
       "a number with hydrostatic = true (it is the density at reference_point)",
       [](const Entry& e, const Deck&) -> Got {
         const EntryItem* rho = e.find("density");
         if (!e.flag("hydrostatic") || !rho || !std::holds_alternative<std::string>(rho->value)) return std::nullopt;
         return "the expression \"" + std::get<std::string>(rho->value) + "\"";
       }},
      {"block", "shape", "cylinder", "axis", "a non-zero vector", non_zero("axis")},
      {"block", "shape", "rings", "outer_radius", ">= inner_radius + ring_spacing",
       [](const Entry& e, const Deck&) -> Got {
         if (e.number("outer_radius") >= e.number("inner_radius") + e.number("ring_spacing")) return std::nullopt;
         return show_number(e.number("outer_radius"));
       }},
  };
}

/// The volume of a block of shape box, cylinder or sphere (2D: area per unit depth; 1D: length).
double solid_shape_volume(const Entry& e) {
  const double pi = 3.14159265358979323846;
  const std::string& shape = e.text("shape");
  if (shape == "box") {
    double v = 1.0;
    for (double a : e.numbers("size")) v *= a;
    return v;
  }
  const double r = e.number("radius");
  if (shape == "cylinder") return pi * r * r * e.number("length");
  return e.dimension == 3 ? 4.0 / 3.0 * pi * r * r * r : pi * r * r;
}

/// The rules of the solid shapes (box, cylinder, sphere): a spacing, and a count the memory holds.
std::vector<TableRule> solid_shape_rules() {
  std::vector<TableRule> out;
  for (const char* shape : {"box", "cylinder", "sphere"}) {
    out.push_back({"block", "shape", shape, "spacing", "given (the lattice's nearest-neighbour distance)",
                   [](const Entry& e, const Deck&) -> std::optional<std::string> {
                     if (e.has("spacing")) return std::nullopt;
                     return std::string("none");
                   }});
    out.push_back({"block", "shape", shape, "spacing", "a spacing at which this machine's memory holds the shape",
                   [](const Entry& e, const Deck&) -> std::optional<std::string> {
                     if (!e.has("spacing")) return std::nullopt;  // the rule above
                     return beyond_memory(solid_shape_volume(e) /
                                          site_volume(e.text("lattice"), e.number("spacing"), e.dimension));
                   }});
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// Ranges

bool Range::contains(double v, int dimension) const {
  switch (kind) {
    case Kind::any: return true;
    case Kind::above: return v > lo;
    case Kind::at_least: return v >= lo;
    case Kind::below: return v < hi;
    case Kind::within: return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    case Kind::zero_or_at_least: return v == 0.0 || v >= lo;
    case Kind::axis: return v >= 0.0 && v < dimension;
  }
  return false;
}

std::string Range::text() const {
  switch (kind) {
    case Kind::any: return "";
    case Kind::above: return "> " + show_number(lo);
    case Kind::at_least: return ">= " + show_number(lo);
    case Kind::below: return "< " + show_number(hi);
    case Kind::within:
      return std::string("in ") + (lo_open ? "(" : "[") + show_number(lo) + ", " + show_number(hi) +
             (hi_open ? ")" : "]");
    case Kind::zero_or_at_least: return "0 or >= " + show_number(lo);
    case Kind::axis: return "0 .. dimension - 1";
  }
  return "";
}

Range above(double lo, const char* note) { return {Range::Kind::above, lo, 0.0, false, false, note}; }
Range at_least(double lo, const char* note) { return {Range::Kind::at_least, lo, 0.0, false, false, note}; }
Range below(double hi, const char* note) { return {Range::Kind::below, 0.0, hi, false, false, note}; }
Range within(double lo, double hi, bool lo_open, bool hi_open) {
  return {Range::Kind::within, lo, hi, lo_open, hi_open};
}
Range zero_or_at_least(double lo) { return {Range::Kind::zero_or_at_least, lo}; }
Range an_axis() { return {Range::Kind::axis}; }

// ---------------------------------------------------------------------------
// Key declarations

KeySpec key(const char* section, const char* name, KeyType type, Quantity quantity) {
  KeySpec k;
  k.section = section;
  k.key = name;
  k.type = type;
  k.quantity = quantity;
  return k;
}

KeySpec choice(const char* section, const char* name, const ChoiceFamily& family) {
  KeySpec k = key(section, name, KeyType::choice);
  k.family = &family;
  k.fallback.kind = Default::Kind::first_choice;
  return k;
}

KeySpec& KeySpec::by_default(std::string toml_text) {
  fallback = {Default::Kind::value, std::move(toml_text), {}, false};
  return *this;
}
KeySpec& KeySpec::required() {
  fallback = {Default::Kind::required, "", {}, false};
  return *this;
}
KeySpec& KeySpec::optional(std::string absent_means) {
  fallback = {Default::Kind::none, std::move(absent_means), {}, false};
  return *this;
}
KeySpec& KeySpec::derived(std::string rule_text, DeriveRule rule, bool from_file_name) {
  fallback = {Default::Kind::derived, std::move(rule_text), std::move(rule), from_file_name};
  return *this;
}
KeySpec& KeySpec::range(Range r) {
  limits = r;
  return *this;
}
KeySpec& KeySpec::when(const char* selector, const char* value) { return when(selector, {value}); }
KeySpec& KeySpec::when(const char* selector, std::initializer_list<const char*> values) {
  variant_key = selector;
  variant_values.assign(values);
  return *this;
}
bool KeySpec::applies_with(std::string_view value) const {
  if (!variant_key) return true;
  for (const char* v : variant_values)
    if (value == v) return true;
  return false;
}
KeySpec& KeySpec::doc(const char* text) {
  description = text;
  return *this;
}
KeySpec& KeySpec::position_expression() {
  of_position = true;
  return *this;
}
KeySpec& KeySpec::path_from_deck() {
  relative_to_deck = true;
  return *this;
}

std::string KeySpec::default_text() const {
  switch (fallback.kind) {
    case Default::Kind::required: return "required";
    case Default::Kind::value:
      return "= " + fallback.text +
             (type == KeyType::vector && fallback.text.find('[') == std::string::npos ? " (every component)" : "");
    case Default::Kind::first_choice: return "= \"" + std::string(family->entries.front().name) + "\"";
    case Default::Kind::derived: return "= derived: " + fallback.text;
    case Default::Kind::none: return "optional (absent: " + fallback.text + ")";
  }
  return "";
}

std::string KeySpec::allowed_text() const {
  if (family) return "one of " + family->allowed();
  if (names) return names_text;
  std::string r = limits.text();
  if (r.empty()) return r;
  if (type == KeyType::vector || type == KeyType::integers) r += " along every axis";
  if (type == KeyType::list) r += " for every entry";
  return r;
}

std::string KeySpec::variant_text() const {
  if (!variant_key) return "";
  std::string values;
  for (std::size_t k = 0; k < variant_values.size(); ++k)
    values += std::string(k == 0                           ? ""
                          : k + 1 == variant_values.size() ? " or "
                                                           : ", ") +
              "\"" + variant_values[k] + "\"";
  return std::string(variant_key) + " = " + values;
}

// ---------------------------------------------------------------------------
// Entries

const EntryItem* Entry::find(std::string_view key) const {
  for (const EntryItem& it : items)
    if (key == it.spec->key) return &it;
  return nullptr;
}

namespace {
template <class V>
const V& get_as(const Entry& e, std::string_view key) {
  const EntryItem* it = e.find(key);
  if (!it) throw std::logic_error("deck binding: " + e.path + "." + std::string(key) + " has no value");
  const V* v = std::get_if<V>(&it->value);
  if (!v) throw std::logic_error("deck binding: " + e.path + "." + std::string(key) + " read as another type");
  return *v;
}
template <class V, class Out>
void assign_as(const Entry& e, std::string_view key, Out& out) {
  if (e.has(key)) out = static_cast<Out>(get_as<V>(e, key));
}
}  // namespace

double Entry::number(std::string_view key) const { return get_as<double>(*this, key); }
long Entry::integer(std::string_view key) const { return get_as<long>(*this, key); }
bool Entry::flag(std::string_view key) const { return get_as<bool>(*this, key); }
const std::string& Entry::text(std::string_view key) const { return get_as<std::string>(*this, key); }
const std::vector<double>& Entry::numbers(std::string_view key) const {
  return get_as<std::vector<double>>(*this, key);
}
const std::vector<long>& Entry::integers(std::string_view key) const { return get_as<std::vector<long>>(*this, key); }

void Entry::assign(std::string_view key, double& out) const { assign_as<double>(*this, key, out); }
void Entry::assign(std::string_view key, long& out) const { assign_as<long>(*this, key, out); }
void Entry::assign(std::string_view key, int& out) const {
  if (!has(key)) return;
  const long v = integer(key);  // the declared range must keep an int key's values within an int
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::logic_error("deck binding: " + path + "." + std::string(key) + " = " + std::to_string(v) +
                           " does not fit an int: its declaration needs a range");
  out = static_cast<int>(v);
}
void Entry::assign(std::string_view key, bool& out) const { assign_as<bool>(*this, key, out); }
void Entry::assign(std::string_view key, std::string& out) const { assign_as<std::string>(*this, key, out); }
void Entry::assign(std::string_view key, std::filesystem::path& out) const {
  if (has(key)) out = std::filesystem::path(text(key));
}
void Entry::assign(std::string_view key, std::vector<double>& out) const {
  assign_as<std::vector<double>>(*this, key, out);
}
void Entry::assign(std::string_view key, std::vector<long>& out) const {
  assign_as<std::vector<long>>(*this, key, out);
}

double block_mean_spacing(const Entry& b) {
  if (b.has("ring_spacing")) return std::sqrt(b.number("ring_spacing") * b.number("arc_spacing"));
  if (b.has("spacing")) return b.number("spacing");
  const std::vector<double>& size = b.numbers("size");
  const std::vector<long>& count = b.integers("count");
  double volume = 1.0;
  for (std::size_t a = 0; a < size.size(); ++a) volume *= size[a] / static_cast<double>(count[a]);
  return std::pow(volume, 1.0 / static_cast<double>(size.size()));
}

// ---------------------------------------------------------------------------
// Families the deck itself declares

const ChoiceFamily& mie_gruneisen_forms() {
  static const ChoiceFamily f{"material.form",
                              {{"consistent", "Gamma rho = Gamma0 rho0 (PUFF), thermodynamically consistent"},
                               {"literal", "Gamma constant, as eq. (9) is printed"}}};
  return f;
}

const ChoiceFamily& block_file_formats() {
  static const ChoiceFamily f{"block.format",
                              {{"csv", "a CSV table: a header of column names, one particle a row"},
                               {"vtu", "a .vtu snapshot this code wrote (points and named point arrays)"}}};
  return f;
}

const ChoiceFamily& strength_materials() {
  static const ChoiceFamily f{"material.strength_library",
                              {{"copper", "OFHC copper: Steinberg (1996) G and Y0, Johnson & Cook (1983) constants"},
                               {"aluminium",
                                "6061-T6 aluminium: Steinberg (1996) G and Y0, Lesuer et al. (2001) "
                                "Johnson-Cook constants"},
                               {"aluminum", "aluminium (US spelling)"},
                               {"zinc", "zinc: Steinberg (1996) G and Y0 (no Johnson-Cook constants)"}}};
  return f;
}

const ChoiceFamily& strain_rate_measures() {
  static const ChoiceFamily f{
      "material.strain_rate_measure",
      {{"plastic", "the equivalent plastic strain rate of the last step (Johnson & Cook's definition; LS-DYNA VP = 1)"},
       {"total", "sqrt(2/3 eps':eps') of the SPH velocity gradient (LS-DYNA's Johnson-Cook VP = 0)"}}};
  return f;
}

const ChoiceFamily& history_observables() {
  static const ChoiceFamily f{
      "output.history_observables",
      {{"auto",
        "the impact observables when the deck is an impact (a moving block and one at rest: lattices in 2D, planar or "
        "RZ; any shapes in 3D)"},
       {"none", "the totals and extremes only"},
       {"impact",
        "the debris front, its velocity and the hole (src/impact_observables.hpp); refused for a deck "
        "that is not an impact"}}};
  return f;
}

const ChoiceFamily& table1_materials() {
  static const ChoiceFamily f{"material.library",
                              {{"copper", "the paper's Table 1 copper (physics/eos.cpp)"},
                               {"aluminium", "the paper's Table 1 aluminium"},
                               {"zinc", "the paper's Table 1 zinc"},
                               {"aluminum", "aluminium (US spelling)"}}};
  return f;
}

const std::vector<SectionSpec>& deck_sections() {
  static const std::vector<SectionSpec> all{
      {"case", false, false, ""},
      {"numerics", false, false, ""},
      {"viscosity", false, false, ""},
      {"gradh", false, false, ""},
      {"artificial_stress", false, false, ""},
      {"output", false, false, ""},
      {"body_force", false, false, ""},
      {"perturbation", false, false, ""},
      {"boundary", true, false, ""},
      {"material", true, true, "[[material]]"},
      {"block", true, true, "[[block]] of particles"},
  };
  return all;
}

const std::vector<KeySpec>& deck_keys() {
  static const std::vector<KeySpec> all = declare_keys();
  return all;
}

const std::vector<TableRule>& deck_table_rules() {
  static const std::vector<TableRule> all = [] {
    std::vector<TableRule> rules = declare_rules();
    for (TableRule& r : solid_shape_rules()) rules.push_back(std::move(r));
    return rules;
  }();
  return all;
}

}  // namespace sph::driver

namespace sph::driver {

std::string show_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace sph::driver
