// Unit tests for physics/kernel.hpp: the Monaghan–Lattanzio cubic spline, the
// Wendland kernels, and what every kernel of the registry (Kernels) must satisfy.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "physics/kernel.hpp"

using sph::physics::CubicSpline;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Composite Simpson on [a,b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double dx = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * dx);
  return s * dx / 3.0;
}

// Integral of g(r) over [0, 2h], split at the breakpoint r = h so that Simpson
// never straddles a kink of the piecewise polynomial.
template <class F>
double radial_integral(F g, double h, int n = 2000) {
  return simpson(g, 0.0, h, n) + simpson(g, h, 2.0 * h, n);
}

template <int Dim>
double volume_integral(double h) {
  using K = CubicSpline<Dim>;
  if (Dim == 1) {
    // full line [-2h, 2h], breakpoints at -h, 0, h
    auto f = [h](double x) { return K::W(std::fabs(x), h); };
    return simpson(f, -2.0 * h, -h, 2000) + simpson(f, -h, 0.0, 2000) + simpson(f, 0.0, h, 2000) +
           simpson(f, h, 2.0 * h, 2000);
  } else if (Dim == 2) {
    return radial_integral([h](double r) { return 2.0 * kPi * r * K::W(r, h); }, h);
  } else {
    return radial_integral([h](double r) { return 4.0 * kPi * r * r * K::W(r, h); }, h);
  }
}

template <int Dim>
void check_kernel(double h) {
  using K = CubicSpline<Dim>;
  INFO("Dim = " << Dim << ", h = " << h);

  // --- normalisation -------------------------------------------------------
  CHECK(volume_integral<Dim>(h) == Approx(1.0).epsilon(1e-6));

  // --- support, values at known points -----------------------------------
  CHECK(K::support == 2.0);
  double hd = 1.0;
  for (int d = 0; d < Dim; ++d) hd *= h;
  CHECK(K::norm(h) == Approx(K::sigma / hd).epsilon(1e-14));
  CHECK(K::W(0.0, h) == Approx(K::norm(h)).epsilon(1e-14));
  CHECK(K::W(h, h) == Approx(0.25 * K::norm(h)).epsilon(1e-14));
  CHECK(K::dW_dr(h, h) == Approx(-0.75 * K::norm(h) / h).epsilon(1e-14));
  CHECK(K::dW_dr(0.0, h) == 0.0);
  for (double q : {2.0, 2.0 + 1e-12, 2.5, 3.0, 10.0, 1e6}) {
    INFO("q = " << q);
    CHECK(K::W(q * h, h) == 0.0);
    CHECK(K::dW_dr(q * h, h) == 0.0);
    CHECK(K::dW_dr_over_r(q * h, h) == 0.0);
  }
  // just inside the support W > 0 and dW/dr < 0
  CHECK(K::W(1.999 * h, h) > 0.0);
  CHECK(K::dW_dr(1.999 * h, h) < 0.0);

  // --- continuity of W, dW/dr (and d2W/dr2, the spline is C2) at q=1, q=2 ---
  const double eps = 1e-9;
  const double wscale = K::norm(h);
  const double dscale = K::norm(h) / h;
  for (double q0 : {1.0, 2.0}) {
    INFO("q0 = " << q0);
    const double rl = (q0 - eps) * h, rr = (q0 + eps) * h;
    CHECK(std::fabs(K::W(rl, h) - K::W(rr, h)) < 1e-7 * wscale);
    CHECK(std::fabs(K::dW_dr(rl, h) - K::dW_dr(rr, h)) < 1e-7 * dscale);
    // second derivative from one-sided differences of dW/dr
    const double d = 1e-6 * h;
    const double d2l = (K::dW_dr(rl, h) - K::dW_dr(rl - d, h)) / d;
    const double d2r = (K::dW_dr(rr + d, h) - K::dW_dr(rr, h)) / d;
    CHECK(std::fabs(d2l - d2r) < 1e-4 * dscale / h);
  }
  // W -> 0 and dW/dr -> 0 as q -> 2-
  CHECK(std::fabs(K::W((2.0 - eps) * h, h)) < 1e-7 * wscale);
  CHECK(std::fabs(K::dW_dr((2.0 - eps) * h, h)) < 1e-7 * dscale);

  // --- dW/dr against a centred finite difference of W ---------------------
  const double dr = 1e-5 * h;
  for (int i = 1; i < 200; ++i) {
    const double r = (0.01 + 1.98 * i / 200.0) * h;
    if (std::fabs(r / h - 1.0) < 1e-4) continue;
    INFO("r/h = " << r / h);
    const double fd = (K::W(r + dr, h) - K::W(r - dr, h)) / (2.0 * dr);
    const double an = K::dW_dr(r, h);
    CHECK(std::fabs(fd - an) <= 1e-6 * std::fabs(an) + 1e-9 * dscale);
  }

  // --- dW_dr_over_r * r == dW_dr; finite limit at r = 0 -------------------
  for (int i = 1; i < 250; ++i) {
    const double r = 2.0 * h * i / 250.0;
    INFO("r/h = " << r / h);
    CHECK(K::dW_dr_over_r(r, h) * r == Approx(K::dW_dr(r, h)).epsilon(1e-12).margin(1e-14 * dscale));
  }
  const double lim = -3.0 * K::norm(h) / (h * h);
  CHECK(std::isfinite(K::dW_dr_over_r(0.0, h)));
  CHECK(K::dW_dr_over_r(0.0, h) == Approx(lim).epsilon(1e-14));
  CHECK(K::dW_dr_over_r(1e-8 * h, h) == Approx(lim).epsilon(1e-7));
}

}  // namespace

