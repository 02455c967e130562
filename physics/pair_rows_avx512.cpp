// The pair rows of PairRates (physics/equations.hpp) and of StrengthRates
// (physics/strength_rates.hpp) with 8 partners per step: the same pair_terms
// (physics/pair_terms.hpp) and strength_pair_terms (physics/strength_pair.hpp)
// as the scalar rows, with T = a pack of 8 doubles (physics/simd_avx512.hpp).
// One row scheme (run_rows) serves both passes. Each row is taken in pieces
// of up to 64 list pairs, in two passes:
//  1. sift: 8 partners at a time, keep those within reach (r < support
//     max(h_i, h_j)), with where their terms go: j's accumulator (local pair)
//     or the pair's slot (remote pair, zeroed first);
//  2. the pair terms of the kept pairs, 8 at a time; i's terms are summed in
//     the lanes and added once per row (in a fixed order); j's are transposed
//     to records and added at their destinations (distinct: the partners of
//     a row differ, so no two lanes meet).
// Lanes past the end get j = 0 at an infinite distance and never interact.
// The sums are in an order fixed by the list alone: bitwise the same for any
// thread count.
//
// Built with -mavx512f -mavx512dq -mavx512vl (physics/CMakeLists.txt) and run
// only where vector_rows_supported() says the CPU has them. Nothing compiled
// here is also compiled in another file: the helpers are in an anonymous
// namespace, and the templates instantiated here take D8, which no other file
// uses (checked with nm: no weak symbol without D8 but vector_rows). So no
// inline function compiled for AVX-512 can stand in for a scalar copy at link
// time.
#include <algorithm>
#include <cstddef>  // offsetof
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "physics/kernel.hpp"
#include "physics/pair_terms.hpp"
#include "physics/simd_avx512.hpp"
#include "physics/strength_pair.hpp"

namespace sph::physics {

namespace {

using simd::D8;

/// field[stride * j] for the 8 partners j of `index`, by 8 scalar loads
/// (faster than vgatherdpd on this CPU: perf/README.md).
[[gnu::always_inline]] inline D8 gather(const double* field, __m256i index_times_stride) {
  alignas(32) int j[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(j), index_times_stride);
  return D8(_mm512_setr_pd(field[j[0]], field[j[1]], field[j[2]], field[j[3]], field[j[4]], field[j[5]], field[j[6]],
                           field[j[7]]));
}

/// index times a constant stride (a shift for a power of two).
template <int Stride>
[[gnu::always_inline]] inline __m256i times(__m256i index) {
  if constexpr (Stride == 1) return index;
  else if constexpr ((Stride & (Stride - 1)) == 0) return _mm256_slli_epi32(index, __builtin_ctz(Stride));
  else return _mm256_mullo_epi32(index, _mm256_set1_epi32(Stride));
}

/// The N components of a field of N doubles per particle (a vector, N = Dim;
/// a symmetric tensor, N = Voigt<Dim>::components), or of the first N of
/// each Stride doubles, for the 8 partners of `index`. With N = 2 each
/// partner's two components are one 16-byte load, and two permutes split
/// them: 10 instructions instead of 16 loads and 14 inserts.
template <int N, int Stride = N>
[[gnu::always_inline]] inline void gather_vectors(const double* field, __m256i index, D8 (&out)[N]) {
  const __m256i index_dim = times<Stride>(index);
  if constexpr (N == 2) {
    alignas(32) int j[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(j), index_dim);
    __m512d low = _mm512_castpd128_pd512(_mm_loadu_pd(field + j[0]));  // partners 0-3, (c0, c1) each
    low = _mm512_insertf64x2(low, _mm_loadu_pd(field + j[1]), 1);
    low = _mm512_insertf64x2(low, _mm_loadu_pd(field + j[2]), 2);
    low = _mm512_insertf64x2(low, _mm_loadu_pd(field + j[3]), 3);
    __m512d high = _mm512_castpd128_pd512(_mm_loadu_pd(field + j[4]));  // partners 4-7
    high = _mm512_insertf64x2(high, _mm_loadu_pd(field + j[5]), 1);
    high = _mm512_insertf64x2(high, _mm_loadu_pd(field + j[6]), 2);
    high = _mm512_insertf64x2(high, _mm_loadu_pd(field + j[7]), 3);
    out[0] = D8(_mm512_permutex2var_pd(low, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), high));
    out[1] = D8(_mm512_permutex2var_pd(low, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), high));
  } else {
    for (int k = 0; k < N; ++k) out[k] = gather(field + k, index_dim);
  }
}

