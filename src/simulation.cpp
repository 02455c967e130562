#include "src/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <sstream>

#include "output/atomic_file.hpp"
#include "output/output_directory.hpp"
#include "output/pvd_series.hpp"
#include "output/summary_json.hpp"
#include "output/vtu_writer.hpp"
#include "src/output_schedule.hpp"
#include "src/setup.hpp"
#include "src/snapshot.hpp"

namespace sph::driver {

namespace {

std::vector<double> as_vector(const Eigen::MatrixXd& m) { return {m.data(), m.data() + m.size()}; }

template <int Dim>
output::JsonObject totals_json(const physics::Totals<Dim>& t) {
  output::JsonObject o;
  o.set("mass", t.mass);
  o.set("momentum", as_vector(t.momentum));
  o.set("kinetic_energy", t.kinetic_energy);
  o.set("internal_energy", t.internal_energy);
  o.set("total_energy", t.energy());
  return o;
}

}  // namespace


template <int Dim>
Simulation<Dim>::Simulation(const Deck& deck) : p_(particles_from_deck<Dim>(deck)) {
  settings_.courant = deck.courant;
  settings_.viscosity = deck.viscosity;
  settings_.pressure_terms = deck.pressure_terms;
  physics::dispatch_registered<physics::DensityModes>(
      deck.density, [&](auto* mode) { settings_.density = std::remove_pointer_t<decltype(mode)>::mode; });
  plan_.end_time = deck.end_time;
  plan_.max_steps = deck.max_steps;
  plan_.output_enabled = deck.output_enabled;
  plan_.output_directory = deck.output_directory;
  plan_.output_interval = deck.output_interval;
  plan_.output_times = deck.output_times;
  plan_.stem = deck.file.stem().string();
  plan_.deck_file = deck.file.string();
  plan_.title = deck.title;
  plan_.resolved_toml = resolved_toml(deck);
  plan_.resolved = resolved_json(deck);
  for (const MaterialSpec& m : deck.materials) {
    material_names_.push_back(m.name);
    eos_.push_back(m.eos);
    spall_.push_back(m.spall);
  }
  rates_ = physics::make_rate_evaluator<Dim>({deck.kernel, deck.formulation, deck.kernel_symmetrisation});
  support_ = rates_->support();
  const physics::SmoothingLengthParameters rule_parameters{deck.target_neighbours, deck.max_smoothing_length_factor};
  physics::dispatch_registered<physics::SmoothingLengthRule>(deck.smoothing_length_rule, [&](auto* rule) {
    smoothing_rule_ = std::remove_pointer_t<decltype(rule)>::make(rule_parameters);
  });
  boundaries_ = boundaries_from_deck<Dim>(deck);
  neighbours_.set_skin(deck.neighbour_skin * interaction_radius());
  // Images are made for the particles within cutoff + skin of a boundary (and
  // periodic wrapping happens at a rebuild): with boundaries, the list must
  // also be rebuilt once any particle has moved a skin.
  neighbours_.set_bounded_displacement(boundaries_.has_images());
  evaluate();
  // A rule that measures the initial state (Steinmetz–Müller's N_s) does so here.
  std::visit([&](auto& rule) { rule.after_step(p_, neighbours_.pairs(), support_); }, smoothing_rule_);
  check_state();
}

template <int Dim>
double Simulation<Dim>::interaction_radius() const {
  double h_max = 0.0;
  const std::size_t n = p_.h.size();
#pragma omp parallel for schedule(static) reduction(max : h_max)
  for (std::size_t i = 0; i < n; ++i) h_max = std::max(h_max, p_.h[i]);
  return support_ * h_max;
}

template <int Dim>
double Simulation<Dim>::remote_share() const {
  const auto& pairs = neighbours_.pairs();
  return pairs.pairs() ? static_cast<double>(pairs.remote_pairs()) / static_cast<double>(pairs.pairs()) : 0.0;
}

template <int Dim>
void Simulation<Dim>::evaluate() {
  const double t0 = omp_get_wtime();
  // With summation density the predicted rho is replaced below, and the EOS
  // (with its spall cut-off, which fails particles for good) follows it there.
  const bool summation = settings_.density == physics::DensityMode::summation;
  if (!summation) physics::update_eos(p_, eos_, spall_);
  const double t1 = omp_get_wtime();
  const double cutoff = interaction_radius();
  // Images follow their sources; a new image set comes with each list build
  // (the first build included: the list starts invalid).
  boundaries_.update_images(p_);
  if (!neighbours_.valid_for(p_.x[0].data(), p_.size(), cutoff)) {
    // Reorder the particles along a space-filling curve (cells of half the
    // list radius) first: partners then sit close in memory and in the same
    // block of the pair list (neighbour/pair_list.hpp). Between builds the
    // particles move less than a skin, so the order decays slowly: it is
    // renewed once the share of remote pairs has grown by a quarter.
    const bool reorder = remote_share_ordered_ < 0.0 || remote_share() > 1.25 * remote_share_ordered_;
    if (reorder) {
      neighbour::spatial_order<Dim>(p_.x[0].data(), p_.real(), 0.5 * (cutoff + neighbours_.skin()), order_, order_keys_);
      p_.permute(order_, permute_scratch_);
    }
    boundaries_.make_images(p_, cutoff + neighbours_.skin());
    neighbours_.rebuild(p_.x[0].data(), p_.size(), cutoff);
    if (reorder) remote_share_ordered_ = remote_share();
  }
  if (summation) {  // rho from the particles, then the EOS (and cut-off) and the images follow
    rates_->summation_density(p_, neighbours_.pairs());
    physics::update_eos(p_, eos_, spall_);
    boundaries_.update_images(p_);
    rho_summed_.assign(p_.rho.begin(), p_.rho.begin() + static_cast<std::ptrdiff_t>(p_.real()));
  }
  const double t2 = omp_get_wtime();
  rates_->pair_rates(p_, neighbours_.pairs(), settings_.viscosity, settings_.pressure_terms);
  boundaries_.add_body_force(p_);
  std::visit([&](const auto& rule) { rule.rates(p_); }, smoothing_rule_);
  const double t3 = omp_get_wtime();
  shares_.integrate += t1 - t0;
  shares_.neighbour += t2 - t1;
  shares_.pair += t3 - t2;
}

template <int Dim>
void Simulation<Dim>::advance(double dt) {
  const double t0 = omp_get_wtime();
  double inside = shares_.neighbour + shares_.pair + shares_.integrate;
  integrator_.step(p_, dt, [this](physics::Particles<Dim>&) { evaluate(); });
  // Summation density: the evaluation summed rho at x_{n+1}, which the final
  // kick does not move; the kick's continuity increment is discarded.
  if (settings_.density == physics::DensityMode::summation) std::copy(rho_summed_.begin(), rho_summed_.end(), p_.rho.begin());
  wall_reflections_ += boundaries_.enforce_walls(p_);
  std::visit([&](auto& rule) { rule.after_step(p_, neighbours_.pairs(), support_); }, smoothing_rule_);
  physics::update_eos(p_, eos_, spall_);
  time_ += dt;
  ++step_;
  check_state();
  inside = shares_.neighbour + shares_.pair + shares_.integrate - inside;
  shares_.integrate += omp_get_wtime() - t0 - inside;
}

template <int Dim>
void Simulation<Dim>::check_state() const {
  if (const auto bad = physics::find_bad_particle(p_)) {
    std::ostringstream msg;
    msg.precision(6);
    msg << "state is not physical at step " << step_ << ", t = " << time_ << " s: particle id " << p_.id[bad->index]
        << " (material '" << material_names_[p_.material[bad->index]] << "', at";
    for (int a = 0; a < Dim; ++a) msg << (a ? ", " : " (") << p_.x[bad->index][a];
    msg << ") m) has " << bad->field << " = " << bad->value;
    throw RunError(msg.str());
  }
}

template <int Dim>
RunResult<Dim> Simulation<Dim>::run(const RunOptions& options) {
  namespace fs = std::filesystem;
  RunResult<Dim> result;
  const double wall0 = omp_get_wtime();
  shares_ = TimeShares{};
  const long max_steps = options.max_steps.value_or(plan_.max_steps);
  const fs::path dir = options.out.value_or(plan_.output_directory);
  const bool snapshots = plan_.output_enabled && !options.no_output;
  const std::string& stem = plan_.stem;
  // A killed run's temporaries and an earlier run's snapshots of this stem would mislead: removed, and said.
  for (const std::string& line : output::prepare_directory(dir, stem, snapshots).report()) std::cout << line << "\n";
  // The run as resolved (every key, its unit and origin): `sph run DIR/resolved.toml` repeats it.
  output::write_text_atomically(dir / "resolved.toml", plan_.resolved_toml);
  std::optional<output::PvdSeries> series;
  if (snapshots) series.emplace(dir / (stem + ".pvd"));

  auto write_snapshot = [&] {
    const double t0 = omp_get_wtime();
    // the series' names in full, however long the deck's name
    const std::string index = std::to_string(result.snapshots.size());
    const std::string name = stem + "_" + std::string(index.size() < 6 ? 6 - index.size() : 0, '0') + index + ".vtu";
    output::write_vtu(dir / name, frame_of(p_, time_, step_));
    series->add(time_, name);
    result.snapshots.push_back(dir / name);
    shares_.output += omp_get_wtime() - t0;
  };

  result.start = physics::totals(p_);
  OutputSchedule schedule(plan_.end_time, plan_.output_interval, plan_.output_times);
  try {
    if (snapshots) write_snapshot();
    while (!schedule.finished(time_) && step_ < max_steps) {
      const double dt = schedule.step(time_, time_step());
      advance(dt);
      if (schedule.due(time_, dt)) {
        if (snapshots) write_snapshot();
        schedule.passed(time_, dt);
      }
      if (!options.quiet && options.progress_every > 0 && step_ % options.progress_every == 0)
        std::cout << "step " << step_ << "  t = " << time_ << "  dt = " << dt << "  pairs "
                  << neighbours_.pairs().pairs() << "\n" << std::flush;
    }
    if (snapshots && (series->entries().empty() || series->entries().back().first < time_)) write_snapshot();
  } catch (const RunError& e) {
    result.failure = e;
  }

  result.steps = step_;
  result.time = time_;
  result.end = physics::totals(p_);
  result.wall_seconds = omp_get_wtime() - wall0;
  shares_.total = result.wall_seconds;
  result.shares = shares_;
  result.neighbour_builds = neighbours_.builds();
  result.pairs = neighbours_.pairs().pairs();
  result.vector_rows = rates_->vectorised();

  output::JsonObject summary;
  summary.set("deck", plan_.deck_file);
  summary.set("title", plan_.title);
  summary.set("status", result.failure ? std::string("failed: ") + result.failure->what() : std::string("completed"));
  summary.set("dimension", static_cast<long>(Dim));
  summary.set("particles", static_cast<long>(p_.real()));
  summary.set("threads", static_cast<long>(omp_get_max_threads()));
  summary.set("steps", result.steps);
  summary.set("time", result.time);
  summary.set("end_time", plan_.end_time);
  summary.set("wall_seconds", result.wall_seconds);
  summary.set("cycles_per_second", result.wall_seconds > 0 ? result.steps / result.wall_seconds : 0.0);
  summary.set("particle_cycles_per_second",
              result.wall_seconds > 0 ? result.steps * static_cast<double>(p_.real()) / result.wall_seconds : 0.0);
  summary.set("neighbour_builds", static_cast<long>(result.neighbour_builds));
  summary.set("pairs", static_cast<long>(result.pairs));
  summary.set("pair_rows", std::string(result.vector_rows ? "8-lane (AVX-512)" : "scalar"));
  summary.set("snapshots", static_cast<long>(result.snapshots.size()));
  summary.set("boundary_images", static_cast<long>(p_.ghosts));
  summary.set("wall_reflections", static_cast<long>(wall_reflections_));
  output::JsonObject shares;
  shares.set("neighbour", shares_.neighbour);
  shares.set("pair", shares_.pair);
  shares.set("integrate", shares_.integrate);
  shares.set("output", shares_.output);
  summary.set("seconds", shares);
  summary.set("start", totals_json(result.start));
  summary.set("end", totals_json(result.end));
  summary.set("resolved", plan_.resolved);
  output::write_json_atomically(dir / "summary.json", summary);
  return result;
}


template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph::driver
