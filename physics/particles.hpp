#pragma once
// The particle state: one structure of arrays, every field declared once in
// `declare` with its name, unit, role and whether it is written to
// snapshots; an integrated field is declared together with its rate and its
// half-step value. Resizing, reordering, the leapfrog, the images of the
// boundaries, the finiteness check and output all walk that one declaration,
// so a new field is its member and one line there. Fields a model needs only
// in some runs (or a test) are added at run time (`add_field`) and walked
// the same way.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "physics/sym_tensor.hpp"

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
  bool output;            ///< written to snapshots
  bool positive = false;  ///< the finiteness check (find_bad_particle) also requires > 0
  /// A symmetric tensor field that is the in-plane part of a traceless 3x3
  /// tensor (a deviatoric stress): the components beyond Dim on the diagonal
  /// are -trace/(3 - Dim) each (uniaxial strain in 1D, plane strain in 2D),
  /// and a snapshot shows them so.
  bool traceless = false;
};

/// Images (physics/boundaries.hpp) carry their source's state: every field
/// but the rates (an image's are never used) and the stage values.
constexpr bool copied_to_images(Role r) { return r != Role::rate && r != Role::stage; }

/// The value of a new row: zero (an Eigen vector's default is uninitialised).
template <class T>
T zero_value() {
  if constexpr (std::is_arithmetic_v<T>) return T{0};
  else return T::Zero();
}

template <int Dim>
struct Particles {
  static constexpr int dim = Dim;
  using Vec = Eigen::Matrix<double, Dim, 1>;
  using Tensor = SymTensor<Dim>;

  // integrated state
  std::vector<Vec> x;       ///< position [m]
  std::vector<Vec> v;       ///< velocity [m/s]
  std::vector<double> rho;  ///< density [kg/m^3], eq. (3)
  std::vector<double> e;    ///< specific internal energy [J/kg], eq. (5)
  std::vector<double> h;    ///< smoothing length [m]
  std::vector<Tensor> S;    ///< deviatoric stress [Pa], eq. (S2) of physics/strength.hpp (strength runs only)
  // derived by the EOS
  std::vector<double> pressure;     ///< [Pa]
  std::vector<double> sound_speed;  ///< adiabatic sound speed [m/s]
  // time derivatives
  std::vector<Vec> dv_dt;       ///< eq. (4) [m/s^2]
  std::vector<double> drho_dt;  ///< eq. (3) [kg/m^3/s]
  std::vector<double> de_dt;    ///< eq. (5) [W/kg]
  std::vector<double> dh_dt;    ///< smoothing-length rule [m/s]
  std::vector<Tensor> dS_dt;    ///< eq. (S2) [Pa/s]
  // history
  std::vector<double> failed;       ///< 1 once the spall cut-off has failed the particle, else 0
  std::vector<double> spall_clock;  ///< kernel crossing times h/c spent below P_min in a row (physics/spall.hpp)
  // the leapfrog's half-step values, kept here so that a reordering of the
  // table inside a step (at a neighbour-list build) carries them along
  std::vector<Vec> v_half;       ///< [m/s]
  std::vector<double> rho_half;  ///< [kg/m^3]
  std::vector<double> e_half;    ///< [J/kg]
  std::vector<double> h_half;    ///< [m]
  std::vector<Tensor> S_half;    ///< [Pa]
  // constants
  std::vector<double> m;               ///< mass [kg] (per unit depth in 2D)
  std::vector<std::int64_t> material;  ///< index into the deck's materials
  std::vector<std::int64_t> id;        ///< stable particle number from set-up

  /// Whether the table carries the deviatoric stress S (a material has
  /// strength: physics/strength.hpp). Set before the first row is added; off,
  /// the walks skip S, its rate and half step, and their vectors stay empty.
  bool strength = false;

