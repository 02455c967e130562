#pragma once
// The atomic-free symmetric accumulation of physics/equations.hpp, as one
// generic routine for pair loops that are not the hot loop of the Cu/Al
// impact (the grad-h scheme, physics/gradh.hpp). Each pair (i < j) of the
// half list is evaluated once by the thread that owns i's block; j's terms go
// straight into j when j is in the same block, else into the pair's slot,
// which phase 2 adds in ascending slot order from the transposed list. So the
// sums are bitwise the same for any thread count. (PairRates and
// SummationDensity keep their hand-written copy: a lambda row there was
// measurably slower, perf/README.md.)
#include <algorithm>
#include <cstddef>
#include <vector>

#include <omp.h>

#include "neighbour/pair_list.hpp"

namespace sph::physics {

/// Phase 1 of the scheme for the rows [first, last) of one block, one pair
/// at a time: pair(i, j, on_i, on_j) adds i's term of the pair to on_i and
/// sets j's in on_j (left zero where the pair does not interact); self(i,
/// Terms&) starts i's row (its own term). j's terms go into own[j] (j in the
/// block) or the pair's slot.
template <class Terms, class Self, class Pair>
void symmetric_rows(const neighbour::HalfPairList& pairs, std::vector<Terms>& own, std::vector<Terms>& slots,
                    std::size_t first, std::size_t last, Self&& self, Pair&& pair) {
  for (std::size_t i = first; i < last; ++i) {
    Terms row{}, other{};
    self(i, row);
    for (std::size_t s = pairs.row_begin[i]; s < pairs.local_end[i]; ++s) {  // j in this block
      other = Terms{};
      pair(i, static_cast<std::size_t>(pairs.partner[s]), row, other);
      own[pairs.partner[s]].add(other);
    }
    for (std::size_t s = pairs.local_end[i], r = pairs.remote_begin[i]; s < pairs.row_begin[i + 1]; ++s, ++r) {
      slots[r] = Terms{};  // j in a later block
      pair(i, static_cast<std::size_t>(pairs.partner[s]), row, slots[r]);
    }
    own[i].add(row);
  }
}

/// Sums a per-particle record `Terms` (value-initialised = zero, with
/// add(const Terms&)) over the pairs of the real particles [0, n).
/// rows(first, last) runs phase 1 for the rows of one block, into `own`
/// (zeroed for the block before) and the slots of the block's remote pairs
/// (symmetric_rows, or rows of several partners at a time that add in the
/// same places); finish(j, const Terms&) receives each real particle's sum.
/// `own` and `slots` are the caller's scratch (kept between calls, so no
/// allocation once they have grown; the caller may size them first, to hand
/// their addresses to `rows`). Must be called outside a parallel region; the
/// lambdas run on all threads.
template <class Terms, class Rows, class Finish>
void accumulate_symmetric_rows(const neighbour::HalfPairList& pairs, std::size_t n, std::size_t all,
                               std::vector<Terms>& own, std::vector<Terms>& slots, Rows&& rows, Finish&& finish) {
  own.resize(all);
  slots.resize(pairs.remote_pairs());
  const std::size_t block = neighbour::HalfPairList::block;
#pragma omp parallel
  {
    // this thread's blocks, then its particles (HalfPairList::share)
    const neighbour::HalfPairList::Share share = pairs.share(omp_get_thread_num(), omp_get_num_threads(), n, n);
    for (std::size_t b = share.first_block; b < share.last_block; ++b) {
      const std::size_t first = b * block, last = std::min(first + block, n);
      std::fill(own.begin() + first, own.begin() + std::min(first + block, all), Terms{});
      rows(first, last);
    }
#pragma omp barrier
    for (std::size_t j = share.first; j < share.last; ++j) {
      Terms sum = own[j];
      for (std::size_t k = pairs.col_begin[j]; k < pairs.col_begin[j + 1]; ++k) sum.add(slots[pairs.col_slot[k]]);
      finish(j, sum);
    }
  }
}

/// accumulate_symmetric_rows with symmetric_rows: one pair at a time.
template <class Terms, class Self, class Pair, class Finish>
void accumulate_symmetric(const neighbour::HalfPairList& pairs, std::size_t n, std::size_t all, std::vector<Terms>& own,
                          std::vector<Terms>& slots, Self&& self, Pair&& pair, Finish&& finish) {
  accumulate_symmetric_rows(
      pairs, n, all, own, slots,
      [&](std::size_t first, std::size_t last) { symmetric_rows(pairs, own, slots, first, last, self, pair); }, finish);
}

}  // namespace sph::physics
