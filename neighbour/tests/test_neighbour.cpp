// The kd-tree / Verlet list against the brute-force oracle.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <omp.h>

#include "neighbour/brute_force.hpp"
#include "neighbour/parallel_sort.hpp"
#include "neighbour/spatial_order.hpp"
#include "neighbour/verlet_list.hpp"

using namespace sph::neighbour;

namespace {

/// The pair slot s of remote slot r owned by row i.
std::size_t slot_of_remote(const HalfPairList& l, std::size_t i, std::size_t r) {
  return l.local_end[i] + (r - l.remote_begin[i]);
}

/// Every row lists its own block's partners first, then later blocks' only.
void check_blocks(const HalfPairList& l) {
  for (std::size_t i = 0; i < l.particles(); ++i) {
    const std::size_t b = i / HalfPairList::block;
    REQUIRE(l.local_end[i] >= l.row_begin[i]);
    REQUIRE(l.local_end[i] <= l.row_begin[i + 1]);
    for (std::size_t s = l.row_begin[i]; s < l.local_end[i]; ++s) REQUIRE(l.partner[s] / HalfPairList::block == b);
    for (std::size_t s = l.local_end[i]; s < l.row_begin[i + 1]; ++s) REQUIRE(l.partner[s] / HalfPairList::block > b);
    REQUIRE(l.remote_begin[i + 1] - l.remote_begin[i] == l.row_begin[i + 1] - l.local_end[i]);
  }
}

std::set<std::pair<std::uint32_t, std::uint32_t>> pair_set(const HalfPairList& l) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> s;
  for (std::size_t i = 0; i < l.particles(); ++i)
    for (std::size_t k = l.row_begin[i]; k < l.row_begin[i + 1]; ++k)
      s.emplace(static_cast<std::uint32_t>(i), l.partner[k]);
  return s;
}

template <int Dim>
std::vector<double> random_points(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(Dim * n);
  for (auto& v : x) v = u(rng);
  return x;
}

/// The candidate filters to test: the scalar one, and the 8-lane one where
/// this build and CPU have it.
std::vector<bool> filter_kinds() {
  if (avx512_supported()) return {false, true};
  WARN("the 8-lane (AVX-512) list filter is not available here: only the scalar filter is tested");
  return {false};
}

template <int Dim>
void check_equal_to_brute_force(std::size_t n, double radius, bool vector_filter) {
  auto x = random_points<Dim>(n, 42 + Dim);
  VerletList<Dim> list(0.0);
  list.set_vector_filter(vector_filter);
  REQUIRE(list.vector_filter() == vector_filter);
  list.rebuild(x.data(), n, radius);
  const auto oracle = brute_force_pairs<Dim>(x.data(), n, radius);
  const auto& l = list.pairs();
  REQUIRE(l.pairs() == oracle.pairs());
  REQUIRE(l.row_begin == oracle.row_begin);
  // same partners per row (the kd-tree lists them in its traversal order)
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> a(l.partner.begin() + l.row_begin[i], l.partner.begin() + l.row_begin[i + 1]);
    std::vector<std::uint32_t> b(oracle.partner.begin() + oracle.row_begin[i],
                                 oracle.partner.begin() + oracle.row_begin[i + 1]);
    std::sort(a.begin(), a.end());
    REQUIRE(a == b);
  }
  check_blocks(l);
  // the transpose lists, for each particle, exactly the remote slots naming it
  REQUIRE(l.col_begin == oracle.col_begin);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = l.col_begin[j]; k < l.col_begin[j + 1]; ++k)
      REQUIRE(l.partner[slot_of_remote(l, l.col_owner[k], l.col_slot[k])] == j);
}

}  // namespace

TEST_CASE("kd-tree half list equals brute force in 1D, 2D and 3D", "[neighbour]") {
  for (const bool vector_filter : filter_kinds()) {
    CAPTURE(vector_filter);
    check_equal_to_brute_force<1>(500, 0.01, vector_filter);
    check_equal_to_brute_force<2>(2000, 0.05, vector_filter);
    check_equal_to_brute_force<3>(1000, 0.1, vector_filter);
  }
}