  /// The single declaration of the members above, to a declarer d:
  ///   d.field(info, column)                          one field;
  ///   d.integrated(info, y, rate_info, dy_dt, stage_info, y_half)
  ///                                                  an integrated field, its rate, its half step
  ///                                                  (leapfrog: y_half = y + dt/2 dy_dt, ...);
  ///   d.drifted(info, y, rate)                       an integrated field advanced by dt times a
  ///                                                  half-step field (x += dt v_half).
  /// The order is the order of the snapshot's arrays. Always inlined, so a
  /// walk inside a per-particle loop (images, leapfrog) is the statements
  /// written out, not a call per particle.
  template <class D>
  [[gnu::always_inline]] void declare(D&& d) {
    d.drifted(FieldInfo{"position", "m", Role::integrated, false}, x, v_half);
    d.integrated(FieldInfo{"velocity", "m/s", Role::integrated, true}, v,
                 FieldInfo{"acceleration", "m/s^2", Role::rate, false}, dv_dt,
                 FieldInfo{"velocity_half_step", "m/s", Role::stage, false}, v_half);
    d.integrated(FieldInfo{"density", "kg/m^3", Role::integrated, true, true}, rho,
                 FieldInfo{"density_rate", "kg/m^3/s", Role::rate, false}, drho_dt,
                 FieldInfo{"density_half_step", "kg/m^3", Role::stage, false}, rho_half);
    d.integrated(FieldInfo{"specific_internal_energy", "J/kg", Role::integrated, true}, e,
                 FieldInfo{"energy_rate", "W/kg", Role::rate, false}, de_dt,
                 FieldInfo{"specific_internal_energy_half_step", "J/kg", Role::stage, false}, e_half);
    d.integrated(FieldInfo{"smoothing_length", "m", Role::integrated, true, true}, h,
                 FieldInfo{"smoothing_length_rate", "m/s", Role::rate, false}, dh_dt,
                 FieldInfo{"smoothing_length_half_step", "m", Role::stage, false}, h_half);
    if (strength)
      d.integrated(FieldInfo{"deviatoric_stress", "Pa", Role::integrated, true, false, true}, S,
                   FieldInfo{"deviatoric_stress_rate", "Pa/s", Role::rate, false}, dS_dt,
                   FieldInfo{"deviatoric_stress_half_step", "Pa", Role::stage, false}, S_half);
    d.field(FieldInfo{"pressure", "Pa", Role::derived, true}, pressure);
    d.field(FieldInfo{"sound_speed", "m/s", Role::derived, true}, sound_speed);
    d.field(FieldInfo{"failed", "-", Role::history, true}, failed);
    d.field(FieldInfo{"spall_clock", "-", Role::history, false}, spall_clock);
    d.field(FieldInfo{"mass", "kg", Role::constant, true}, m);
    d.field(FieldInfo{"material", "-", Role::constant, true}, material);
    d.field(FieldInfo{"id", "-", Role::constant, true}, id);
  }

  /// A field added at run time (add_field): any of the table's value types.
  using Column = std::variant<std::vector<double>, std::vector<Vec>, std::vector<Tensor>, std::vector<std::int64_t>>;
  struct AddedField {
    std::string name, unit;
    Role role;
    bool output;
    Column values;
  };
  /// In the order added; a deque, so that the columns add_field returned stay
  /// where they are when more are added.
  std::deque<AddedField> added;

  /// Add a field of T (double, Vec, Tensor or std::int64_t) at run time, one
  /// value per row, zero: a material model's history variable, a test's
  /// dummy. Resize, permute, images, the finiteness check and snapshots take
  /// it as they take the declared fields. Roles derived, history, constant:
  /// an integrated field needs its rate and half step, which are declared.
  template <class T>
  std::vector<T>& add_field(const std::string& name, const std::string& unit, Role role, bool output) {
    if (role == Role::integrated || role == Role::rate || role == Role::stage)
      throw std::invalid_argument("Particles::add_field: '" + name +
                                  "': an added field is derived, history or constant");
    bool taken = false;
    for_each_field([&](const FieldInfo& info, const auto&) { taken = taken || name == info.name; });
    if (taken) throw std::invalid_argument("Particles::add_field: a field '" + name + "' exists");
    added.push_back(AddedField{name, unit, role, output, std::vector<T>(size(), zero_value<T>())});
    return std::get<std::vector<T>>(added.back().values);
  }
  /// The added field `name` (std::out_of_range if there is none).
  template <class T>
  std::vector<T>& field(const std::string& name) {
    for (AddedField& a : added)
      if (a.name == name) return std::get<std::vector<T>>(a.values);
    throw std::out_of_range("Particles::field: no added field '" + name + "'");
  }