TEST_CASE("cubic spline 1D: normalisation, support, continuity, derivatives", "[kernel]") {
  check_kernel<1>(1.0);
  check_kernel<1>(0.037);
}

TEST_CASE("cubic spline 2D: normalisation, support, continuity, derivatives", "[kernel]") {
  check_kernel<2>(1.0);
  check_kernel<2>(0.037);
}

TEST_CASE("cubic spline 3D: normalisation, support, continuity, derivatives", "[kernel]") {
  check_kernel<3>(1.0);
  check_kernel<3>(0.037);
}

TEST_CASE("cubic spline sigma constants", "[kernel]") {
  CHECK(CubicSpline<1>::sigma == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(CubicSpline<2>::sigma == Approx(10.0 / (7.0 * kPi)).epsilon(1e-15));
  CHECK(CubicSpline<3>::sigma == Approx(1.0 / kPi).epsilon(1e-15));
}

TEST_CASE("cubic spline 2D gradient vector matches finite differences", "[kernel]") {
  using K = CubicSpline<2>;
  std::mt19937 rng(12345);
  for (double h : {1.0, 0.05}) {
    std::uniform_real_distribution<double> u(-2.1 * h, 2.1 * h);
    const double dscale = K::norm(h) / h;
    const double d = 1e-6 * h;
    auto Wxy = [h](double x, double y) { return K::W(std::hypot(x, y), h); };
    int tested = 0;
    while (tested < 300) {
      const double x = u(rng), y = u(rng);
      const double r = std::hypot(x, y);
      if (r < 1e-2 * h || std::fabs(r - h) < 1e-3 * h || std::fabs(r - 2.0 * h) < 1e-3 * h) continue;
      ++tested;
      INFO("h = " << h << " x = " << x << " y = " << y);
      const double f = K::dW_dr_over_r(r, h);
      const double gx = f * x, gy = f * y;
      const double fdx = (Wxy(x + d, y) - Wxy(x - d, y)) / (2.0 * d);
      const double fdy = (Wxy(x, y + d) - Wxy(x, y - d)) / (2.0 * d);
      CHECK(std::fabs(gx - fdx) <= 1e-6 * std::fabs(gx) + 1e-8 * dscale);
      CHECK(std::fabs(gy - fdy) <= 1e-6 * std::fabs(gy) + 1e-8 * dscale);
    }
  }
}

TEST_CASE("cubic spline 1D second moment is h^2/3", "[kernel]") {
  // Derivation: int x^2 W dx = 2 (2/3)/h int_0^{2h} r^2 w(r/h) dr
  //   = (4/3) h^2 [ int_0^1 q^2 (1 - 3/2 q^2 + 3/4 q^3) dq + int_1^2 q^2 (2-q)^3/4 dq ]
  //   = (4/3) h^2 [ 19/120 + 11/120 ] = h^2 / 3.
  // (Equivalently: the M4 B-spline is four convolved boxes of width h, each of
  // variance h^2/12.)  Note: h^2/3, not h^2/2.
  using K = CubicSpline<1>;
  for (double h : {1.0, 0.2}) {
    auto f = [h](double x) { return x * x * K::W(std::fabs(x), h); };
    const double m2 = simpson(f, -2.0 * h, -h, 2000) + simpson(f, -h, 0.0, 2000) +
                      simpson(f, 0.0, h, 2000) + simpson(f, h, 2.0 * h, 2000);
    CHECK(m2 == Approx(h * h / 3.0).epsilon(1e-8));
    // and the first moment vanishes by symmetry
    auto g = [h](double x) { return x * K::W(std::fabs(x), h); };
    const double m1 = simpson(g, -2.0 * h, 2.0 * h, 4000);
    CHECK(std::fabs(m1) < 1e-12 * h);
  }
}

namespace {

template <int Dim>
void check_wendland(double h) {
  using K = sph::physics::WendlandC2<Dim>;
  INFO("Wendland C2, Dim = " << Dim << ", h = " << h);
  const double integral =
      Dim == 2 ? simpson([h](double r) { return 2.0 * kPi * r * K::W(r, h); }, 0.0, 2.0 * h, 4000)
               : simpson([h](double r) { return 4.0 * kPi * r * r * K::W(r, h); }, 0.0, 2.0 * h, 4000);
  CHECK(integral == Approx(1.0).epsilon(1e-8));
  CHECK(K::W(0.0, h) == Approx(K::norm(h)).epsilon(1e-14));
  CHECK(K::W(h, h) == Approx(K::norm(h) * 3.0 / 16.0).epsilon(1e-14));  // (1/2)^4 (1 + 2)
  for (double q : {2.0, 2.5, 1e6}) {
    CHECK(K::W(q * h, h) == 0.0);
    CHECK(K::dW_dr(q * h, h) == 0.0);
    CHECK(K::dW_dr_over_r(q * h, h) == 0.0);
  }
  const double dscale = K::norm(h) / h, dr = 1e-5 * h;
  for (int i = 1; i < 200; ++i) {
    const double r = 2.0 * h * i / 200.0;
    INFO("r/h = " << r / h);
    const double fd = (K::W(r + dr, h) - K::W(r - dr, h)) / (2.0 * dr);
    CHECK(std::fabs(fd - K::dW_dr(r, h)) <= 1e-6 * std::fabs(K::dW_dr(r, h)) + 1e-9 * dscale);
    CHECK(K::dW_dr_over_r(r, h) * r == Approx(K::dW_dr(r, h)).epsilon(1e-12).margin(1e-14 * dscale));
  }
  CHECK(K::dW_dr_over_r(0.0, h) == Approx(-5.0 * K::norm(h) / (h * h)).epsilon(1e-14));
}

}  // namespace

TEST_CASE("Wendland C2 2D and 3D: normalisation, support, derivatives", "[kernel]") {
  check_wendland<2>(1.0);
  check_wendland<2>(0.037);
  check_wendland<3>(1.0);
  check_wendland<3>(0.037);
}

namespace {

/// A kernel with its dimension attached (the kernels themselves are RadialKernel<K, Dim>).
template <class K, int Dim>
struct DimKernel : K {
  static constexpr int dim = Dim;
};

template <int Dim>
double integral_over_space(const std::function<double(double)>& w, double support) {
  // W is a smooth polynomial piece inside the support for the Wendland
  // kernels and piecewise for the spline (breakpoint at r = h = support/2).
  auto g = [&](double r) { return (Dim == 1 ? 2.0 : Dim == 2 ? 2.0 * kPi * r : 4.0 * kPi * r * r) * w(r); };
  return simpson(g, 0.0, 0.5 * support, 4000) + simpson(g, 0.5 * support, support, 4000);
}

/// What every registered kernel must satisfy in every dimension it claims.
template <class K>
void check_registered_kernel(double h) {
  constexpr int dim = K::dim;
  INFO("dimension " << dim << ", h = " << h);
  const double support = K::support * h;
  CHECK(integral_over_space<dim>([&](double r) { return K::W(r, h); }, support) == Approx(1.0).epsilon(1e-8));
  for (double q : {K::support, K::support + 1e-12, 2.5, 1e6}) {
    CHECK(K::W(q * h, h) == 0.0);
    CHECK(K::dW_dr(q * h, h) == 0.0);
    CHECK(K::dW_dr_over_r(q * h, h) == 0.0);
  }
  CHECK(K::W(0.0, h) == Approx(K::norm(h)).epsilon(1e-14));
  // W, dW/dr -> 0 at the edge of the support (no jump in force)
  const double wscale = K::norm(h), dscale = K::norm(h) / h, eps = 1e-6;
  CHECK(std::fabs(K::W((K::support - eps) * h, h)) < 1e-9 * wscale);
  CHECK(std::fabs(K::dW_dr((K::support - eps) * h, h)) < 1e-6 * dscale);
  // dW/dr against a centred difference; W decreasing; (1/r) dW/dr consistent
  const double dr = 1e-5 * h;
  for (int i = 1; i < 200; ++i) {
    const double r = support * i / 200.0;
    INFO("r/h = " << r / h);
    const double fd = (K::W(r + dr, h) - K::W(r - dr, h)) / (2.0 * dr);
    CHECK(std::fabs(fd - K::dW_dr(r, h)) <= 1e-6 * std::fabs(K::dW_dr(r, h)) + 1e-9 * dscale);
    CHECK(K::dW_dr(r, h) < 0.0);
    CHECK(K::dW_dr_over_r(r, h) * r == Approx(K::dW_dr(r, h)).epsilon(1e-12).margin(1e-14 * dscale));
  }
  CHECK(std::isfinite(K::dW_dr_over_r(0.0, h)));
  CHECK(K::dW_dr_over_r(0.0, h) < 0.0);
}

template <int Dim, class Entry>
void check_entry_in() {
  if constexpr (Entry::choice.supports(Dim)) {
    using K = typename Entry::template type<Dim>;
    static_assert(K::support > 0.0);
    check_registered_kernel<DimKernel<K, Dim>>(1.0);
    check_registered_kernel<DimKernel<K, Dim>>(0.037);
  }
}

}  // namespace

TEST_CASE("every registered kernel: unit integral, compact support, smooth edge, consistent derivatives",
          "[kernel][registry]") {
  std::vector<std::string> names;
  sph::physics::for_each_choice<sph::physics::Kernels>([&](auto* tag) {
    using Entry = std::remove_pointer_t<decltype(tag)>;
    INFO("kernel " << Entry::choice.name);
    names.emplace_back(Entry::choice.name);
    CHECK(Entry::choice.dims != 0u);
    check_entry_in<1, Entry>();
    check_entry_in<2, Entry>();
    check_entry_in<3, Entry>();
  });
  REQUIRE(names.size() == sph::physics::Kernels::size);
  std::sort(names.begin(), names.end());
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());  // names are unique
}

