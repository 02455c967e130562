#pragma once
// Verlet (skin) list built from the kd-tree: the half pair list holds every
// pair closer than cutoff + skin at build time, and is rebuilt only when the
// particles may have moved enough for a pair closer than the current cutoff to
// be missing from it.
//
// Exactness rule: a pair absent from the list was at least R = cutoff_build +
// skin apart at build time. If d1 >= d2 are the two largest displacements since
// then, no pair has come closer than R - d1 - d2. The list is therefore
// complete for any cutoff_now <= R - d1 - d2, and is rebuilt otherwise.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <omp.h>

#include "neighbour/kdtree.hpp"
#include "neighbour/pair_list.hpp"

namespace sph::neighbour {

template <int Dim>
class VerletList {
 public:
  using Index = HalfPairList::Index;

  /// `skin` is an absolute length added to the cutoff at each build.
  explicit VerletList(double skin = 0.0) : skin_(skin) {}

  void set_skin(double skin) { skin_ = skin; }
  double skin() const { return skin_; }

  /// Make the list complete for pairs closer than `cutoff` among the n points
  /// `x` (Dim interleaved doubles each). Returns true when it was rebuilt.
  bool update(const double* x, std::size_t n, double cutoff) {
    if (valid_for(x, n, cutoff)) return false;
    rebuild(x, n, cutoff);
    return true;
  }

  /// Whether the current list is complete for `cutoff` at positions `x`.
  bool valid_for(const double* x, std::size_t n, double cutoff) const {
    return n == built_n_ && still_valid(x, n, cutoff);
  }

  /// Unconditional rebuild (e.g. after particles were reordered).
  void rebuild(const double* x, std::size_t n, double cutoff);

  const HalfPairList& pairs() const { return list_; }
  double list_radius() const { return cutoff_built_ + skin_; }
  std::size_t builds() const { return builds_; }

 private:
  bool still_valid(const double* x, std::size_t n, double cutoff) const;

  double skin_;
  double cutoff_built_ = 0.0;
  std::size_t built_n_ = static_cast<std::size_t>(-1);
  std::size_t builds_ = 0;
  std::vector<double> x_built_;
  KdTree<Dim> tree_;
  HalfPairList list_;
  std::vector<std::vector<Index>> partners_;                   ///< per-thread rows being built
  std::vector<std::vector<std::pair<Index, double>>> found_;   ///< per-thread query results
};

template <int Dim>
bool VerletList<Dim>::still_valid(const double* x, std::size_t n, double cutoff) const {
  // Two largest displacements since the build; max is order-independent, so
  // the decision does not depend on the thread count.
  double d1 = 0.0, d2 = 0.0;
#pragma omp parallel
  {
    double t1 = 0.0, t2 = 0.0;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = x[Dim * i + a] - x_built_[Dim * i + a];
        r2 += d * d;
      }
      const double d = std::sqrt(r2);
      if (d > t1) { t2 = t1; t1 = d; }
      else if (d > t2) t2 = d;
    }
#pragma omp critical(sph_verlet_max)
    {
      for (double t : {t1, t2}) {
        if (t > d1) { d2 = d1; d1 = t; }
        else if (t > d2) d2 = t;
      }
    }
  }
  return cutoff <= cutoff_built_ + skin_ - d1 - d2;
}

template <int Dim>
void VerletList<Dim>::rebuild(const double* x, std::size_t n, double cutoff) {
  ++builds_;
  built_n_ = n;
  cutoff_built_ = cutoff;
  x_built_.assign(x, x + Dim * n);
  tree_.build(x_built_.data(), n);
  const double radius = cutoff + skin_;
  const double radius_sq = radius * radius;

  list_.row_begin.assign(n + 1, 0);
  const int threads = omp_get_max_threads();
  // Static schedule hands each thread one contiguous block of rows, in thread
  // order, so concatenating the per-thread buffers gives rows in ascending i.
  // Per-thread buffers live across builds: regrowing them every build costs
  // page faults that serialise the threads.
  if (partners_.size() != static_cast<std::size_t>(threads)) {
    partners_.assign(threads, {});
    found_.assign(threads, {});
  }
  auto& partners = partners_;
#pragma omp parallel num_threads(threads)
  {
    auto& mine = partners[omp_get_thread_num()];
    mine.clear();
    auto& found = found_[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      tree_.within(&x_built_[Dim * i], radius_sq, found);
      // Partners in the tree's traversal order: that order depends only on the
      // tree and the query point, never on the thread count, so no sort.
      std::size_t count = 0;
      for (const auto& [j, r2] : found)
        if (j > i) mine.push_back(j), ++count;
      list_.row_begin[i + 1] = count;
    }
  }
  for (std::size_t i = 0; i < n; ++i) list_.row_begin[i + 1] += list_.row_begin[i];
  list_.partner.clear();
  list_.partner.reserve(list_.row_begin[n]);
  for (const auto& part : partners) list_.partner.insert(list_.partner.end(), part.begin(), part.end());
  list_.build_transpose();
}

}  // namespace sph::neighbour