/// The positions of lanes outside `live` moved infinitely far away.
template <int Dim>
[[gnu::always_inline]] inline void far_outside(__mmask8 live, D8 (&x)[Dim]) {
  for (int k = 0; k < Dim; ++k)
    x[k] = D8(_mm512_mask_blend_pd(live, _mm512_set1_pd(std::numeric_limits<double>::infinity()), x[k].v));
}

/// The positions of the partners in `live` lanes of `index` (Stride doubles
/// a particle); the other lanes are infinitely far away, so they never interact.
template <int Dim, int Stride = Dim>
[[gnu::always_inline]] inline void positions(const double* x, __m256i index, __mmask8 live, D8 (&out)[Dim]) {
  gather_vectors<Dim, Stride>(x, index, out);
  far_outside<Dim>(live, out);
}

/// Rows r0..r7 (8 doubles each) transposed in place: afterwards r[f] holds
/// field f of the 8 rows, lane l from row l. 24 shuffles: pairs of rows
/// interleaved, then pairs of pairs, then the 256-bit halves.
[[gnu::always_inline]] inline void transpose8(__m512d (&r)[8]) {
  __m512d t[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);      // fields 0 2 4 6 of rows 2k, 2k+1
    t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);  // fields 1 3 5 7
  }
  const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  __m512d u[8];
  for (int k = 0; k < 2; ++k) {                                               // rows 4k..4k+3
    u[4 * k + 0] = _mm512_permutex2var_pd(t[4 * k], even, t[4 * k + 2]);      // fields 0, 4
    u[4 * k + 1] = _mm512_permutex2var_pd(t[4 * k], odd, t[4 * k + 2]);       // fields 2, 6
    u[4 * k + 2] = _mm512_permutex2var_pd(t[4 * k + 1], even, t[4 * k + 3]);  // fields 1, 5
    u[4 * k + 3] = _mm512_permutex2var_pd(t[4 * k + 1], odd, t[4 * k + 3]);   // fields 3, 7
  }
  constexpr int field_of[4] = {0, 2, 1, 3};  // u[k]'s low field (its high one is 4 more)
  for (int k = 0; k < 4; ++k) {
    r[field_of[k]] = _mm512_shuffle_f64x2(u[k], u[4 + k], 0x44);      // low 256 bits of each: rows 0-3, 4-7
    r[field_of[k] + 4] = _mm512_shuffle_f64x2(u[k], u[4 + k], 0xEE);  // high 256 bits
  }
}

/// The records (whole 64-byte rows, 64-byte aligned) of the 8 partners of
/// `index` as one pack: by 512-bit loads and 8x8 transposes, 8 fields at a
/// time, instead of a load and an insert per field and partner.
template <class Record, class Pack>
[[gnu::always_inline]] inline void gather_points(const Record* records, __m256i index, Pack& out) {
  constexpr int rows = sizeof(Record) / 64, fields = sizeof(Pack) / sizeof(D8);
  static_assert(sizeof(Record) == 64 * rows && alignof(Record) == 64 && fields <= 8 * rows,
                "records of whole 64-byte rows, holding the pack's fields in order");
  alignas(32) int j[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(j), index);
  D8 lanes[8 * rows];
  for (int row = 0; row < rows; ++row) {
    __m512d r[8];
    for (int l = 0; l < 8; ++l) r[l] = _mm512_load_pd(reinterpret_cast<const double*>(records + j[l]) + 8 * row);
    transpose8(r);
    for (int f = 0; f < 8; ++f) lanes[8 * row + f] = D8(r[f]);
  }
  std::memcpy(static_cast<void*>(&out), lanes, sizeof out);
}

