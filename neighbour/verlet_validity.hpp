#pragma once
// When a Verlet (skin) list is still exact: the displacement rules. A list
// built at positions X with radius R = cutoff_build + skin (the builder:
// neighbour/verlet_list.hpp) holds every pair closer than R at X.
//
// Exactness rule: a pair absent from the list was at least R apart at build
// time, and is now at least R - |D_i - D_j| apart, D being the displacements
// since then. The list is complete for cutoff_now if every absent pair is
// still >= cutoff_now apart. Two bounds, either suffices:
//  (a) global: |D_i - D_j| <= d1 + d2, the two largest displacements;
//  (b) grouped: the points are binned at build time into coarse spatial cells
//      ("groups", edge `group_edge` x R). For a pair of groups (g, g') the
//      pair's points are at least the distance between the groups' current
//      bounding boxes apart, and |D_i - D_j| is at most the largest norm over
//      the box difference [Dmin_g - Dmax_g', Dmax_g - Dmin_g']. The group pair
//      is safe if either the boxes are >= cutoff apart or R - that bound >=
//      cutoff. (b) sees that a body in bulk translation (the projectile
//      before and during impact) has no relative displacement within itself,
//      where (a) charges it twice its full displacement. With
//      set_bounded_displacement (boundary images), (b) also needs d1 <= skin.
// Geometry only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <omp.h>

#include "neighbour/parallel_sort.hpp"
#include "neighbour/spatial_order.hpp"

namespace sph::neighbour {

template <int Dim>
class VerletValidity {
 public:
  using Index = std::uint32_t;

  /// Also require every displacement to stay below the skin (less any growth
  /// of the cutoff): see VerletList::set_bounded_displacement.
  void set_bounded_displacement(bool on) { bounded_displacement_ = on; }

  /// A list was built at the n positions `x` (Dim interleaved doubles each)
  /// with radius R = `radius`: keep the positions and bin them into groups.
  void record_build(const double* x, std::size_t n, double radius) {
    built_n_ = n;
    radius_ = radius;
    x_built_.assign(x, x + Dim * n);
    assign_groups(n, radius);
  }

  /// Whether the list of the last record_build is complete for `cutoff` at
  /// positions `x` (never before the first build, nor for another n).
  bool valid_for(const double* x, std::size_t n, double cutoff) const {
    return n == built_n_ && still_valid(x, n, cutoff);
  }

  /// The positions of the last build (Dim interleaved doubles per point).
  const double* built_positions() const { return x_built_.data(); }
  /// R of the last build (0 before the first).
  double radius() const { return radius_; }
  /// The point count of the last build (none before the first).
  std::size_t built_count() const { return built_n_ == static_cast<std::size_t>(-1) ? 0 : built_n_; }

  /// Edge of the grouping cells of rule (b), in units of the list radius R.
  /// Cu/Al impact to 6.4 us (1505 cycles): rule (a) alone 750 builds; (b)
  /// with edge 2: 174, edge 1: 132, edge 0.5: 114 (but 4x the groups to check).
  static constexpr double group_edge = 1.0;
  std::size_t groups() const { return groups_; }

 private:
  bool still_valid(const double* x, std::size_t n, double cutoff) const;
  void assign_groups(std::size_t n, double radius);
  bool groups_valid(double cutoff, double d1) const;
  /// Rule (b)'s group pairs of the last build (near_*), made at its first use.
  void find_near_groups() const;
  /// The group of cell key k, or no_group for an empty cell.
  std::size_t group_of_cell(std::uint64_t k) const {
    if (!cell_group_.empty()) return cell_group_[k] == static_cast<Index>(no_group) ? no_group : cell_group_[k];
    const auto it = std::lower_bound(group_key_.begin(), group_key_.end(), k);
    return it != group_key_.end() && *it == k ? static_cast<std::size_t>(it - group_key_.begin()) : no_group;
  }

