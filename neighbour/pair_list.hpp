#pragma once
// Half pair list in CSR form, the contract between the neighbour finder and the
// pair loops. Each unordered pair {i, j} appears exactly once, as (i, j) with
// i < j, in row i; rows are in ascending i, partners within a row local first
// (below), each part in an order fixed by the builder (the kd-tree's traversal
// order, or ascending j for the brute-force oracle), so the list (and every
// sum taken over it in order) does not depend on the number of threads that
// built it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace sph::neighbour {

struct HalfPairList {
  using Index = std::uint32_t;
  std::vector<std::size_t> row_begin;  ///< n+1 offsets into `partner`
  std::vector<Index> partner;          ///< j of pair slot s (its i is the row)

  /// Blocks: the points fall into fixed blocks of `block` consecutive
  /// indices. Within row i, the partners in i's own block ("local") come
  /// first, in [row_begin[i], local_end[i]); the rest ("remote", always in a
  /// later block, as j > i) follow. A pair loop that gives each block to one
  /// thread can add a local pair's j-side term straight into j; only remote
  /// pairs need a slot of their own. The blocks do not depend on the number of
  /// threads, so neither does any sum taken this way. (The size was measured:
  /// perf/README.md, "Figures behind constants in the code".)
  static constexpr std::size_t block = 2048;
  std::vector<std::size_t> local_end;     ///< n: end of row i's local partners
  std::vector<std::size_t> remote_begin;  ///< n+1: remote slot of row i's first remote pair

  /// Transpose of the remote pairs: for particle j, the remote slots r in
  /// which j is the partner, ascending, in [col_begin[j], col_begin[j+1]) of
  /// `col_slot`; `col_owner` holds the row particle i of each.
  std::vector<std::size_t> col_begin;
  std::vector<std::size_t> col_slot;
  std::vector<Index> col_owner;
  std::vector<std::size_t> count_scratch;  ///< finish_local_first's counts, kept between builds

  std::size_t particles() const { return row_begin.empty() ? 0 : row_begin.size() - 1; }
  std::size_t pairs() const { return partner.size(); }
  std::size_t remote_pairs() const { return remote_begin.empty() ? 0 : remote_begin.back(); }

  /// Thread t's share (of `threads`) of a pair loop over the rows of the n
  /// real particles: the blocks [first_block, last_block), a contiguous run
  /// split where the pairs before a block come nearest to t/threads of all,
  /// and its particles [first, last) for the per-particle phases before and
  /// after the rows (the last share also takes the images, [n, all)). One
  /// thread then writes a block's particle records, rows, accumulators and
  /// sums in every phase, so they stay in its core's cache: with blocks
  /// handed out dynamically they moved between the cores, and each thread ran
  /// its rows 11-23 % slower than alone (perf/README.md). The shares change
  /// only which thread does a block, never a sum.
  struct Share {
    std::size_t first_block, last_block, first, last;
  };
  Share share(int t, int threads, std::size_t n, std::size_t all) const;

  /// After the rows are filled: order each row local-first (keeping the
  /// builder's order within each part), then finish_local_first().
  void finish();
  /// After the rows are filled local-first and local_end is set: number the
  /// remote pairs and transpose them (deterministic counting sort).
  void finish_local_first();
};

inline HalfPairList::Share HalfPairList::share(int t, int threads, std::size_t n, std::size_t all) const {
  if (row_begin.empty()) return {0, 0, 0, t + 1 >= threads ? all : 0};
  const std::size_t blocks = (n + block - 1) / block;
  const auto pairs_before = [&](std::size_t b) { return row_begin[std::min(n, b * block)]; };
  const auto start = [&](int u) -> std::size_t {  // the block boundary nearest to u/threads of the pairs
    if (u <= 0) return 0;
    if (u >= threads) return blocks;
    const std::size_t target = pairs_before(blocks) * static_cast<std::size_t>(u) / static_cast<std::size_t>(threads);
    std::size_t b = 0;
    while (b < blocks && pairs_before(b + 1) <= target) ++b;
    if (b < blocks && target - pairs_before(b) > pairs_before(b + 1) - target) ++b;
    return b;
  };
  Share s;
  s.first_block = start(t), s.last_block = start(t + 1);
  s.first = std::min(n, s.first_block * block);
  s.last = t + 1 >= threads ? all : std::min(n, s.last_block * block);
  return s;
}

inline void HalfPairList::finish() {
  const std::size_t n = particles();
  local_end.resize(n);
#pragma omp parallel
  {
    std::vector<Index> remote;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = i / block;
      std::size_t keep = row_begin[i];
      remote.clear();
      for (std::size_t s = row_begin[i]; s < row_begin[i + 1]; ++s) {
        if (partner[s] / block == b) partner[keep++] = partner[s];
        else remote.push_back(partner[s]);
      }
      std::copy(remote.begin(), remote.end(), partner.begin() + static_cast<std::ptrdiff_t>(keep));
      local_end[i] = keep;
    }
  }
  finish_local_first();
}

inline void HalfPairList::finish_local_first() {
  const std::size_t n = particles();
  const int threads = omp_get_max_threads();
  remote_begin.resize(n + 1);
  remote_begin[0] = 0;
  for (std::size_t i = 0; i < n; ++i) remote_begin[i + 1] = remote_begin[i] + (row_begin[i + 1] - local_end[i]);
  std::vector<std::size_t>& offset = count_scratch;
  offset.assign(static_cast<std::size_t>(threads) * n + 1, 0);
  std::vector<std::size_t> column_total(static_cast<std::size_t>(threads) + 1, 0);
  col_begin.resize(n + 1);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), used = omp_get_num_threads();
    const std::size_t lo = n * t / used, hi = n * (t + 1) / used;
    // Counting sort by partner: thread t counts and then fills the remote
    // slots of its own contiguous block of rows. Column j lists thread 0's
    // slots first, then thread 1's, ..., each ascending, so every column is
    // in ascending slot order whatever the number of threads.
    std::size_t* mine = &offset[static_cast<std::size_t>(t) * n];
    for (std::size_t i = lo; i < hi; ++i)
      for (std::size_t s = local_end[i]; s < row_begin[i + 1]; ++s) ++mine[partner[s]];
#pragma omp barrier
    // exclusive prefix over (column, thread), offset[u][j] = start of thread
    // u's run in column j: each thread sums its own columns [lo, hi), then
    // adds the totals of the columns before them
    std::size_t running = 0;
    for (std::size_t j = lo; j < hi; ++j)
      for (int u = 0; u < used; ++u) running += offset[static_cast<std::size_t>(u) * n + j];
    column_total[t + 1] = running;
#pragma omp barrier
#pragma omp single
    {
      for (int u = 0; u < used; ++u) column_total[u + 1] += column_total[u];
      col_begin[n] = column_total[used];
      col_slot.resize(column_total[used]);
      col_owner.resize(column_total[used]);
    }
    running = column_total[t];
    for (std::size_t j = lo; j < hi; ++j) {
      col_begin[j] = running;
      for (int u = 0; u < used; ++u) {
        std::size_t& c = offset[static_cast<std::size_t>(u) * n + j];
        const std::size_t count = c;
        c = running;
        running += count;
      }
    }
#pragma omp barrier
    for (std::size_t i = lo; i < hi; ++i)
      for (std::size_t s = local_end[i]; s < row_begin[i + 1]; ++s) {
        const std::size_t at = mine[partner[s]]++;
        col_slot[at] = remote_begin[i] + (s - local_end[i]);
        col_owner[at] = static_cast<Index>(i);
      }
  }
}

}  // namespace sph::neighbour
