#pragma once
// Initial particles from the deck's lattice blocks.
#include <stdexcept>

#include "physics/particles.hpp"
#include "src/deck.hpp"

namespace sph::driver {

/// Lay every block's lattice: x = lower + (i + 1/2) spacing along each axis,
/// mass = density * spacing^Dim (per unit depth in 2D, per unit area in 1D).
template <int Dim>
physics::Particles<Dim> particles_from_deck(const Deck& deck) {
  physics::Particles<Dim> p;
  using Vec = typename physics::Particles<Dim>::Vec;
  for (const BlockSpec& b : deck.blocks) {
    long total = 1;
    for (long c : b.count) total *= c;
    double cell = 1.0;
    for (int a = 0; a < Dim; ++a) cell *= b.spacing;
    const double mass = b.density * cell;
    Vec velocity;
    for (int a = 0; a < Dim; ++a) velocity[a] = b.velocity[a];
    for (long k = 0; k < total; ++k) {
      Vec x;
      long rest = k;
      for (int a = 0; a < Dim; ++a) {
        const long i = rest % b.count[a];
        rest /= b.count[a];
        x[a] = b.lower[a] + (static_cast<double>(i) + 0.5) * b.spacing;
      }
      p.push_back(x, velocity, b.density, b.specific_internal_energy, b.smoothing_length, mass,
                  static_cast<std::int64_t>(b.material));
    }
  }
  return p;
}

}  // namespace sph::driver