template <int Dim>
void check_filters_agree() {
  // Candidates on a lattice of spacing 1 around the origin: many lie exactly
  // on the radius (sqrt(2), 2, ...), where both filters must leave them out;
  // indices straddle the row (i) and its block's end, in a scrambled order,
  // and every count m from 0 to past two vectors is tried.
  std::vector<std::uint32_t> index;
  std::vector<std::array<double, Dim>> at;
  const int reach = Dim == 1 ? 20 : Dim == 2 ? 3 : 2;
  std::array<int, Dim> c;
  c.fill(-reach);
  while (true) {
    std::array<double, Dim> p;
    for (int a = 0; a < Dim; ++a) p[a] = c[a];
    at.push_back(p);
    index.push_back(static_cast<std::uint32_t>((at.size() * 37) % 61) + 490);  // 490..550 around i and block_end
    int a = 0;
    while (a < Dim && c[a] == reach) c[a++] = -reach;
    if (a == Dim) break;
    ++c[a];
  }
  const double xi[3] = {0.0, 0.0, 0.0};
  const std::uint32_t i = 500, block_end = 512;
  for (const double radius_sq : {2.0, 4.0, 4.5}) {
    for (std::size_t m = 0; m <= std::min<std::size_t>(at.size(), 21); ++m) {
      std::vector<double> near(Dim * m);
      for (std::size_t k = 0; k < m; ++k)
        for (int a = 0; a < Dim; ++a) near[a * m + k] = at[k][a];
      std::vector<std::uint32_t> local(m + 8), remote(m + 8), local8(m + 8), remote8(m + 8);
      const auto n = filter_candidates<Dim>(xi, near.data(), index.data(), m, i, block_end, radius_sq, local.data(),
                                            remote.data());
      // the scalar filter against the definition
      std::vector<std::uint32_t> want_local, want_remote;
      for (std::size_t k = 0; k < m; ++k) {
        double r2 = 0.0;
        for (int a = 0; a < Dim; ++a) r2 += at[k][a] * at[k][a];
        if (index[k] > i && r2 < radius_sq) (index[k] < block_end ? want_local : want_remote).push_back(index[k]);
      }
      REQUIRE(std::vector<std::uint32_t>(local.begin(), local.begin() + n.local) == want_local);
      REQUIRE(std::vector<std::uint32_t>(remote.begin(), remote.begin() + n.remote) == want_remote);
      if (!avx512_supported()) continue;
      const auto n8 = filter_candidates<Dim>(true, xi, near.data(), index.data(), m, i, block_end, radius_sq,
                                             local8.data(), remote8.data());
      REQUIRE(n8.local == n.local);
      REQUIRE(n8.remote == n.remote);
      REQUIRE(std::equal(local.begin(), local.begin() + n.local, local8.begin()));
      REQUIRE(std::equal(remote.begin(), remote.begin() + n.remote, remote8.begin()));
    }
  }
}

TEST_CASE("8-lane candidate filter keeps exactly the scalar filter's partners, in order", "[neighbour]") {
  if (!avx512_supported()) WARN("the 8-lane (AVX-512) list filter is not available here");
  check_filters_agree<1>();
  check_filters_agree<2>();
  check_filters_agree<3>();
  // and whole lists built with either are the same, slot for slot
  if (!avx512_supported()) return;
  const std::size_t n = 3000;
  auto x = random_points<2>(n, 5);
  VerletList<2> scalar(0.01), vector(0.01);
  scalar.set_vector_filter(false);
  scalar.rebuild(x.data(), n, 0.04);
  vector.rebuild(x.data(), n, 0.04);
  REQUIRE(vector.vector_filter());
  REQUIRE(scalar.pairs().row_begin == vector.pairs().row_begin);
  REQUIRE(scalar.pairs().local_end == vector.pairs().local_end);
  REQUIRE(scalar.pairs().partner == vector.pairs().partner);
  REQUIRE(scalar.pairs().col_slot == vector.pairs().col_slot);
}