  bool bounded_displacement_ = false;
  double radius_ = 0.0;
  std::size_t built_n_ = static_cast<std::size_t>(-1);
  std::vector<double> x_built_;
  // rule (b): group of each point at build time, and per (thread, group) the
  // bounds [Dmin, Dmax, xmin, xmax] (Dim each) filled by still_valid
  std::vector<Index> group_;
  std::size_t groups_ = 0;
  std::vector<std::uint64_t> keys_, group_key_;  ///< per point; per group, ascending
  /// cell key -> group, when the grid has at most dense_cells_max cells (else
  /// a binary search in group_key_): the validity check looks up to 11^Dim
  /// cells per group every cycle
  std::vector<Index> cell_group_;
  static constexpr std::uint64_t dense_cells_max = std::uint64_t{1} << 22;
  static constexpr std::size_t no_group = static_cast<std::size_t>(-1);
  double group_cell_ = 0.0;              ///< cell edge
  std::uint64_t group_cells_[Dim] = {};  ///< cells per axis
  mutable std::vector<double> bounds_;
  static constexpr int stride = 4 * Dim;
  /// The farthest cells rule (b) looks at, in cells along each axis (groups_valid: span < 5).
  static constexpr long max_reach = 4;
  /// Per group g, in [near_begin_[g], near_begin_[g + 1]): the groups g' whose
  /// cells are at most max_reach cells away along every axis, with key(g') >=
  /// key(g), and that distance (the largest of the axes' |offset|), ascending.
  mutable std::vector<std::size_t> near_begin_;
  mutable std::vector<Index> near_group_;
  mutable std::vector<std::uint8_t> near_reach_;
  mutable bool near_found_ = false;
};

template <int Dim>
bool VerletValidity<Dim>::still_valid(const double* x, std::size_t n, double cutoff) const {
  // Two largest displacements since the build, and each group's bounds; max
  // and min are order-independent, so the decision does not depend on the
  // thread count.
  const int threads = omp_get_max_threads();
  const double inf = std::numeric_limits<double>::infinity();
  bounds_.resize(static_cast<std::size_t>(threads + 1) * groups_ * stride);
  double d1 = 0.0, d2 = 0.0;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    double* mine = &bounds_[static_cast<std::size_t>(t + 1) * groups_ * stride];
    for (std::size_t g = 0; g < groups_; ++g)
      for (int a = 0; a < Dim; ++a) {
        mine[g * stride + a] = mine[g * stride + 2 * Dim + a] = inf;         // minima
        mine[g * stride + Dim + a] = mine[g * stride + 3 * Dim + a] = -inf;  // maxima
      }
    double t1 = 0.0, t2 = 0.0;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      double* b = mine + group_[i] * stride;
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double xa = x[Dim * i + a], d = xa - x_built_[Dim * i + a];
        r2 += d * d;
        b[a] = std::min(b[a], d);
        b[Dim + a] = std::max(b[Dim + a], d);
        b[2 * Dim + a] = std::min(b[2 * Dim + a], xa);
        b[3 * Dim + a] = std::max(b[3 * Dim + a], xa);
      }
      const double d = std::sqrt(r2);
      if (d > t1) {
        t2 = t1;
        t1 = d;
      } else if (d > t2) t2 = d;
    }
#pragma omp critical(sph_verlet_max)
    {
      for (double t : {t1, t2}) {
        if (t > d1) {
          d2 = d1;
          d1 = t;
        } else if (t > d2) d2 = t;
      }
    }
  }
  if (cutoff <= radius_ - d1 - d2) return true;  // rule (a)
  // Points derived from others at build time (boundary images) stay complete
  // only while no point has moved more than the skin (less a growth of cutoff).
  if (bounded_displacement_ && cutoff > radius_ - d1) return false;
  // merge the threads' bounds into slot 0 (min/max: order-independent)
  double* all = bounds_.data();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t k = 0; k < groups_ * stride; ++k) {
    const bool is_min = (k % stride) / Dim % 2 == 0;
    double v = is_min ? inf : -inf;
    for (int t = 0; t < threads; ++t) {
      const double w = all[static_cast<std::size_t>(t + 1) * groups_ * stride + k];
      v = is_min ? std::min(v, w) : std::max(v, w);
    }
    all[k] = v;
  }
  return groups_valid(cutoff, d1);
}

