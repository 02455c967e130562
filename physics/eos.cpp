#include "physics/eos.hpp"

namespace sph::physics {

bool table1_material(const std::string& name, MieGruneisen& out) {
  constexpr double kbar = 1e8;
  constexpr double g_cm3 = 1000.0;
  struct Row { const char* name; double k1, k2, k3, gamma, rho; };
  static const Row table[] = {
      {"copper", 1407, 2871, 2335, 2.04, 8.93},
      {"aluminium", 765, 1659, 428, 2.13, 2.71},
      {"zinc", 662, 1577, 1242, 2.38, 7.14},  // paper prints 11.346 (a typo)
  };
  for (const Row& r : table) {
    if (name == r.name || (name == "aluminum" && std::string(r.name) == "aluminium")) {
      out.k1 = r.k1 * kbar;
      out.k2 = r.k2 * kbar;
      out.k3 = r.k3 * kbar;
      out.gamma0 = r.gamma;
      out.rho0 = r.rho * g_cm3;
      return true;
    }
  }
  return false;
}

}  // namespace sph::physics