TEST_CASE("transpose lists every remote slot once, owners ascending", "[neighbour]") {
  const std::size_t n = 3000;  // several blocks of the list
  auto x = random_points<2>(n, 7);
  const auto l = brute_force_pairs<2>(x.data(), n, 0.04);
  check_blocks(l);
  REQUIRE(l.remote_pairs() > 0);
  REQUIRE(l.remote_pairs() < l.pairs());
  std::vector<int> seen(l.remote_pairs(), 0);
  for (std::size_t j = 0; j < l.particles(); ++j)
    for (std::size_t k = l.col_begin[j]; k < l.col_begin[j + 1]; ++k) {
      const std::size_t r = l.col_slot[k], i = l.col_owner[k];
      ++seen[r];
      REQUIRE(r >= l.remote_begin[i]);
      REQUIRE(r < l.remote_begin[i + 1]);
      REQUIRE(l.partner[slot_of_remote(l, i, r)] == j);
      if (k > l.col_begin[j]) REQUIRE(l.col_owner[k] > l.col_owner[k - 1]);
    }
  for (int c : seen) REQUIRE(c == 1);
}

// HalfPairList::share: every block goes to exactly one thread, in contiguous
// runs in thread order, each run's pairs within a block of its fair part, and
// the particles' shares cover [0, all) once (the images with the last thread).
TEST_CASE("pair-loop shares: contiguous runs of blocks, every block and particle once, balanced by pairs",
          "[neighbour][share]") {
  const std::size_t n = 9000, images = 37, all = n + images;  // 5 blocks, the last part-full
  auto x = random_points<2>(n, 5);
  for (std::size_t k = 0; k < 2 * 2000; ++k) x[k] *= 0.5;  // the first 2000 points denser: blocks differ
  const auto l = brute_force_pairs<2>(x.data(), n, 0.03);
  const std::size_t blocks = (n + HalfPairList::block - 1) / HalfPairList::block;
  const auto pairs_of = [&](std::size_t b) {
    return l.row_begin[std::min(n, (b + 1) * HalfPairList::block)] - l.row_begin[b * HalfPairList::block];
  };
  std::size_t largest = 0;
  for (std::size_t b = 0; b < blocks; ++b) largest = std::max(largest, pairs_of(b));
  for (const int threads : {1, 2, 3, 5, 8}) {
    INFO(threads << " threads");
    std::vector<int> block_seen(blocks, 0), particle_seen(all, 0);
    std::size_t next_block = 0, next_particle = 0;
    for (int t = 0; t < threads; ++t) {
      const HalfPairList::Share s = l.share(t, threads, n, all);
      REQUIRE(s.first_block == next_block);  // contiguous, in thread order
      REQUIRE(s.last_block >= s.first_block);
      REQUIRE(s.first == next_particle);
      next_block = s.last_block, next_particle = s.last;
      std::size_t pairs = 0;
      for (std::size_t b = s.first_block; b < s.last_block; ++b) ++block_seen[b], pairs += pairs_of(b);
      for (std::size_t k = s.first; k < s.last; ++k) ++particle_seen[k];
      // the split points sit at the block boundary nearest to t / threads of the pairs
      CHECK(static_cast<double>(pairs) <= static_cast<double>(l.pairs()) / threads + static_cast<double>(largest));
    }
    REQUIRE(next_block == blocks);
    REQUIRE(next_particle == all);
    for (int c : block_seen) REQUIRE(c == 1);
    for (int c : particle_seen) REQUIRE(c == 1);
  }
  // no list yet: nothing to share but the particles, all with the last thread
  const HalfPairList empty;
  const HalfPairList::Share first = empty.share(0, 2, 0, 5), last = empty.share(1, 2, 0, 5);
  CHECK(first.first == 0);
  CHECK(first.last == 0);
  CHECK(last.last == 5);
  CHECK(last.first_block == last.last_block);
}

