#pragma once
// The run loop: one cycle is
//   dt from the Courant condition  ->  leapfrog kick + drift  ->
//   [EOS -> neighbour list (Verlet, rebuilt from the kd-tree when needed) ->
//    pair rates eqs. (3)-(5) -> smoothing-length rate]  ->  final kick -> EOS
//   -> finiteness check -> snapshot when due.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "neighbour/spatial_order.hpp"
#include "neighbour/verlet_list.hpp"
#include "physics/boundaries.hpp"
#include "physics/density.hpp"
#include "physics/equations.hpp"
#include "physics/integrator.hpp"
#include "physics/kernel.hpp"
#include "physics/particles.hpp"
#include "physics/smoothing_length.hpp"
#include "physics/state_update.hpp"
#include "physics/viscosity.hpp"
#include "src/deck.hpp"

namespace sph::driver {

struct RunOptions {
  int threads = 0;                          ///< 0: OpenMP's default
  std::optional<long> max_steps;            ///< overrides numerics.max_steps
  std::optional<std::filesystem::path> out; ///< overrides output.directory
  bool no_output = false;                   ///< no snapshots (summary.json still written)
  bool quiet = false;
  long progress_every = 100;                ///< cycles between progress lines
};

/// A run that stopped on a bad state; the message names step, time, particle, field.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Wall-clock seconds spent in each part of the cycle.
struct TimeShares {
  double neighbour = 0, pair = 0, integrate = 0, output = 0, total = 0;
};

template <int Dim>
struct RunResult {
  long steps = 0;
  double time = 0.0;
  double wall_seconds = 0.0;
  TimeShares shares;
  std::size_t neighbour_builds = 0;
  std::size_t pairs = 0;
  bool vector_rows = false;  ///< the pair rates ran the 8-lane rows (physics/pair_rows_avx512.cpp)
  physics::Totals<Dim> start, end;
  std::vector<std::filesystem::path> snapshots;
};

template <int Dim, class Kernel = physics::CubicSpline<Dim>, class Form = physics::PaperForm,
          class Symmetrisation = physics::MeanSmoothingLength>
class Simulation {
 public:
  explicit Simulation(const Deck& deck);

  /// Evaluate the rates at the current state (EOS, neighbours, pairs, h rule).
  void evaluate();
  /// One cycle of length dt.
  void advance(double dt);
  /// Advance with Courant steps, the last one clipped, until time() == t.
  void advance_to(double t) {
    while (time_ < t * (1.0 - 1e-14)) advance(std::min(time_step(), t - time_));
  }
  /// Run to deck.end_time (or max_steps), writing output as the deck says.
  RunResult<Dim> run(const RunOptions& options);

  physics::Particles<Dim>& particles() { return p_; }
  const physics::Particles<Dim>& particles() const { return p_; }
  const neighbour::VerletList<Dim>& neighbours() const { return neighbours_; }
  const physics::SmoothingLengthRule& smoothing_rule() const { return smoothing_rule_; }
  const physics::Boundaries<Dim>& boundaries() const { return boundaries_; }
  std::size_t wall_reflections() const { return wall_reflections_; }
  double time() const { return time_; }
  long step() const { return step_; }
  double time_step() const { return physics::courant_time_step(p_, deck_.courant); }

 private:
  double interaction_radius() const;
  /// Share of the list's pairs that cross blocks (neighbour/pair_list.hpp).
  double remote_share() const;
  void check_state() const;

  Deck deck_;
  physics::Particles<Dim> p_;
  std::vector<physics::EquationOfState> eos_;
  std::vector<physics::SpallCutoff> spall_;
  neighbour::VerletList<Dim> neighbours_;
  physics::PairRates<Dim, Kernel, physics::MonaghanViscosity, Form, Symmetrisation> pair_rates_;
  physics::SmoothingLengthRule smoothing_rule_;
  physics::SummationDensity<Dim, Kernel, Symmetrisation> summation_;  ///< numerics.density = "summation"
  std::vector<double> rho_summed_;  ///< the last summation, real particles
  // reordering along the space-filling curve at each list build
  std::vector<std::size_t> order_;
  std::vector<std::pair<std::uint64_t, std::size_t>> order_keys_;
  typename physics::Particles<Dim>::PermuteScratch permute_scratch_;
  double remote_share_ordered_ = -1.0;  ///< remote_share() after the last reordering (< 0: none yet)
  physics::Boundaries<Dim> boundaries_;
  physics::Leapfrog<Dim> integrator_;
  TimeShares shares_;
  std::size_t wall_reflections_ = 0;  ///< particles put back across a wall (boundaries.hpp)
  double time_ = 0.0;
  long step_ = 0;
};

}  // namespace sph::driver