  /// Visit every declared field once: f(info, vector&), in `declare`'s order.
  /// All at compile time (no lookup, no indirect call), so it can sit inside
  /// a per-particle loop.
  template <class F>
  [[gnu::always_inline]] void for_each_declared_field(F&& f) {
    declare(EachField<F>{f});
  }
  /// Visit every added field once: f(info, vector&).
  template <class F>
  void for_each_added_field(F&& f) {
    for (AddedField& a : added)
      std::visit(
          [&](auto& column) {
            f(FieldInfo{a.name.c_str(), a.unit.c_str(), a.role, a.output}, column);
          },
          a.values);
  }
  /// Visit every field once, declared then added: f(info, vector&).
  template <class F>
  void for_each_field(F&& f) {
    for_each_declared_field(f);
    for_each_added_field(f);
  }
  /// Visit every integrated field with its rate and half step: f(y, dy_dt, y_half).
  template <class F>
  [[gnu::always_inline]] void for_each_integrated(F&& f) {
    declare(EachIntegrated<F>{f});
  }
  /// Visit every drifted field with the half-step field it is advanced by: f(y, rate).
  template <class F>
  [[gnu::always_inline]] void for_each_drifted(F&& f) {
    declare(EachDrifted<F>{f});
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Particles*>(this)->for_each_field([&](const FieldInfo& info, const auto& field) { f(info, field); });
  }
  template <class F>
  void for_each_declared_field(F&& f) const {
    const_cast<Particles*>(this)->for_each_declared_field(
        [&](const FieldInfo& info, const auto& field) { f(info, field); });
  }

  /// Ghost (image) particles of the boundaries sit after the real ones, at
  /// [real(), size()); they take part in pair terms only. Every per-particle
  /// loop of the integrator, EOS, time step, totals and output runs over
  /// [0, real()).
  std::size_t ghosts = 0;

  std::size_t size() const { return x.size(); }
  std::size_t real() const { return x.size() - ghosts; }

  /// New rows start at zero.
  void resize(std::size_t n) {
    for_each_field([n](const FieldInfo&, auto& field) {
      using T = typename std::remove_reference_t<decltype(field)>::value_type;
      field.resize(n, zero_value<T>());
    });
  }

  /// Append one particle (set-up only); the other fields start at zero (resize).
  void push_back(const Vec& pos, const Vec& vel, double density, double energy, double smoothing_length, double mass,
                 std::int64_t mat) {
    const std::size_t i = size();
    resize(i + 1);
    x[i] = pos;
    v[i] = vel;
    rho[i] = density;
    e[i] = energy;
    h[i] = smoothing_length;
    m[i] = mass;
    material[i] = mat;
    id[i] = static_cast<std::int64_t>(i);
  }

  /// Buffers of permute, one per field type, reused between calls (no
  /// allocation once they have grown).
  struct PermuteScratch {
    std::vector<double> scalars;
    std::vector<Vec> vectors;
    std::vector<Tensor> tensors;
    std::vector<std::int64_t> labels;
    std::vector<double>& of(const std::vector<double>&) { return scalars; }
    std::vector<Vec>& of(const std::vector<Vec>&) { return vectors; }
    std::vector<Tensor>& of(const std::vector<Tensor>&) { return tensors; }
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

 private:
  // The declarers behind the for_each_* walks.
  template <class F>
  struct EachField {
    F& f;
    template <class C>
    [[gnu::always_inline]] void field(const FieldInfo& info, C& column) {
      f(info, column);
    }
    template <class Y, class R>
    [[gnu::always_inline]] void drifted(const FieldInfo& info, Y& y, R&) {
      f(info, y);
    }  // the rate is a field of its own
    template <class Y, class R, class S>
    [[gnu::always_inline]] void integrated(const FieldInfo& info, Y& y, const FieldInfo& rate_info, R& rate,
                                           const FieldInfo& stage_info, S& stage) {
      f(info, y);
      f(rate_info, rate);
      f(stage_info, stage);
    }
  };
  template <class F>
  struct EachIntegrated {
    F& f;
    template <class C>
    void field(const FieldInfo&, C&) {}
    template <class Y, class R>
    void drifted(const FieldInfo&, Y&, R&) {}
    template <class Y, class R, class S>
    void integrated(const FieldInfo&, Y& y, const FieldInfo&, R& rate, const FieldInfo&, S& stage) {
      f(y, rate, stage);
    }
  };
  template <class F>
  struct EachDrifted {
    F& f;
    template <class C>
    void field(const FieldInfo&, C&) {}
    template <class Y, class R>
    void drifted(const FieldInfo&, Y& y, R& rate) {
      f(y, rate);
    }
    template <class Y, class R, class S>
    void integrated(const FieldInfo&, Y&, const FieldInfo&, R&, const FieldInfo&, S&) {}
  };
};

}  // namespace sph::physics
