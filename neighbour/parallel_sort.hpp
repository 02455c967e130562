#pragma once
// parallel_sort(first, last): a sort on all OpenMP threads where the standard
// library has one (libstdc++'s parallel mode, <parallel/algorithm>, built with
// OpenMP), else std::sort. Neither is stable, and the parallel one splits the
// work by the thread count, so equal elements may come out in any order: use
// it only where equal elements cannot be told apart (or are distinct), so
// that the result is the same whichever sort runs and on any thread count.
#include <algorithm>

#if defined(_OPENMP) && defined(__GLIBCXX__) && defined(__has_include)  // __GLIBCXX__: from <algorithm>
#if __has_include(<parallel/algorithm>)
#include <parallel/algorithm>
#define SPH_GNU_PARALLEL_SORT 1
#endif
#endif

namespace sph::neighbour {

template <class RandomIt>
void parallel_sort(RandomIt first, RandomIt last) {
#ifdef SPH_GNU_PARALLEL_SORT
  __gnu_parallel::sort(first, last);
#else
  std::sort(first, last);
#endif
}

}  // namespace sph::neighbour