namespace {

/// n random points kicked by random velocities for 200 steps: after every
/// update the list holds every pair the brute-force oracle finds.
template <int Dim>
void check_moving_points(std::size_t n, double cutoff, double kick_size) {
  INFO("dimension " << Dim);
  auto x = random_points<Dim>(n, 3);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> kick(0.0, kick_size);
  std::vector<double> v(Dim * n);
  for (auto& c : v) c = kick(rng);
  VerletList<Dim> list(0.3 * cutoff);
  std::size_t rebuilds = 0, pairs = 0;
  for (int step = 0; step < 200; ++step) {
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += v[k];
    if (list.update(x.data(), n, cutoff)) ++rebuilds;
    const auto needed = pair_set(brute_force_pairs<Dim>(x.data(), n, cutoff));
    const auto have = pair_set(list.pairs());
    for (const auto& p : needed) REQUIRE(have.count(p) == 1);
    pairs += needed.size();
  }
  REQUIRE(pairs > 200 * n);  // the oracle found pairs to miss: more than one pair a point each step
  // The skin must actually save work: far fewer builds than steps.
  CHECK(rebuilds < 60);
  CHECK(rebuilds > 5);
}

}  // namespace

TEST_CASE("Verlet list with skin never misses a pair while particles move, 2D and 3D", "[neighbour]") {
  check_moving_points<2>(1500, 0.04, 0.0002);
  // 3D: 1500 points in the unit cube, about 14 within a cutoff of 0.13 (7.5 in 2D);
  // kicks of the same share of the cutoff as in 2D
  check_moving_points<3>(1500, 0.13, 0.00065);
}

TEST_CASE("Verlet validity: a bulk translation keeps the list exact (rule b), a relative move does not",
          "[neighbour][validity]") {
  const std::size_t n = 1500;
  const double cutoff = 0.04, skin = 0.3 * cutoff;
  const auto x = random_points<2>(n, 5);
  VerletValidity<2> validity;
  REQUIRE_FALSE(validity.valid_for(x.data(), n, cutoff));  // nothing built yet
  validity.record_build(x.data(), n, cutoff + skin);
  CHECK(validity.radius() == cutoff + skin);
  CHECK(validity.valid_for(x.data(), n, cutoff));
  CHECK_FALSE(validity.valid_for(x.data(), n - 1, cutoff));           // another point count
  CHECK_FALSE(validity.valid_for(x.data(), n, cutoff + 1.1 * skin));  // cutoff grown past the skin
  // every point moved by 5 skins: rule (a) (d1 + d2 = 10 skins) fails, rule (b)
  // sees no relative displacement
  std::vector<double> moved = x;
  for (std::size_t i = 0; i < n; ++i) moved[2 * i] += 5.0 * skin;
  CHECK(validity.valid_for(moved.data(), n, cutoff));
  // unless every displacement must stay below the skin (boundary images)
  validity.set_bounded_displacement(true);
  CHECK_FALSE(validity.valid_for(moved.data(), n, cutoff));
  validity.set_bounded_displacement(false);
  // one point moved by 0.9 skin: rule (a) holds; by 1.2 skins, it is closer
  // to its unmoved neighbours than the list guarantees
  moved = x;
  moved[0] += 0.9 * skin;
  CHECK(validity.valid_for(moved.data(), n, cutoff));
  moved[0] += 0.3 * skin;
  CHECK_FALSE(validity.valid_for(moved.data(), n, cutoff));
  // two points far apart moved by 0.6 skin each: rule (a) fails (1.2 skins),
  // rule (b) sees each move by less than a skin against its neighbours
  std::size_t far = 1;
  while (std::hypot(x[2 * far] - x[0], x[2 * far + 1] - x[1]) < 0.5) ++far;
  moved = x;
  moved[0] += 0.6 * skin;
  moved[2 * far] -= 0.6 * skin;
  CHECK(validity.valid_for(moved.data(), n, cutoff));
}