TEST_CASE("Wendland C4 2D and 3D: the values of Dehnen & Aly's C4 with support 2h", "[kernel]") {
  auto check = [](auto kernel, double h) {
    using K = decltype(kernel);
    // w(q) = (1 - q/2)^6 (1 + 3q + 35/12 q^2): w(1) = (1/64)(4 + 35/12) = 83/768
    CHECK(K::W(h, h) == Approx(K::norm(h) * 83.0 / 768.0).epsilon(1e-14));
    // (1/q) dw/dq at 0 = -14/3
    CHECK(K::dW_dr_over_r(0.0, h) == Approx(-14.0 / 3.0 * K::norm(h) / (h * h)).epsilon(1e-14));
    // w(q) at q = 0.5 by hand: 0.75^6 (1 + 1.5 + 35/48)
    CHECK(K::W(0.5 * h, h) == Approx(K::norm(h) * std::pow(0.75, 6) * (2.5 + 35.0 / 48.0)).epsilon(1e-14));
  };
  check(sph::physics::WendlandC4<2>{}, 1.0);
  check(sph::physics::WendlandC4<3>{}, 0.037);
  CHECK(sph::physics::WendlandC4<2>::sigma == Approx(9.0 / (4.0 * kPi)).epsilon(1e-15));
  CHECK(sph::physics::WendlandC4<3>::sigma == Approx(495.0 / (256.0 * kPi)).epsilon(1e-15));
}