/// A record of `terms` doubles, and its pack of `terms` D8 (one lane per pair).
template <class Terms, class PackTerms>
struct Record {
  static constexpr int terms = sizeof(Terms) / sizeof(double);
  static_assert(sizeof(Terms) == terms * sizeof(double) && sizeof(PackTerms) == terms * sizeof(D8),
                "a record is its doubles, in order; its pack the same fields of 8 lanes");
  /// bytes j for each 64-bit lane of `j`: a shift for a power of two (the
  /// pressure pass's 32-byte records in 2D), a multiply otherwise.
  static __m512i offset(__m512i j) {
    constexpr unsigned long long bytes = sizeof(Terms);
    if constexpr ((bytes & (bytes - 1)) == 0) return _mm512_slli_epi64(j, __builtin_ctzll(bytes));
    else return _mm512_mullo_epi64(j, _mm512_set1_epi64(static_cast<long long>(bytes)));
  }
  /// j's terms of the `lanes` live lanes added to their destinations at[l],
  /// field by field (distinct: the partners of a row differ, so no two lanes meet).
  [[gnu::always_inline]] static void add_to(const PackTerms& t, double* const* at, int lanes) {
    alignas(64) double field[terms][8];  // field f of lane l, as the pack holds them
    std::memcpy(field, &t, sizeof field);
    for (int l = 0; l < lanes; ++l)
      for (int f = 0; f < terms; ++f) at[l][f] += field[f][l];
  }
  /// i's terms, summed over the lanes (in a fixed order), added to its record.
  [[gnu::always_inline]] static void add_own(const PackTerms& own, double* mine) {
    D8 field[terms];
    std::memcpy(static_cast<void*>(field), &own, sizeof field);
    for (int f = 0; f < terms; ++f) mine[f] += simd::sum(field[f]);
  }
};

/// The row scheme of this file's head comment, for the rows [first, last)
/// of one block of one pass. The pass gives its records (Terms, PackTerms),
/// positions and smoothing lengths for the sift (sift_x(), sift_h(), with
/// x_stride and h_stride doubles a particle), accumulators and slots, and
/// point(i), points_of(index, live), pair(point_i, points_j, own, on_j),
/// add_to(on_j, at, lanes), and prefetch_worthwhile() with prefetch(j).
template <int Dim, class Kernel, class Pass>
void run_rows(const Pass& pass, std::size_t first, std::size_t last) {
  using Terms = typename Pass::Terms;
  using Records = Record<Terms, typename Pass::PackTerms>;
  constexpr int terms = Records::terms;
  constexpr std::size_t piece = 64;  // list pairs sifted at a time (pass 1), so pass 2 runs over interacting ones
  constexpr int x_stride = Pass::x_stride, h_stride = Pass::h_stride;  // doubles a particle
  const double* const x = pass.sift_x();
  const double* const h = pass.sift_h();
  double* const accumulated = reinterpret_cast<double*>(pass.accumulated);
  double* const slots = reinterpret_cast<double*>(pass.slots);
  const std::size_t *const row_begin = pass.row_begin, *const local_end_of = pass.local_end,
                           *const remote_begin = pass.remote_begin;
  const std::uint32_t* const partner = pass.partner;
  const __m512i lane = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  // pass 1's output: partner and destination (its accumulator, or the
  // pair's slot) of each interacting pair; 8 entries of slack for the
  // full-width compressed stores
  alignas(64) std::uint32_t near[piece + 8];
  alignas(64) double* at[piece + 8];
  const bool ahead = pass.prefetch_worthwhile();
  for (std::size_t i = first; i < last; ++i) {
    if (ahead && i + 2 < last)  // the partners of the row after next, asked for while this one runs
      for (std::size_t s = row_begin[i + 2]; s < row_begin[i + 3]; ++s) pass.prefetch(partner[s]);
    const auto point_i = pass.point(i);
    const std::size_t row_end = row_begin[i + 1], local_end = local_end_of[i];
    // remote pairs add into their slots, which start at 0
    std::fill(slots + terms * remote_begin[i], slots + terms * (remote_begin[i] + row_end - local_end), 0.0);
    // slot address of list position s >= local_end, as an integer: slots + terms (remote_begin + s - local_end)
    const __m512i slot_base = _mm512_set1_epi64(static_cast<long long>(reinterpret_cast<std::uintptr_t>(slots) +
                                                                       sizeof(Terms) * (remote_begin[i] - local_end)));
    typename Pass::PackTerms own{};
    for (std::size_t begin = row_begin[i]; begin < row_end; begin += piece) {
      const std::size_t end = std::min(begin + piece, row_end);
      // Pass 1: keep the partners within reach (r < support max(h_i, h_j)).
      int count = 0;
      for (std::size_t s = begin; s < end; s += 8) {
        const int lanes = end - s >= 8 ? 8 : static_cast<int>(end - s);
        const __mmask8 live = static_cast<__mmask8>((1u << lanes) - 1);
        const __m256i j = _mm256_maskz_loadu_epi32(live, partner + s);
        D8 x_j[Dim], r2 = 0.0;
        positions<Dim, x_stride>(x, j, live, x_j);
        for (int k = 0; k < Dim; ++k) {
          const D8 x_ij = point_i.x[k] - x_j[k];
          r2 += x_ij * x_ij;
        }
        const __mmask8 inside = within_reach<Kernel>(r2, D8(point_i.h), gather(h, times<h_stride>(j))).m;
        const __m512i at_position = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(s)), lane);
        const __mmask8 local = _mm512_cmplt_epu64_mask(at_position,
                                                       _mm512_set1_epi64(static_cast<long long>(local_end)));
        const __m512i to_accumulator = _mm512_add_epi64(
            _mm512_set1_epi64(static_cast<long long>(reinterpret_cast<std::uintptr_t>(accumulated))),
            Records::offset(_mm512_cvtepu32_epi64(j)));  // + sizeof(Terms) j
        const __m512i to_slot = _mm512_add_epi64(slot_base, Records::offset(at_position));
        const __m512i to = _mm512_mask_blend_epi64(local, to_slot, to_accumulator);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(near + count), _mm256_maskz_compress_epi32(inside, j));
        _mm512_storeu_si512(at + count, _mm512_maskz_compress_epi64(inside, to));
        count += __builtin_popcount(inside);
      }
      // Pass 2: the pair terms of the interacting pairs, 8 at a time.
      for (int k = 0; k < count; k += 8) {
        const int lanes = count - k >= 8 ? 8 : count - k;
        const __mmask8 live = static_cast<__mmask8>((1u << lanes) - 1);
        typename Pass::PackTerms on_j;
        pass.pair(point_i, pass.points_of(_mm256_maskz_loadu_epi32(live, near + k), live), own, on_j);
        pass.add_to(on_j, at + k, lanes);
      }
    }
    Records::add_own(own, accumulated + terms * i);
  }
}

