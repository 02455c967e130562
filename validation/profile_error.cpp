#include "validation/profile_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sph::validation {
namespace {

void require_same_size(const std::vector<double>& x, const std::vector<double>& rho,
                       const std::vector<double>& u, const std::vector<double>& p,
                       const std::vector<double>& e) {
  const std::size_t n = x.size();
  if (rho.size() != n || u.size() != n || p.size() != n || e.size() != n)
    throw std::invalid_argument("profile arrays x, rho, u, p, e must have the same length");
}

std::ofstream open_for_writing(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot open '" + file.string() + "' for writing");
  return out;
}

// Writes the values as one CSV row with %.17g (round-trip exact doubles).
void write_row(std::ofstream& out, std::initializer_list<double> values) {
  char buf[32];
  bool first = true;
  for (double v : values) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    if (!first) out << ',';
    out << buf;
    first = false;
  }
  out << '\n';
}

void finish(std::ofstream& out, const std::filesystem::path& file) {
  out.flush();
  if (!out) throw std::runtime_error("error while writing '" + file.string() + "'");
}

}  // namespace

ProfileErrors l1_errors(const std::vector<double>& x, const std::vector<double>& rho,
                        const std::vector<double>& u, const std::vector<double>& p,
                        const std::vector<double>& e, const ExactRiemann& exact, double t,
                        double xmin, double xmax) {
  require_same_size(x, rho, u, p, e);
  ProfileErrors err{0.0, 0.0, 0.0, 0.0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= xmin && x[i] <= xmax)) continue;
    const ExactSample ex = exact.sample(x[i], t);
    err.rho += std::abs(rho[i] - ex.rho);
    err.u += std::abs(u[i] - ex.u);
    err.p += std::abs(p[i] - ex.p);
    err.e += std::abs(e[i] - ex.e);
    ++err.particles;
  }
  if (err.particles == 0)
    throw std::domain_error("l1_errors: no particle lies in [" + std::to_string(xmin) + ", " +
                            std::to_string(xmax) + "]");
  const double n = static_cast<double>(err.particles);
  err.rho /= n;
  err.u /= n;
  err.p /= n;
  err.e /= n;
  return err;
}

void write_profile_csv(const std::filesystem::path& file, const std::vector<double>& x,
                       const std::vector<double>& rho, const std::vector<double>& u,
                       const std::vector<double>& p, const std::vector<double>& e,
                       const ExactRiemann& exact, double t) {
  require_same_size(x, rho, u, p, e);
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });

  std::ofstream out = open_for_writing(file);
  out << "x,rho,u,p,e,rho_exact,u_exact,p_exact,e_exact\n";
  for (std::size_t i : order) {
    const ExactSample ex = exact.sample(x[i], t);
    write_row(out, {x[i], rho[i], u[i], p[i], e[i], ex.rho, ex.u, ex.p, ex.e});
  }
  finish(out, file);
}

void write_exact_csv(const std::filesystem::path& file, const ExactRiemann& exact, double t,
                     double xmin, double xmax, int samples) {
  if (samples < 2 || !(xmax > xmin))
    throw std::invalid_argument("write_exact_csv: need samples >= 2 and xmax > xmin");
  std::ofstream out = open_for_writing(file);
  out << "x,rho,u,p,e\n";
  for (int k = 0; k < samples; ++k) {
    // Last point pinned to xmax exactly (no round-off overshoot).
    const double x = k == samples - 1 ? xmax : xmin + (xmax - xmin) * k / (samples - 1);
    const ExactSample ex = exact.sample(x, t);
    write_row(out, {x, ex.rho, ex.u, ex.p, ex.e});
  }
  finish(out, file);
}

}  // namespace sph::validation
