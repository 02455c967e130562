#pragma once
// The few operations the pair physics needs beyond + - * /, for double. The
// kernel, viscosity and pressure terms are templates over their number type
// T: T = double in the scalar pair loop, T = a pack of SIMD lanes (one pair
// per lane) in the vectorised one (physics/simd_avx512.hpp, whose overloads
// are found by argument-dependent lookup). A condition is a bool for double
// and a lane mask for a pack; `select` replaces ?: and `any` asks whether a
// condition holds in some lane.
#include <algorithm>
#include <cmath>

namespace sph::physics {

inline constexpr double two_pi = 6.28318530717958647692;

inline double select(bool condition, double if_true, double if_false) { return condition ? if_true : if_false; }
inline bool any(bool condition) { return condition; }
inline double max(double a, double b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }
inline double sqrt(double x) { return std::sqrt(x); }

}  // namespace sph::physics
