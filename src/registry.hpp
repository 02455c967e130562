#pragma once
// The registry: one family per kind of choice a deck makes, each entry a name,
// a one-line description and the dimensions it supports. The entries are read
// off the policy types themselves (each has `static constexpr physics::Choice
// choice`; physics/choice.hpp), so a new kernel, form, EOS, rule or wall type
// appears here, in the deck's allowed values and errors, and in `sph keys`
// by its own declaration. The deck (src/deck.cpp) asks a family for the
// allowed values in a dimension; the engine (src/simulation.cpp) resolves the
// names once at set-up (physics::make_rate_evaluator, choice_index).
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "physics/choice.hpp"

namespace sph::driver {

/// The dimensions of a Choice's bit set (physics/choice.hpp): "1D/2D/3D", "2D/3D".
std::string dimensions_text(unsigned dims);

struct ChoiceFamily {
  std::string_view key;                  ///< the deck key that names a choice of this family ("numerics.kernel")
  std::vector<physics::Choice> entries;  ///< in registration order; the first is the default

  /// The entry of that name, or nullptr.
  const physics::Choice* find(std::string_view name) const;
  /// Index of the entry of that name (entries.size() if none).
  std::size_t index(std::string_view name) const;
  /// "a, b or c": the names allowed in `dim` dimensions (0: in any).
  std::string allowed(int dim = 0) const;
  /// One line per entry for `sph keys`: "name (1D/2D/3D): description".
  std::string describe(const std::string& indent) const;
};

/// The entries of a type list or variant (physics/choice.hpp), in order.
template <class List>
std::vector<physics::Choice> choices_of() {
  std::vector<physics::Choice> out;
  physics::for_each_choice<List>([&](auto* tag) { out.push_back(std::remove_pointer_t<decltype(tag)>::choice); });
  return out;
}

const ChoiceFamily& kernels();
const ChoiceFamily& pressure_forms();
const ChoiceFamily& symmetrisations();
const ChoiceFamily& equations_of_state();
const ChoiceFamily& smoothing_length_rules();
const ChoiceFamily& density_modes();
const ChoiceFamily& schemes();
const ChoiceFamily& geometries();
const ChoiceFamily& boundary_types();
const ChoiceFamily& block_shapes();
const ChoiceFamily& block_lattices();
const ChoiceFamily& perturbations();
const ChoiceFamily& spall_models();
const ChoiceFamily& strength_models();
const ChoiceFamily& damage_models();
const ChoiceFamily& velocity_gradients();
const ChoiceFamily& artificial_stress_forms();

/// Every family, in the order `sph keys` lists them.
const std::vector<const ChoiceFamily*>& families();

}  // namespace sph::driver
