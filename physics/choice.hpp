#pragma once
// What every registered choice says of itself: a name (the deck's word), a
// one-line description and the dimensions it supports. Each policy type of a
// family carries one as `static constexpr Choice choice`; the families are
// type lists (physics/choices.hpp for the compile-time policies of the pair
// loop, std::variant alternatives for the run-time ones), so the deck's allowed
// values, `sph keys`, the dispatch and the instantiations all come from one
// list (src/registry.hpp). Knows nothing else.
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace sph::physics {

/// Bit d-1 set: the choice works in d dimensions.
constexpr unsigned dimensions(int a, int b = 0, int c = 0) {
  return (a ? 1u << (a - 1) : 0u) | (b ? 1u << (b - 1) : 0u) | (c ? 1u << (c - 1) : 0u);
}
constexpr unsigned all_dimensions = dimensions(1, 2, 3);

struct Choice {
  std::string_view name;         ///< the deck's word
  std::string_view description;  ///< one line, for `sph keys` and error messages
  unsigned dims = all_dimensions;

  constexpr bool supports(int dim) const { return dim >= 1 && dim <= 3 && (dims >> (dim - 1)) & 1u; }
};

/// A family of choices as a list of types, each with `static constexpr Choice choice`.
template <class... T>
struct TypeList {
  static constexpr std::size_t size = sizeof...(T);
};

template <class List>
struct ListOf;
template <class... T>
struct ListOf<std::variant<T...>> {
  using type = TypeList<T...>;
};
template <class... T>
struct ListOf<TypeList<T...>> {
  using type = TypeList<T...>;
};

namespace detail {
template <class F, class... T>
constexpr void for_each_in(TypeList<T...>*, F& f) {
  (f(static_cast<T*>(nullptr)), ...);
}
}  // namespace detail

/// f(static_cast<T*>(nullptr)) for every T of the list (a variant's
/// alternatives or a TypeList), in order; f takes `auto* tag`.
template <class List, class F>
constexpr void for_each_choice(F&& f) {
  detail::for_each_in(static_cast<typename ListOf<List>::type*>(nullptr), f);
}

/// f(tag) for the T of the list whose choice.name is `name`; false if none is.
template <class List, class F>
bool dispatch_choice(std::string_view name, F&& f) {
  bool found = false;
  for_each_choice<List>([&](auto* tag) {
    using T = std::remove_pointer_t<decltype(tag)>;
    if (!found && T::choice.name == name) {
      found = true;
      f(tag);
    }
  });
  return found;
}

/// dispatch_choice for a name the deck has already checked against the
/// registry: one that no type of the list has is a defect, not bad input.
template <class List, class F>
void dispatch_registered(const std::string& name, F&& f) {
  if (!dispatch_choice<List>(name, std::forward<F>(f)))
    throw std::logic_error("'" + name + "' is not registered (the deck should have refused it)");
}

}  // namespace sph::physics