/// The pressure pass (eqs. 3-5) for run_rows.
template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
struct PressurePass : PairArrays<Dim, Form> {
  using Arrays = PairArrays<Dim, Form>;
  using Terms = PairTerms<double, Dim>;
  using PackTerms = PairTerms<D8, Dim>;
  static constexpr int terms = Dim + 2;  // doubles per PairTerms
  // where each field sits in a record read as raw doubles (below: transpose)
  static_assert(offsetof(Terms, acceleration) == 0 && offsetof(Terms, density_rate_over_rho) == Dim * sizeof(double) &&
                    offsetof(Terms, energy_rate) == (Dim + 1) * sizeof(double),
                "PairTerms: acceleration[Dim], density_rate_over_rho, energy_rate");
  const Viscosity& viscosity;
  const PairStress& pair_stress;

  /// The sift reads x and h from the records.
  using Packed = PackedPoint<Dim, Form>;
  static constexpr int x_stride = sizeof(Packed) / sizeof(double), h_stride = x_stride;
  static_assert(sizeof(PairPoint<double, Dim, Form>) / sizeof(double) == sizeof(PairPoint<D8, Dim, Form>) / sizeof(D8),
                "a pack of points holds the record's doubles as lanes, in order");
  const double* sift_x() const { return this->points[0].point.x; }
  const double* sift_h() const { return &this->points[0].point.h; }
  /// Partners' records asked for two rows ahead, once the records outgrow
  /// prefetch_from bytes: a record is read from memory once an evaluation
  /// there, and the hardware cannot guess the list's partners. Measured
  /// (perf/README.md, "Figures behind constants"): 2 MB of records (16 272
  /// particles) 4 % slower with it, 8.3 MB and more 6-12 % faster; 3D 10^5
  /// particles the same.
  static constexpr std::size_t prefetch_from = std::size_t{4} << 20;
  bool prefetch_worthwhile() const { return this->size * sizeof(Packed) > prefetch_from; }
  void prefetch(std::uint32_t j) const {
    const char* at = reinterpret_cast<const char*>(this->points + j);
    for (std::size_t line = 0; line < sizeof(Packed); line += 64) _mm_prefetch(at + line, _MM_HINT_T0);
  }

  /// Particle i, for the pair terms. (PairArrays::point does the same; a
  /// copy here, because compiled for AVX-512 it must not become the inline
  /// function the scalar build links.)
  PairPoint<double, Dim, Form> point(std::size_t i) const { return this->points[i].point; }

  /// The partners in `live` lanes of `index` (the others far away, j = 0).
  [[gnu::always_inline]] PairPoint<D8, Dim, Form> points_of(__m256i index, __mmask8 live) const {
    PairPoint<D8, Dim, Form> p;
    gather_points(this->points, index, p);
    far_outside<Dim>(live, p.x);
    return p;
  }