namespace {

/// Morton order (cells of edge `cell`) of 8 list blocks of random points in
/// the unit square or cube: pairs within `radius` mostly fall into one block
/// after it, few before.
template <int Dim>
void check_morton_order(double cell, double radius) {
  INFO("dimension " << Dim);
  const std::size_t n = 8 * HalfPairList::block;  // random order: 7 in 8 pairs cross blocks
  auto x = random_points<Dim>(n, 21);
  std::vector<std::size_t> order;
  std::vector<std::pair<std::uint64_t, std::size_t>> scratch;
  spatial_order<Dim>(x.data(), n, cell, order, scratch);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < n; ++k) REQUIRE(sorted[k] == k);
  // Reordered, the pairs within the radius mostly fall into one block of the list.
  std::vector<double> y(Dim * n);
  for (std::size_t k = 0; k < n; ++k)
    for (int a = 0; a < Dim; ++a) y[Dim * k + a] = x[Dim * order[k] + a];
  const auto before = brute_force_pairs<Dim>(x.data(), n, radius), after = brute_force_pairs<Dim>(y.data(), n, radius);
  REQUIRE(before.pairs() == after.pairs());
  REQUIRE(after.pairs() > n);
  CHECK(after.remote_pairs() < 0.35 * after.pairs());
  CHECK(before.remote_pairs() > 0.8 * before.pairs());  // random order: most pairs cross blocks
  // Ordering the reordered points again changes nothing (a point's key sets its place).
  std::vector<std::size_t> again;
  spatial_order<Dim>(y.data(), n, cell, again, scratch);
  for (std::size_t k = 0; k < n; ++k) REQUIRE(again[k] == k);
}

}  // namespace

TEST_CASE("Morton order is a permutation that keeps neighbours close and does not depend on the input order",
          "[neighbour][order]") {
  check_morton_order<2>(0.02, 0.01);  // about 2.6 pairs a point
  check_morton_order<3>(0.1, 0.05);   // about 4.3 pairs a point
}

TEST_CASE("parallel_sort gives std::sort's sequence on any thread count", "[neighbour][order]") {
  const int threads_before = omp_get_max_threads();
  std::mt19937_64 rng(5);
  // lengths around the chunk and merge edges: short (std::sort), one chunk
  // per thread, uneven chunks, odd run counts (3, 5, 7 threads)
  for (const std::size_t n : {0ul, 1ul, 4095ul, 8192ul, 8193ul, 20011ul, 100003ul}) {
    // distinct (key, index) pairs as spatial_order sorts, and plain keys with
    // many repeats as the grouped rule sorts (equal ints are indistinguishable)
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(n);
    std::vector<std::uint64_t> repeats(n);
    for (std::size_t i = 0; i < n; ++i) keyed[i] = {rng() % (n / 3 + 1), i}, repeats[i] = rng() % 97;
    auto keyed_sorted = keyed;
    auto repeats_sorted = repeats;
    std::sort(keyed_sorted.begin(), keyed_sorted.end());
    std::sort(repeats_sorted.begin(), repeats_sorted.end());
    for (const int threads : {1, 2, 3, 4, 5, 7, 8}) {
      omp_set_num_threads(threads);
      auto k = keyed;
      auto r = repeats;
      parallel_sort(k.begin(), k.end());
      parallel_sort(r.begin(), r.end());
      INFO("n = " << n << ", threads = " << threads);
      REQUIRE(k == keyed_sorted);
      REQUIRE(r == repeats_sorted);
      // and descending, by a comparison
      parallel_sort(r.begin(), r.end(), std::greater<>{});
      REQUIRE(std::equal(r.begin(), r.end(), repeats_sorted.rbegin()));
    }
  }
  omp_set_num_threads(threads_before);
}