template <int Dim>
bool VerletValidity<Dim>::groups_valid(double cutoff, double d1) const {
  // Rule (b). A relative margin of 1e-12 R covers the rounding of the bounds.
  const double radius = radius_;
  const double allowed = radius * (1.0 - 1e-12) - cutoff;  // largest admissible |D_i - D_j|
  if (allowed < 0.0) return false;
  const double allowed_sq = allowed * allowed, cutoff_sq = cutoff * cutoff * (1.0 + 1e-12);
  const double* b = bounds_.data();
  // Only groups whose build cells are within cutoff + 2 d1 can now have
  // points closer than cutoff: look at cells up to `reach` cells away.
  const double span = (cutoff + 2.0 * d1) / group_cell_ + 1.0 + 1e-9;
  // A body in bulk motion keeps rule (b) valid while d1 grows; past a few
  // cells the check costs (2 reach + 1)^Dim cells per group, more than a
  // rebuild saves, so rebuild instead.
  if (!(span < 5.0)) return false;
  const long reach = static_cast<long>(span);
  if (!near_found_) find_near_groups();
  // Every group pair is checked; the answer (all pairs safe) does not depend
  // on which thread finds a failure first.
  bool valid = true;
#pragma omp parallel for schedule(dynamic, 64) reduction(&& : valid)
  for (std::size_t g = 0; g < groups_; ++g) {
    if (!valid) continue;  // this thread already found an unsafe pair
    const double* p = b + g * stride;
    for (std::size_t e = near_begin_[g]; e < near_begin_[g + 1] && near_reach_[e] <= reach; ++e) {
      const double* q = b + near_group_[e] * stride;
      double gap_sq = 0.0, approach_sq = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double gap = std::max({0.0, q[2 * Dim + a] - p[3 * Dim + a], p[2 * Dim + a] - q[3 * Dim + a]});
        gap_sq += gap * gap;
        const double rel = std::max(std::abs(p[a] - q[Dim + a]), std::abs(p[Dim + a] - q[a]));
        approach_sq += rel * rel;
      }
      if (gap_sq < cutoff_sq && approach_sq > allowed_sq) {
        valid = false;
        break;
      }
    }
  }
  return valid;
}

template <int Dim>
void VerletValidity<Dim>::find_near_groups() const {
  // the offsets of a cube of max_reach cells, nearest first, with their distance d
  std::vector<std::array<long, Dim>> offsets;
  std::vector<std::uint8_t> offset_reach;
  for (long d = 0; d <= max_reach; ++d) {
    std::array<long, Dim> o;
    o.fill(-d);
    while (true) {
      long chebyshev = 0;
      for (int a = 0; a < Dim; ++a) chebyshev = std::max(chebyshev, std::abs(o[a]));
      if (chebyshev == d) offsets.push_back(o), offset_reach.push_back(static_cast<std::uint8_t>(d));
      int a = 0;  // next offset vector
      while (a < Dim && o[a] == d) o[a++] = -d;
      if (a == Dim) break;
      ++o[a];
    }
  }
  std::vector<std::size_t> count(groups_ + 1, 0);
  near_begin_.assign(groups_ + 1, 0);
  // twice: count, then fill (each group's entries in the offsets' order)
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t g = 0; g < groups_; ++g) near_begin_[g + 1] = near_begin_[g] + count[g];
      near_group_.resize(near_begin_[groups_]);
      near_reach_.resize(near_begin_[groups_]);
    }
