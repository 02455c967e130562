#pragma once
// The input deck: a TOML file naming the geometry (lattice blocks of particles
// with material, velocity, energy), materials and their EOS, numerics, end
// time and output cadence. Every key is declared once, in the schema
// (src/deck_schema.hpp: section, key, type, unit, default, range or allowed
// set, the variant it applies to, description); that one table drives the
// reader, its error messages, the resolved record and `sph keys`.
// Dimensional values are SI numbers or strings with a named unit
// ("5.55 km/s"), converted to SI here, once.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "output/summary_json.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/eos.hpp"
#include "physics/gradh.hpp"
#include "physics/spall.hpp"
#include "physics/state_update.hpp"
#include "physics/strength.hpp"
#include "physics/viscosity.hpp"
#include "src/units.hpp"

namespace sph::driver {

/// A deck that cannot be run. The message names the file, the key and, where
/// known, the line: "cases/sod.toml:12: numerics.courant: must be in (0, 1] (got -1)".
struct DeckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The members below carry no defaults: load_deck sets every one from the
// schema's declarations (src/deck_schema.cpp), which hold the only defaults.
// A member whose key does not apply (a lattice's rings radii, a constant-h
// deck's target_neighbours) stays value-initialised and is not read.

struct MaterialSpec {
  std::string name;
  physics::EquationOfState eos;
  physics::SpallCutoff spall;  ///< tensile limit with failure (none unless material.minimum_pressure)
  physics::StateFloor floor;   ///< e and rho floors (none unless material.energy_floor / density_floor)
  physics::Strength strength;  ///< deviatoric stress model (none unless material.strength; physics/strength.hpp)
  double reference_density{};  ///< default block density [kg/m^3] (0: none); from the EOS's rho0
};

/// A named number of the deck's [constants] table, usable in every expression.
struct DeckConstant {
  std::string name;
  double value{};
};

/// A block of particles. shape "lattice": count[0] x count[1] (x count[2])
/// particles at `spacing`, cell-centred from `lower`, x = lower + R(rotation)
/// (i + 1/2) spacing (rotation about `lower`, 2D). shape "rings" (2D):
/// concentric rings about `centre` at radii inner + (k + 1/2) ring_spacing up
/// to outer_radius, each with round(2 pi r / arc_spacing) equally spaced
/// particles; mass = density * ring area / particles on the ring. shape
/// "file": the particles of a CSV table or a .vtu snapshot (src/initial_fields.hpp).
/// shape "box", "cylinder" (3D), "sphere" (2D: a disk): the sites of `lattice`
/// (nearest-neighbour distance `spacing`) inside the shape and the clip box,
/// mass = density * site volume (src/block_shapes.hpp).
/// velocity, density, specific_internal_energy and smoothing_length are each a
/// number or, where its *_expression is not empty, an expression of the
/// position evaluated per particle (src/initial_fields.hpp).
struct BlockSpec {
  std::string shape;
  std::size_t material{};
  std::vector<double> lower, velocity, centre, reference_point;
  std::vector<long> count;
  std::vector<double> cell;  ///< lattice: spacing along each axis (all = spacing unless `size` is given)
  double spacing{};  ///< lattice: spacing or the geometric mean of the cells; rings: sqrt(ring_spacing arc_spacing)
  double smoothing_length{}, density{}, specific_internal_energy{};
  double rotation{};  ///< [rad], lattice only
  double inner_radius{}, outer_radius{}, ring_spacing{}, arc_spacing{};
  bool hydrostatic{};                            ///< density stratified for rest under gravity (isothermal EOS)
  bool fixed{};                                  ///< held still: v = 0, no acceleration (physics/fixed_particles.hpp)
  std::vector<std::string> velocity_expression;  ///< per component; "" where velocity[a] is the value
  std::string density_expression, specific_internal_energy_expression, smoothing_length_expression;
  std::string lattice;        ///< box, cylinder, sphere: "cubic" or "hcp"
  std::vector<double> size;   ///< box: extent along each axis from lower
  std::vector<double> base;   ///< cylinder: centre of the end face the axis points away from
  std::vector<double> axis;   ///< cylinder: unit vector from the base into the cylinder
  double length{}, radius{};  ///< cylinder length; cylinder and sphere radius
  std::vector<double> clip_lower,
      clip_upper;              ///< sites outside [clip_lower, clip_upper] are not laid (empty: no limit)
  std::filesystem::path file;  ///< shape "file": absolute (the deck gives it relative to its folder)
  std::string format;          ///< shape "file": "csv" or "vtu"
};

/// A boundary: "wall" (a straight line/plane through `point`, unit `normal`
/// into the fluid), "circle_wall" (the fluid inside `radius` about `centre`),
/// or "periodic" (along `axis` between `lower` and `upper`).
struct BoundarySpec {
  std::string type;
  std::vector<double> point, normal, centre;
  double radius{}, lower{}, upper{};
  int axis{};
};

/// An initial velocity perturbation added to the blocks' velocities. kind
/// "rayleigh_taylor": the paper's divergence-free mode (§1.2),
///   u = U0 sin(k x) (2 H(y - y0) - 1) exp(-k |y - y0|), v = V0 cos(k x) exp(-k |y - y0|).
struct PerturbationSpec {
  std::string kind;  ///< "" for none
  double u0{}, v0{}, wavelength{}, interface {};
};

/// A list of numbers (SI) and expressions of the position: block.velocity = ["-x/r", 0.0].
using FieldComponents = std::vector<std::variant<double, std::string>>;

/// A deck value, in SI: the value types a declared key can have (a field key,
/// as block.density, holds a std::string when it is an expression, and a
/// vector one FieldComponents when any component is).
using DeckValue =
    std::variant<bool, long, double, std::string, std::vector<long>, std::vector<double>, FieldComponents>;

struct KeySpec;  // src/deck_schema.hpp

/// One key of a loaded deck after defaults and overrides (the resolved record).
struct ResolvedKey {
  std::string section;    ///< "numerics", "block"
  bool array = false;     ///< the section is an array of tables ([[block]])
  std::size_t index = 0;  ///< the entry of an array section
  std::string key;        ///< "density"
  DeckValue value;        ///< SI
  Quantity quantity = Quantity::dimensionless;
  std::string origin;  ///< "default", "deck line N", "--set" or "derived: <rule>"
  /// Where this load took it from, as DeckError messages begin: "deck.toml:12: block.1.lower",
  /// "deck.toml: --set block.1.lower", "deck.toml: block.1.lower" (a default); and its line in
  /// the file (0: --set, default or derived). For checks made after loading (src/setup_checks.hpp).
  std::string location;
  int line = 0;
  /// The key's declaration (src/deck_schema.hpp); nullptr for a [constants] entry.
  const KeySpec* spec = nullptr;
  /// The value as the deck or --set wrote it when that was a string with a unit
  /// ("\"8.93 g/cm3\"", "[\"0 m/s\", \"-6 km/s\"]"), else "" (for `sph explain`).
  std::string given;

