#pragma once
// parallel_sort(first, last[, comp]): a sort on all OpenMP threads, written
// with OpenMP alone (no libstdc++ parallel mode: that is libgomp-only and
// ThreadSanitizer reports a race inside it), so it runs the same under GCC's
// and LLVM's runtimes and under the sanitizers.
//
// The range is cut into C contiguous chunks (C = the thread count, fewer for
// a short range: each chunk holds at least min_chunk elements); each chunk is
// std::sort'ed by one thread; then pairs of neighbouring runs are merged,
// level by level (1+1 chunks, 2+2, ...) into a scratch buffer and back, each
// merge cut into C pieces of its output by a binary search on the two runs
// ("merge path"), so every thread merges at every level. A merge takes the
// left run's element first on ties, so the pieces put together are exactly
// std::merge of the two runs.
//
// Like std::sort it is not stable, and the chunks depend on the thread count:
// equal elements may come out in any order. Use it only where equal elements
// cannot be told apart (or there are none); then the result is the one sorted
// sequence, the same on any thread count and the same as std::sort's. Called
// inside a parallel region, or for a short range, it is std::sort.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <iterator>
#include <memory>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph::neighbour {

namespace detail {

/// The number of elements of run a ([a, a + na)) among the first k of the
/// stable merge of a and b ([b, b + nb)), ties taken from a first.
template <class ItA, class ItB, class Compare>
std::size_t merge_split(ItA a, std::size_t na, ItB b, std::size_t nb, std::size_t k, Compare& comp) {
  std::size_t lo = k > nb ? k - nb : 0, hi = std::min(k, na);
  while (lo < hi) {
    const std::size_t i = lo + (hi - lo) / 2, j = k - i;
    // a[i] <= b[j - 1] would come before b[j - 1]: more of a
    if (!comp(b[j - 1], a[i])) lo = i + 1;
    else hi = i;
  }
  return lo;
}

/// Output elements [k0, k1) of the stable merge of src[a0, a1) and
/// src[a1, b1), written to dst[a0 + k0, a0 + k1).
template <class Src, class Dst, class Compare>
void merge_piece(Src src, Dst dst, std::size_t a0, std::size_t a1, std::size_t b1, std::size_t k0, std::size_t k1,
                 Compare& comp) {
  const auto a = src + a0, b = src + a1;
  const std::size_t na = a1 - a0, nb = b1 - a1;
  const std::size_t i0 = merge_split(a, na, b, nb, k0, comp), i1 = merge_split(a, na, b, nb, k1, comp);
  std::merge(std::make_move_iterator(a + i0), std::make_move_iterator(a + i1), std::make_move_iterator(b + (k0 - i0)),
             std::make_move_iterator(b + (k1 - i1)), dst + (a0 + k0), comp);
}

}  // namespace detail

template <class RandomIt, class Compare>
void parallel_sort(RandomIt first, RandomIt last, Compare comp) {
  using T = typename std::iterator_traits<RandomIt>::value_type;
  constexpr std::size_t min_chunk = 4096;  // below this a thread's share is not worth a fork
  const auto n = static_cast<std::size_t>(last - first);
#ifdef _OPENMP
  const std::size_t threads = omp_in_parallel() ? 1 : static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
#else
  const std::size_t threads = 1;
#endif
  const std::size_t chunks = std::min(threads, n / min_chunk);
  if (chunks < 2) {
    std::sort(first, last, comp);
    return;
  }
  // chunk c is [bound(c), bound(c + 1)); a run at level `width` is `width` chunks
  const auto bound = [&](std::size_t c) { return n / chunks * std::min(c, chunks) + std::min(c, n % chunks); };
  const std::unique_ptr<T[]> scratch(new T[n]);  // default-initialised: no pass over it
  T* const buf = scratch.get();
  const auto pieces = static_cast<std::ptrdiff_t>(chunks);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t c = 0; c < pieces; ++c) std::sort(first + bound(c), first + bound(c + 1), comp);
    bool in_buf = false;  // where the runs are; every thread walks the same levels
    for (std::size_t width = 1; width < chunks; width *= 2) {
      const std::size_t merges = (chunks + 2 * width - 1) / (2 * width);
      const auto tasks = static_cast<std::ptrdiff_t>(merges) * pieces;
#pragma omp for schedule(static)
      for (std::ptrdiff_t task = 0; task < tasks; ++task) {
        const std::size_t m = static_cast<std::size_t>(task / pieces), p = static_cast<std::size_t>(task % pieces);
        const std::size_t a0 = bound(2 * width * m), a1 = bound(2 * width * m + width), b1 = bound(2 * width * (m + 1));
        const std::size_t len = b1 - a0, k0 = len * p / chunks, k1 = len * (p + 1) / chunks;
        // (a run without a partner, a1 == b1, is moved across the same way)
        if (in_buf) detail::merge_piece(buf, first, a0, a1, b1, k0, k1, comp);
        else detail::merge_piece(first, buf, a0, a1, b1, k0, k1, comp);
      }  // (implied barrier: the level is whole before the next reads it)
      in_buf = !in_buf;
    }
    if (in_buf) {
      const auto total = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < total; ++i) first[i] = std::move(buf[i]);
    }
  }
}

template <class RandomIt>
void parallel_sort(RandomIt first, RandomIt last) {
  parallel_sort(first, last, std::less<>{});
}

}  // namespace sph::neighbour