  [[gnu::always_inline]] void pair(const PairPoint<double, Dim, Form>& i, const PairPoint<D8, Dim, Form>& j,
                                   PackTerms& own, PackTerms& on_j) const {
    pair_terms<Kernel, Symmetrisation>(i, j, viscosity, pair_stress, own, on_j);
  }

  /// j's terms added to their destinations: in 2D by a transpose to 32-byte
  /// records (transpose, record), otherwise field by field.
  [[gnu::always_inline]] static void add_to(const PackTerms& t, double* const* at, int lanes) {
    if constexpr (Dim == 2) {
      __m512d records[4];
      transpose(t, records);
      for (int l = 0; l < lanes; ++l)
        _mm256_storeu_pd(at[l], _mm256_add_pd(_mm256_loadu_pd(at[l]), record(records, l)));
    } else {
      Record<Terms, PackTerms>::add_to(t, at, lanes);
    }
  }

  /// j's terms of the 8 lanes as 8 records of PairTerms (4 doubles in 2D):
  /// out[k] holds lanes 2k and 2k + 1, in memory order.
  static void transpose(const PackTerms& t, __m512d (&out)[4]) {
    static_assert(terms == 4, "records of 4 doubles (2D)");
    const __m512i low = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11),
                  high = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
    // acceleration[0], acceleration[1] of lanes 0-3 (low) and 4-7 (high), interleaved
    const __m512d acceleration_low = _mm512_permutex2var_pd(t.acceleration[0].v, low, t.acceleration[1].v);
    const __m512d acceleration_high = _mm512_permutex2var_pd(t.acceleration[0].v, high, t.acceleration[1].v);
    // density_rate_over_rho, energy_rate of lanes 0-3 and 4-7, interleaved
    const __m512d rates_low = _mm512_permutex2var_pd(t.density_rate_over_rho.v, low, t.energy_rate.v);
    const __m512d rates_high = _mm512_permutex2var_pd(t.density_rate_over_rho.v, high, t.energy_rate.v);
    const __m512i first = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11),
                  second = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    out[0] = _mm512_permutex2var_pd(acceleration_low, first, rates_low);
    out[1] = _mm512_permutex2var_pd(acceleration_low, second, rates_low);
    out[2] = _mm512_permutex2var_pd(acceleration_high, first, rates_high);
    out[3] = _mm512_permutex2var_pd(acceleration_high, second, rates_high);
  }
  /// Lane l's record of transpose()'s output.
  static __m256d record(const __m512d (&records)[4], int l) {
    return l % 2 ? _mm512_extractf64x4_pd(records[l / 2], 1) : _mm512_castpd512_pd256(records[l / 2]);
  }
};

/// The strength pass ((S3), (S3n), (S4), (T4), (T5)) for run_rows.
template <int Dim, class Kernel, class Symmetrisation, bool Normalised>
struct StrengthPass : StrengthArrays<Dim, Normalised> {
  using Terms = StrengthTerms<double, Dim, Normalised>;
  using PackTerms = StrengthTerms<D8, Dim, Normalised>;
  static constexpr int C = Voigt<Dim>::components;
  const StrengthPairStress& stress;

  static constexpr int x_stride = Dim, h_stride = 1;  // the sift's x and h: the arrays
  const double* sift_x() const { return this->x; }
  const double* sift_h() const { return this->h; }
  bool prefetch_worthwhile() const { return false; }
  void prefetch(std::uint32_t) const {}

  /// Particle i (a copy of StrengthArrays::point, for the reason PressurePass::point gives);
  /// R only with the tensor artificial stress on, which alone reads it.
  StrengthPoint<double, Dim> point(std::size_t i) const {
    StrengthPoint<double, Dim> p;
    for (int k = 0; k < Dim; ++k) {
      p.x[k] = this->x[Dim * i + k];
      p.v[k] = this->v[Dim * i + k];
    }
    p.h = this->h[i], p.inv_h = this->inv_h[i], p.m = this->m[i], p.b = this->b[i];
    p.tense = stress.tensor ? this->tense[i] : 0.0;
    for (int c = 0; c < C; ++c) {
      p.weighted[c] = this->weighted[C * i + c];
      p.artificial[c] = stress.tensor ? this->artificial[C * i + c] : 0.0;
    }
    return p;
  }