  /// "numerics.courant", "block.1.density" (as messages and --set name it).
  std::string path() const;
};

struct Deck {
  std::filesystem::path file;
  std::string title;
  int dimension{};
  std::string geometry;                 ///< "planar" or "axisymmetric" (2D: x = (r, z), physics/axisymmetric.hpp)
  bool axis_factor_difference = false;  ///< RZ: (A3b) instead of (A3) (physics/axisymmetric.hpp)
  std::string scheme;              ///< "buruchenko2002" (eqs. 3-5), "summation_density" or "gradh" (physics/gradh.hpp)
  physics::GradHParameters gradh;  ///< [gradh]
  std::string kernel;
  std::string smoothing_length_rule;
  double max_smoothing_length_factor{};   ///< "density" rule: h_i <= factor h_i(0) (0: no limit)
  std::string density;                    ///< "continuity" (eq. 3) or "summation" (physics/density.hpp)
  std::string velocity_gradient = "sph";  ///< the strength pass's L: "sph" (S3) or "normalised" (S3n)
  std::string kernel_symmetrisation;      ///< "mean_h" or "mean_kernel"
  double target_neighbours{};             ///< Steinmetz–Müller N_s (0: from the initial state)
  std::string formulation;                ///< pressure terms: "paper", "volume" or "interface" (physics/pair_terms.hpp)
  double courant{};
  double end_time{};
  long max_steps{};
  double neighbour_skin{};  ///< Verlet skin as a fraction of the cutoff 2 h_max
  physics::MonaghanViscosity viscosity;
  physics::PressureTerms pressure_terms;  ///< background pressure, artificial stress (physics/artificial_stress.hpp)
  bool output_enabled{};
  std::filesystem::path output_directory;
  double output_interval{};
  std::vector<double> output_times;  ///< extra snapshot times
  long history_every{};              ///< cycles between rows of history.csv (0: none)
  std::string history_observables;   ///< auto, none or impact (src/history.hpp)
  long history_observables_every{};  ///< cycles between measurements of the impact observables
  std::vector<MaterialSpec> materials;
  std::vector<BlockSpec> blocks;
  std::vector<BoundarySpec> boundaries;
  std::vector<double> gravity;  ///< body force per unit mass, one value per dimension
  PerturbationSpec perturbation;
  std::vector<DeckConstant> constants;  ///< [constants], in the table's (sorted) order
  /// Every key after defaults and overrides, in the schema's order, with its
  /// value, unit and origin (resolved_toml, resolved_json).
  std::vector<ResolvedKey> resolved;
};

/// Every declared key, in the order `sph keys` lists them (src/deck_schema.hpp).
const std::vector<KeySpec>& deck_keys();

/// A listing of every key: unit, default (or derived rule), range or allowed
/// set, the variant it applies to, description; for choice keys the registry's
/// entries with their descriptions and dimensions.
std::string describe_deck_keys();

/// Parse, apply `overrides` ("section.key=value", "block.1.density=2.0") and
/// validate. Throws DeckError.
Deck load_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
/// The same for a deck's text, named `file` in messages and in Deck::file
/// (a restart loads the resolved deck its checkpoint holds).
Deck load_deck_text(const std::filesystem::path& file, const std::string& text,
                    const std::vector<std::string>& overrides = {});

/// The resolved key at `path` ("block.1.lower"), or nullptr.
const ResolvedKey* find_resolved(const Deck& deck, const std::string& path);

/// The resolved record as a deck: every key of `deck.resolved`, numbers in SI
/// with round-trip precision, each followed by "# [unit] origin". Loading it
/// gives the same Deck (and the same record: the origins are read back from
/// the comments).
std::string resolved_toml(const Deck& deck);

/// A value as TOML text, numbers with round-trip precision (as resolved_toml writes it).
std::string toml_text(const DeckValue& v);

/// The resolved record as JSON: {"numerics.courant": {"value": 0.3, "unit": "-",
/// "origin": "default"}, ...}, in order.
output::JsonObject resolved_json(const Deck& deck);

}  // namespace sph::driver
