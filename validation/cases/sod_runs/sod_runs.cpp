#include "validation/cases/sod_runs/sod_runs.hpp"

namespace sph::validation {

std::vector<SodVariant> paper_sod_variants() {
  return {
      {"constant_h", "constant h, unequal masses", "sod.toml", {}, true},
      {"benz", "Benz variable h", "sod.toml", {"numerics.smoothing_length_rule=benz"}, true},
      {"steinmetz_muller", "Steinmetz-Muller variable h", "sod.toml",
       {"numerics.smoothing_length_rule=steinmetz_muller"}, true},
      {"equal_mass", "constant h, equal masses", "sod_equal_mass.toml", {}, true},
      {"equal_mass_block_h", "equal masses, h = 2 dx per block (sensitivity)", "sod_equal_mass.toml",
       {"block.0.smoothing_length=0.0028089887640449438", "block.1.smoothing_length=0.022727272727272728"}, false},
  };
}

}  // namespace sph::validation
