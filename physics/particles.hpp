#pragma once
// The particle state: one structure of arrays, every field declared once in
// `for_each_field` with its name, unit, role and whether it is written to
// snapshots. Resizing, reordering, output (and later checkpoints) all walk that
// one declaration, so a new field is one line.
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace sph::physics {

/// What a field is for: integrated by the time stepper, derived from the
/// integrated state (EOS), a time derivative, a history variable updated by a
/// material model (it changes but has no rate), the integrator's state within
/// one step (meaningless between steps), or a constant label.
enum class Role { integrated, derived, rate, history, stage, constant };

struct FieldInfo {
  const char* name;  ///< name in snapshots and messages
  const char* unit;  ///< SI unit (per unit depth in 2D, per unit area in 1D)
  Role role;
  bool output;       ///< written to snapshots
};

template <int Dim>
struct Particles {
  static constexpr int dim = Dim;
  using Vec = Eigen::Matrix<double, Dim, 1>;

  // integrated state
  std::vector<Vec> x;                 ///< position [m]
  std::vector<Vec> v;                 ///< velocity [m/s]
  std::vector<double> rho;            ///< density [kg/m^3], eq. (3)
  std::vector<double> e;              ///< specific internal energy [J/kg], eq. (5)
  std::vector<double> h;              ///< smoothing length [m]
  // derived by the EOS
  std::vector<double> pressure;       ///< [Pa]
  std::vector<double> sound_speed;    ///< adiabatic sound speed [m/s]
  // time derivatives
  std::vector<Vec> dv_dt;             ///< eq. (4) [m/s^2]
  std::vector<double> drho_dt;        ///< eq. (3) [kg/m^3/s]
  std::vector<double> de_dt;          ///< eq. (5) [W/kg]
  std::vector<double> dh_dt;          ///< smoothing-length rule [m/s]
  // history
  std::vector<double> failed;         ///< 1 once the spall cut-off has failed the particle, else 0
  // the leapfrog's half-step values, kept here so that a reordering of the
  // table inside a step (at a neighbour-list build) carries them along
  std::vector<Vec> v_half;            ///< [m/s]
  std::vector<double> rho_half;       ///< [kg/m^3]
  std::vector<double> e_half;         ///< [J/kg]
  std::vector<double> h_half;         ///< [m]
  // constants
  std::vector<double> m;              ///< mass [kg] (per unit depth in 2D)
  std::vector<std::int64_t> material; ///< index into the deck's materials
  std::vector<std::int64_t> id;       ///< stable particle number from set-up

  /// Visit every field once: f(info, vector&). The single declaration.
  template <class F>
  void for_each_field(F&& f) {
    f(FieldInfo{"position", "m", Role::integrated, false}, x);
    f(FieldInfo{"velocity", "m/s", Role::integrated, true}, v);
    f(FieldInfo{"density", "kg/m^3", Role::integrated, true}, rho);
    f(FieldInfo{"specific_internal_energy", "J/kg", Role::integrated, true}, e);
    f(FieldInfo{"smoothing_length", "m", Role::integrated, true}, h);
    f(FieldInfo{"pressure", "Pa", Role::derived, true}, pressure);
    f(FieldInfo{"sound_speed", "m/s", Role::derived, true}, sound_speed);
    f(FieldInfo{"acceleration", "m/s^2", Role::rate, false}, dv_dt);
    f(FieldInfo{"density_rate", "kg/m^3/s", Role::rate, false}, drho_dt);
    f(FieldInfo{"energy_rate", "W/kg", Role::rate, false}, de_dt);
    f(FieldInfo{"smoothing_length_rate", "m/s", Role::rate, false}, dh_dt);
    f(FieldInfo{"failed", "-", Role::history, true}, failed);
    f(FieldInfo{"velocity_half_step", "m/s", Role::stage, false}, v_half);
    f(FieldInfo{"density_half_step", "kg/m^3", Role::stage, false}, rho_half);
    f(FieldInfo{"specific_internal_energy_half_step", "J/kg", Role::stage, false}, e_half);
    f(FieldInfo{"smoothing_length_half_step", "m", Role::stage, false}, h_half);
    f(FieldInfo{"mass", "kg", Role::constant, true}, m);
    f(FieldInfo{"material", "-", Role::constant, true}, material);
    f(FieldInfo{"id", "-", Role::constant, true}, id);
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Particles*>(this)->for_each_field(
        [&](const FieldInfo& info, const auto& field) { f(info, field); });
  }

  /// Ghost (image) particles of the boundaries sit after the real ones, at
  /// [real(), size()); they take part in pair terms only. Every per-particle
  /// loop of the integrator, EOS, time step, totals and output runs over
  /// [0, real()).
  std::size_t ghosts = 0;

  std::size_t size() const { return x.size(); }
  std::size_t real() const { return x.size() - ghosts; }

  /// New rows start at zero (an Eigen vector's default is uninitialised).
  void resize(std::size_t n) {
    for_each_field([n](const FieldInfo&, auto& field) {
      using T = typename std::remove_reference_t<decltype(field)>::value_type;
      if constexpr (std::is_arithmetic_v<T>) field.resize(n, T{0});
      else field.resize(n, T::Zero());
    });
  }

  /// Append one particle (set-up only); the other fields start at zero (resize).
  void push_back(const Vec& pos, const Vec& vel, double density, double energy,
                 double smoothing_length, double mass, std::int64_t mat) {
    const std::size_t i = size();
    resize(i + 1);
    x[i] = pos; v[i] = vel; rho[i] = density; e[i] = energy; h[i] = smoothing_length;
    m[i] = mass; material[i] = mat; id[i] = static_cast<std::int64_t>(i);
  }

  /// Buffers of permute, one per field type, reused between calls (no
  /// allocation once they have grown).
  struct PermuteScratch {
    std::vector<double> scalars;
    std::vector<Vec> vectors;
    std::vector<std::int64_t> labels;
    std::vector<double>& of(const std::vector<double>&) { return scalars; }
    std::vector<Vec>& of(const std::vector<Vec>&) { return vectors; }
    std::vector<std::int64_t>& of(const std::vector<std::int64_t>&) { return labels; }
  };

  /// Reorder every field so that new particle k is old real particle
  /// order[k] (a permutation of [0, real())). The images are dropped: they
  /// refer to real particles by index, so the boundaries must make them anew.
  void permute(const std::vector<std::size_t>& order, PermuteScratch& scratch) {
    const std::size_t n = order.size();
    ghosts = 0;
    for_each_field([&](const FieldInfo&, auto& field) {
      auto& moved = scratch.of(field);
      moved.resize(n);
#pragma omp parallel for schedule(static)
      for (std::size_t k = 0; k < n; ++k) moved[k] = field[order[k]];
      field.resize(n);
      std::copy(moved.begin(), moved.end(), field.begin());
    });
  }
};

}  // namespace sph::physics
