#pragma once
// Half pair list in CSR form, the contract between the neighbour finder and the
// pair loops. Each unordered pair {i, j} appears exactly once, as (i, j) with
// i < j, in row i; rows are in ascending i, partners within a row in an order
// fixed by the builder (the kd-tree's traversal order, or ascending j for the
// brute-force oracle), so the list (and every sum taken over it in order) does
// not depend on the number of threads that built it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace sph::neighbour {

struct HalfPairList {
  using Index = std::uint32_t;
  std::vector<std::size_t> row_begin;  ///< n+1 offsets into `partner`
  std::vector<Index> partner;          ///< j of pair slot s (its i is the row)

  /// Transpose: for particle j, the slots s in which j is the partner,
  /// ascending, in [col_begin[j], col_begin[j+1]) of `col_slot`; `col_owner`
  /// holds the row particle i of each such slot.
  std::vector<std::size_t> col_begin;
  std::vector<std::size_t> col_slot;
  std::vector<Index> col_owner;

  std::size_t particles() const { return row_begin.empty() ? 0 : row_begin.size() - 1; }
  std::size_t pairs() const { return partner.size(); }

  /// Fill the transpose from the rows (deterministic counting sort).
  void build_transpose();
};

inline void HalfPairList::build_transpose() {
  // Counting sort by partner, in parallel: thread t counts and then fills the
  // slots of its own contiguous block of rows. Column j lists thread 0's
  // slots first, then thread 1's, ..., each ascending, so every column is in
  // ascending slot order whatever the number of threads.
  const std::size_t n = particles();
  const int threads = omp_get_max_threads();
  std::vector<std::size_t> offset(static_cast<std::size_t>(threads) * n + 1, 0);
  col_begin.assign(n + 1, 0);
  col_slot.resize(partner.size());
  col_owner.resize(partner.size());
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), used = omp_get_num_threads();
    const std::size_t lo = n * t / used, hi = n * (t + 1) / used;
    std::size_t* mine = &offset[static_cast<std::size_t>(t) * n];
    for (std::size_t s = row_begin[lo]; s < row_begin[hi]; ++s) ++mine[partner[s]];
#pragma omp barrier
#pragma omp single
    {
      // exclusive prefix over (column, thread): offset[t][j] = start of thread t's run in column j
      std::size_t running = 0;
      for (std::size_t j = 0; j < n; ++j) {
        col_begin[j] = running;
        for (int u = 0; u < used; ++u) {
          std::size_t& c = offset[static_cast<std::size_t>(u) * n + j];
          const std::size_t count = c;
          c = running;
          running += count;
        }
      }
      col_begin[n] = running;
    }
    for (std::size_t i = lo; i < hi; ++i)
      for (std::size_t s = row_begin[i]; s < row_begin[i + 1]; ++s) {
        const std::size_t at = mine[partner[s]]++;
        col_slot[at] = s;
        col_owner[at] = static_cast<Index>(i);
      }
  }
}

}  // namespace sph::neighbour
