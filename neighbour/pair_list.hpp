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
  const std::size_t n = particles();
  col_begin.assign(n + 1, 0);
  for (Index j : partner) ++col_begin[j + 1];
  for (std::size_t j = 0; j < n; ++j) col_begin[j + 1] += col_begin[j];
  col_slot.resize(partner.size());
  col_owner.resize(partner.size());
  std::vector<std::size_t> fill(col_begin.begin(), col_begin.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t s = row_begin[i]; s < row_begin[i + 1]; ++s) {
      const std::size_t at = fill[partner[s]]++;
      col_slot[at] = s;
      col_owner[at] = static_cast<Index>(i);
    }
}

}  // namespace sph::neighbour
