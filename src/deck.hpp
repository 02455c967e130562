#pragma once
// The input deck: a TOML file naming the geometry (lattice blocks of particles
// with material, velocity, energy), materials and their EOS, numerics, end
// time and output cadence. Every key is declared once (deck_keys()), with its
// quantity, default and description; that one table drives the parser, its
// error messages and `sph keys`. Dimensional values are SI numbers or strings
// with a named unit ("5.55 km/s"), converted to SI here, once.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/eos.hpp"
#include "physics/viscosity.hpp"
#include "src/units.hpp"

namespace sph::driver {

/// A deck that cannot be run. The message names the file, the key and, where
/// known, the line: "cases/sod.toml:12: numerics.courant: must be > 0 (got -1)".
struct DeckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MaterialSpec {
  std::string name;
  physics::EquationOfState eos;
  double reference_density = 0.0;  ///< default block density [kg/m^3] (0: none)
};

/// A rectangular lattice of count[0] x count[1] (x count[2]) particles at
/// `spacing`, cell-centred from `lower`: x = lower + (i + 1/2) spacing.
struct BlockSpec {
  std::size_t material = 0;
  std::vector<double> lower, velocity;
  std::vector<long> count;
  double spacing = 0.0, smoothing_length = 0.0, density = 0.0, specific_internal_energy = 0.0;
};

struct Deck {
  std::filesystem::path file;
  std::string title;
  int dimension = 2;
  std::string kernel = "cubic_spline";
  std::string smoothing_length_rule = "constant";
  std::string kernel_symmetrisation = "mean_h";  ///< "mean_h" or "mean_kernel"
  double target_neighbours = 0.0;   ///< Steinmetz–Müller N_s (0: from the initial state)
  std::string formulation = "paper";  ///< pressure terms: "paper" or "volume" (physics/equations.hpp)
  double courant = 0.3;
  double end_time = 0.0;
  long max_steps = 0;
  double neighbour_skin = 0.2;  ///< Verlet skin as a fraction of the cutoff 2 h_max
  physics::MonaghanViscosity viscosity;
  bool output_enabled = true;
  std::filesystem::path output_directory;
  double output_interval = 0.0;
  std::vector<MaterialSpec> materials;
  std::vector<BlockSpec> blocks;
};

enum class KeyKind { number, integer, string, boolean, numbers, integers };

/// One declared deck key. `section` is "case", "numerics", ..., or
/// "material"/"block" for the entries of the [[material]] / [[block]] arrays.
struct KeySpec {
  const char* section;
  const char* key;
  KeyKind kind;
  Quantity quantity;
  const char* default_text;  ///< TOML text of the default; "" = required or derived
  const char* description;
};

const std::vector<KeySpec>& deck_keys();

/// A listing of every key (section, key, unit, default, description).
std::string describe_deck_keys();

/// Parse, apply `overrides` ("section.key=value", "block.1.density=2.0") and
/// validate. Throws DeckError.
Deck load_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace sph::driver
