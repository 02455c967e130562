#include "validation/sod.hpp"

#include "src/run.hpp"

#include <stdexcept>
#include <variant>

namespace sph::validation {

ExactRiemann riemann_problem_of(const driver::Deck& deck) {
  if (deck.dimension != 1 || deck.blocks.size() != 2)
    throw std::invalid_argument(deck.file.string() + ": a shock-tube deck has dimension 1 and two blocks");
  const auto& left = deck.blocks[0];
  const auto& right = deck.blocks[1];
  const auto* gas = std::get_if<physics::IdealGas>(&deck.materials[left.material].eos);
  const auto* gas_r = std::get_if<physics::IdealGas>(&deck.materials[right.material].eos);
  if (!gas || !gas_r || gas->gamma != gas_r->gamma)
    throw std::invalid_argument(deck.file.string() + ": a shock-tube deck has one ideal gas on both sides");
  auto state = [&](const driver::BlockSpec& b) {
    return PrimitiveState{b.density, b.velocity[0], (gas->gamma - 1.0) * b.density * b.specific_internal_energy};
  };
  return ExactRiemann(state(left), state(right), gas->gamma, right.lower[0]);
}

SodRun run_sod(const driver::Deck& deck, const driver::RunOptions& options, double xmin, double xmax) {
  SodRun r{0, 0, {}, {}, {}, {}, {}, riemann_problem_of(deck), {}, 0, 0, 0, 0};
  const auto result = driver::with_simulation<1>(deck, [&](auto& sim) {
    const auto run = sim.run(options);
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      r.x.push_back(p.x[i][0]);
      r.u.push_back(p.v[i][0]);
      r.rho.push_back(p.rho[i]);
      r.p.push_back(p.pressure[i]);
      r.e.push_back(p.e[i]);
    }
    return run;
  });
  r.time = result.time;
  r.steps = result.steps;
  r.errors = l1_errors(r.x, r.rho, r.u, r.p, r.e, r.exact, r.time, xmin, xmax);
  r.momentum_start = result.start.momentum[0];
  r.momentum_end = result.end.momentum[0];
  r.energy_start = result.start.energy();
  r.energy_end = result.end.energy();
  return r;
}

}  // namespace sph::validation
