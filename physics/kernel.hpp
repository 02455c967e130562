#pragma once
// Monaghan–Lattanzio (1985) cubic B-spline kernel, support 2h (the paper's [22]):
//   W(r,h) = sigma_d / h^d * { 1 - 3/2 q^2 + 3/4 q^3,  0 <= q < 1
//                              1/4 (2 - q)^3,           1 <= q < 2
//                              0,                       q >= 2 },  q = r/h,
// with sigma_1 = 2/3, sigma_2 = 10/(7 pi), sigma_3 = 1/pi, so that the
// integral of W over all space is 1 in each dimension.
#include <algorithm>
#include <cmath>

#include "physics/arithmetic.hpp"
#include "physics/choice.hpp"

namespace sph::physics {

/// x^n for a small positive n known at compile time.
template <int N, class T>
T power(T x) {
  T y = x;
  for (int d = 1; d < N; ++d) y *= x;
  return y;
}

/// sigma_d / h^d, the normalisation of a kernel with support in units of h.
template <int Dim>
double kernel_norm(double sigma, double h) {
  return sigma / power<Dim>(h);
}

/// W, dW/dr and (1/r) dW/dr of a radial kernel from its shape w(q) and
/// (1/q) dw/dq (K::shape, K::shape_gradient), W(r, h) = sigma_d / h^d w(r/h).
template <class K, int Dim>
struct RadialKernel {
  static double norm(double h) { return kernel_norm<Dim>(K::sigma, h); }
  /// W(r, h)
  static double W(double r, double h) { return norm(h) * K::shape(r / h); }
  /// dW/dr (r, h); grad_i W_ij = dW/dr * (x_i - x_j) / r.
  static double dW_dr(double r, double h) { return r * dW_dr_over_r(r, h); }
  /// (1/r) dW/dr = norm(h)/h^2 (1/q) dw/dq, the factor that multiplies
  /// x_i - x_j in grad_i W_ij; finite as r -> 0, so coincident particles are safe.
  static double dW_dr_over_r(double r, double h) {
    const double q = r / h;
    return gradient_factor(q, q >= 1.0 ? 1.0 / q : 0.0, 1.0 / h);
  }
  /// The same from q = r/h, 1/q (read only where q >= 1) and 1/h, without a
  /// division: the form the pair loops use (T: physics/arithmetic.hpp).
  template <class T>
  static T gradient_factor(T q, T inv_q, T inv_h) {
    return K::sigma * power<Dim + 2>(inv_h) * K::shape_gradient(q, inv_q);
  }
};

template <int Dim>
struct CubicSpline : RadialKernel<CubicSpline<Dim>, Dim> {
  static constexpr double support = 2.0;  ///< W = 0 for r >= support * h
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double sigma = Dim == 1 ? 2.0 / 3.0 : Dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;

  // Written with selects, not early returns: no branch beyond the support.
  /// Shape w(q): W(r, h) = norm(h) w(r/h).
  template <class T>
  static T shape(T q) {
    const T s = max(2.0 - q, 0.0);  // 0 beyond the support
    return select(q < 1.0, 1.0 - 1.5 * q * q + 0.75 * q * q * q, 0.25 * s * s * s);
  }
  /// (1/q) dw/dq, so that (1/r) dW/dr = norm(h)/h^2 (1/q) dw/dq. `inv_q` = 1/q
  /// is read only where q >= 1 (the pair loop passes it without a division
  /// of its own); the inner branch is finite at q = 0.
  template <class T>
  static T shape_gradient(T q, T inv_q) {
    const T s = max(2.0 - q, 0.0);
    return select(q < 1.0, -3.0 + 2.25 * q, -0.75 * s * s * inv_q);
  }
};

}  // namespace sph::physics

namespace sph::physics {

/// Wendland C2 kernel (Wendland 1995; Dehnen & Aly, MNRAS 425 (2012) 1068),
/// support 2h like the cubic spline, for Dim = 2, 3:
///   W(r,h) = sigma_d / h^d (1 - q/2)^4 (1 + 2q),  q = r/h < 2,
/// sigma_2 = 7/(4 pi), sigma_3 = 21/(16 pi). Its Fourier transform is positive,
/// so it has no pairing instability at any neighbour number.
template <int Dim>
struct WendlandC2 : RadialKernel<WendlandC2<Dim>, Dim> {
  static_assert(Dim == 2 || Dim == 3, "Wendland C2 is the 2D/3D kernel");
  static constexpr double support = 2.0;
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double sigma = Dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);