  /// The partners in `live` lanes of `index` (the others far away, j = 0).
  [[gnu::always_inline]] StrengthPoint<D8, Dim> points_of(__m256i index, __mmask8 live) const {
    StrengthPoint<D8, Dim> p;
    positions<Dim>(this->x, index, live, p.x);
    gather_vectors<Dim>(this->v, index, p.v);
    p.h = gather(this->h, index), p.inv_h = gather(this->inv_h, index);
    p.m = gather(this->m, index), p.b = gather(this->b, index);
    gather_vectors<C>(this->weighted, index, p.weighted);
    if (stress.tensor) {
      p.tense = gather(this->tense, index);
      gather_vectors<C>(this->artificial, index, p.artificial);
    } else {
      p.tense = 0.0;
      for (int c = 0; c < C; ++c) p.artificial[c] = 0.0;
    }
    return p;
  }

  [[gnu::always_inline]] void pair(const StrengthPoint<double, Dim>& i, const StrengthPoint<D8, Dim>& j, PackTerms& own,
                                   PackTerms& on_j) const {
    strength_pair_terms<Kernel, Symmetrisation>(i, j, stress, own, on_j);
  }

  [[gnu::always_inline]] static void add_to(const PackTerms& t, double* const* at, int lanes) {
    Record<Terms, PackTerms>::add_to(t, at, lanes);
  }
};

}  // namespace

template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
void vector_rows(const PairArrays<Dim, Form>& arrays, std::size_t first, std::size_t last, const Viscosity& viscosity,
                 const PairStress& stress) {
  // a local copy: the stores of the rows cannot change its pointers
  const PressurePass<Dim, Kernel, Viscosity, Form, Symmetrisation> pass{arrays, viscosity, stress};
  run_rows<Dim, Kernel>(pass, first, last);
}

template <int Dim, class Kernel, class Symmetrisation, bool Normalised>
void strength_vector_rows(const StrengthArrays<Dim, Normalised>& arrays, std::size_t first, std::size_t last,
                          const StrengthPairStress& stress) {
  const StrengthPass<Dim, Kernel, Symmetrisation, Normalised> pass{arrays, stress};
  run_rows<Dim, Kernel>(pass, first, last);
}

// Every 2D and 3D combination a PairRates or a StrengthRates can be built
// with, from the registry's lists (physics/kernel.hpp: Kernels,
// physics/pair_terms.hpp: PressureForms, Symmetrisations; the velocity
// gradient's two sums): this function takes the address of each
// combination's vector_rows and strength_vector_rows, which makes this file compile them (and the only file: no
// other sees the definition). It has external linkage so that it is always
// emitted, and is never called (it would run AVX-512 code on any CPU); it
// uses no library template, so no AVX-512 copy of one can reach the link.
std::size_t list_vector_rows(void (**rows)(), std::size_t capacity) {
  std::size_t count = 0;
  const auto list_in = [&](auto dimension) {
    constexpr int Dim = decltype(dimension)::value;
    for_each_choice<Kernels>([&](auto* kernel) {
      using KernelEntry = std::remove_pointer_t<decltype(kernel)>;
      if constexpr (KernelEntry::choice.supports(Dim) && has_vector_rows<Dim, MonaghanViscosity>()) {
        using Kernel = typename KernelEntry::template type<Dim>;
        for_each_choice<PressureForms>([&](auto* form) {
          for_each_choice<Symmetrisations>([&](auto* symmetrisation) {
            using Form = std::remove_pointer_t<decltype(form)>;
            using Symmetrisation = std::remove_pointer_t<decltype(symmetrisation)>;
            if (count < capacity)
              rows[count] = reinterpret_cast<void (*)()>(
                  &vector_rows<Dim, Kernel, MonaghanViscosity, Form, Symmetrisation>);
            ++count;
          });
        });
        for_each_choice<Symmetrisations>([&](auto* symmetrisation) {
          using Symmetrisation = std::remove_pointer_t<decltype(symmetrisation)>;
          if (count + 1 < capacity) {
            rows[count] = reinterpret_cast<void (*)()>(&strength_vector_rows<Dim, Kernel, Symmetrisation, false>);
            rows[count + 1] = reinterpret_cast<void (*)()>(&strength_vector_rows<Dim, Kernel, Symmetrisation, true>);
          }
          count += 2;
        });
      }
    });
  };
  list_in(std::integral_constant<int, 2>{});
  list_in(std::integral_constant<int, 3>{});
  return count;
}

}  // namespace sph::physics
