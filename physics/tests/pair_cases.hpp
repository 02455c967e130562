#pragma once
// The cases every pair-loop test runs over (test_equations.cpp,
// test_density.cpp): each kernel, once per dimension it supports, with each
// kernel symmetrisation for unequal h. To add a kernel, add its instances to
// `Kernels`; the tests pick them up (TEMPLATE_LIST_TEST_CASE over PairCases).
// Catch2 v2 names each instance "<test> - Cases - k", k the index in
// PairCases (kernel-major: k = 2 x the kernel's index + the symmetrisation's);
// the failure messages name the case (PairCase::name).
#include <string>
#include <tuple>
#include <typeinfo>
#include <utility>

#if defined(__has_include)
#if __has_include(<cxxabi.h>)
#include <cxxabi.h>
#include <cstdlib>
#define SPH_TEST_DEMANGLE 1
#endif
#endif

#include "physics/kernel.hpp"
#include "physics/pair_terms.hpp"

namespace sph::test {

/// Every kernel, in every dimension it supports.
using Kernels = std::tuple<physics::CubicSpline<1>, physics::CubicSpline<2>, physics::CubicSpline<3>,
                           physics::WendlandC2<2>, physics::WendlandC2<3>>;
/// Every symmetrisation of W_ij for unequal h.
using Symmetrisations = std::tuple<physics::MeanSmoothingLength, physics::MeanKernel>;

/// The dimension of a kernel K<Dim>.
template <template <int> class K, int D>
constexpr int kernel_dim(const K<D>*) {
  return D;
}

/// A readable name of a type, for test messages.
template <class T>
std::string type_name() {
#ifdef SPH_TEST_DEMANGLE
  int status = 0;
  char* name = abi::__cxa_demangle(typeid(T).name(), nullptr, nullptr, &status);
  std::string out = status == 0 && name ? name : typeid(T).name();
  std::free(name);
  return out;
#else
  return typeid(T).name();
#endif
}

/// One kernel with one symmetrisation.
template <class K, class S>
struct PairCase {
  using Kernel = K;
  using Symmetrisation = S;
  static constexpr int dim = kernel_dim(static_cast<const K*>(nullptr));
  static std::string name() { return type_name<K>() + " with " + type_name<S>(); }
};

template <class K, class Ss>
struct WithEach;
template <class K, class... S>
struct WithEach<K, std::tuple<S...>> {
  using type = std::tuple<PairCase<K, S>...>;
};
template <class Ks, class Ss>
struct Product;
template <class... K, class Ss>
struct Product<std::tuple<K...>, Ss> {
  using type = decltype(std::tuple_cat(std::declval<typename WithEach<K, Ss>::type>()...));
};

/// Kernels x Symmetrisations.
using PairCases = Product<Kernels, Symmetrisations>::type;

}  // namespace sph::test