  /// Shape w(q) = (1 - q/2)^4 (1 + 2q): W(r, h) = norm(h) w(r/h).
  template <class T>
  static T shape(T q) {
    const T u = max(1.0 - 0.5 * q, 0.0), u2 = u * u;  // 0 beyond the support
    return u2 * u2 * (1.0 + 2.0 * q);
  }
  /// (1/q) dw/dq = -5 (1 - q/2)^3, finite at q = 0 (inv_q unused).
  template <class T>
  static T shape_gradient(T q, T /*inv_q*/) {
    const T u = max(1.0 - 0.5 * q, 0.0);
    return -5.0 * u * u * u;
  }
};

}  // namespace sph::physics

namespace sph::physics {

/// Wendland C4 kernel (Wendland 1995; Dehnen & Aly, MNRAS 425 (2012) 1068,
/// Table 1 with compact support H = 2h, u = r/H = q/2), for Dim = 2, 3:
///   W(r,h) = sigma_d / h^d (1 - q/2)^6 (1 + 3q + 35/12 q^2),  q = r/h < 2,
/// sigma_2 = 9/(4 pi), sigma_3 = 495/(256 pi) (Dehnen & Aly's 9/pi and
/// 495/(32 pi) over 2^d). Smoother than C2 (C4 at the origin and the edge),
/// positive Fourier transform (no pairing instability); its larger core wants
/// more neighbours (Dehnen & Aly: h about 1.2-1.3 times the C2 value).
template <int Dim>
struct WendlandC4 : RadialKernel<WendlandC4<Dim>, Dim> {
  static_assert(Dim == 2 || Dim == 3, "Wendland C4 is the 2D/3D kernel");
  static constexpr double support = 2.0;
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double sigma = Dim == 2 ? 9.0 / (4.0 * pi) : 495.0 / (256.0 * pi);

  /// Shape w(q) = (1 - q/2)^6 (1 + 3q + 35/12 q^2): W(r, h) = norm(h) w(r/h).
  template <class T>
  static T shape(T q) {
    const T u = max(1.0 - 0.5 * q, 0.0), u2 = u * u;  // 0 beyond the support
    return u2 * u2 * u2 * (1.0 + q * (3.0 + (35.0 / 12.0) * q));
  }
  /// (1/q) dw/dq = -(14/3) (1 - q/2)^5 (1 + 5q/2), finite at q = 0 (inv_q unused).
  template <class T>
  static T shape_gradient(T q, T /*inv_q*/) {
    const T u = max(1.0 - 0.5 * q, 0.0), u2 = u * u;
    return (-14.0 / 3.0) * (u2 * u2 * u) * (1.0 + 2.5 * q);
  }
};

// The kernel family of the registry (src/registry.hpp): one entry per kernel,
// with the deck's name, a line of description and the dimensions it has.
struct CubicSplineKernel {
  static constexpr Choice choice{"cubic_spline", "Monaghan & Lattanzio (1985) cubic B-spline, the paper's [22]",
                                 all_dimensions};
  template <int Dim>
  using type = CubicSpline<Dim>;
};
struct WendlandC2Kernel {
  static constexpr Choice choice{"wendland_c2", "Wendland C2 (Dehnen & Aly 2012): no pairing instability",
                                 dimensions(2, 3)};
  template <int Dim>
  using type = WendlandC2<Dim>;
};
struct WendlandC4Kernel {
  static constexpr Choice choice{"wendland_c4",
                                 "Wendland C4 (Dehnen & Aly 2012): smoother than C2, no pairing instability; "
                                 "wants h ~ 1.25 times the C2 value",
                                 dimensions(2, 3)};
  template <int Dim>
  using type = WendlandC4<Dim>;
};

/// Every kernel a deck can name (numerics.kernel); the first is the default.
using Kernels = TypeList<CubicSplineKernel, WendlandC2Kernel, WendlandC4Kernel>;

}  // namespace sph::physics