#pragma omp parallel for schedule(static)
    for (std::size_t g = 0; g < groups_; ++g) {
      long cell[Dim];
      std::uint64_t key = group_key_[g];
      for (int a = 0; a < Dim; ++a) cell[a] = static_cast<long>(key % group_cells_[a]), key /= group_cells_[a];
      std::size_t at = near_begin_[g], found = 0;
      for (std::size_t f = 0; f < offsets.size(); ++f) {
        bool inside = true;
        std::uint64_t k = 0;
        for (int a = Dim - 1; a >= 0; --a) {
          const long c = cell[a] + offsets[f][a];
          inside = inside && c >= 0 && c < static_cast<long>(group_cells_[a]);
          k = k * group_cells_[a] + static_cast<std::uint64_t>(c);
        }
        if (!inside || k < group_key_[g]) continue;
        const std::size_t other = group_of_cell(k);
        if (other == no_group) continue;
        if (pass == 1) {
          near_group_[at] = static_cast<Index>(other);
          near_reach_[at] = offset_reach[f];
          ++at;
        }
        ++found;
      }
      if (pass == 0) count[g] = found;
    }
  }
  near_found_ = true;
}

template <int Dim>
void VerletValidity<Dim>::assign_groups(std::size_t n, double radius) {
  near_found_ = false;  // find_near_groups at the first use of rule (b)
  // Cells of edge group_edge * R over the build positions' bounding box; each
  // occupied cell is one group, numbered in ascending cell key.
  double lo[Dim], hi[Dim];
  bounding_box<Dim>(x_built_.data(), 0, n, lo, hi);
  const double edge = group_edge * radius;
  group_cell_ = edge;
  std::uint64_t* cells = group_cells_;
  for (int a = 0; a < Dim; ++a) cells[a] = edge > 0.0 ? static_cast<std::uint64_t>((hi[a] - lo[a]) / edge) + 1 : 1;
  keys_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t key = 0;
    for (int a = Dim - 1; a >= 0; --a) {
      const std::uint64_t c = edge > 0.0 ? std::min(cells[a] - 1,
                                                    static_cast<std::uint64_t>((x_built_[Dim * i + a] - lo[a]) / edge))
                                         : 0;
      key = key * cells[a] + c;
    }
    keys_[i] = key;
  }
  std::uint64_t total = 1;
  for (int a = 0; a < Dim; ++a) total = total > dense_cells_max / cells[a] ? dense_cells_max + 1 : total * cells[a];
  const bool dense = total <= dense_cells_max;
  const auto empty = static_cast<Index>(no_group);
  group_key_.clear();
  if (dense && total <= 8 * n) {
    // a table cell -> group: mark the occupied cells, then number them in
    // ascending key (no sort)
    const Index occupied = empty - 1;
    cell_group_.assign(total, empty);
    for (std::size_t i = 0; i < n; ++i) cell_group_[keys_[i]] = occupied;
    for (std::uint64_t k = 0; k < total; ++k)
      if (cell_group_[k] == occupied) {
        cell_group_[k] = static_cast<Index>(group_key_.size());
        group_key_.push_back(k);
      }
  } else {
    // sparse: the occupied keys sorted, and the table (if any) from them
    group_key_ = keys_;
    // on all threads (parallel_sort.hpp). Equal keys are equal integers,
    // indistinguishable, and unique() keeps one of each: the same result on
    // any thread count.
    parallel_sort(group_key_.begin(), group_key_.end());
    group_key_.erase(std::unique(group_key_.begin(), group_key_.end()), group_key_.end());
    cell_group_.clear();
    if (dense) {
      cell_group_.assign(total, empty);
      for (std::size_t g = 0; g < group_key_.size(); ++g) cell_group_[group_key_[g]] = static_cast<Index>(g);
    }
  }
  groups_ = group_key_.size();
  group_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) group_[i] = static_cast<Index>(group_of_cell(keys_[i]));
}

}  // namespace sph::neighbour
