// The machine's throughputs behind the pair loop's floor (perf/README.md, "The
// pair loop against the machine"): the clock from a chain of dependent integer
// adds (one cycle each), then cycles per instruction of a few AVX-512
// instructions, 12 independent chains in registers. Not built by CMake:
//   g++ -O2 -mavx512f -mavx512dq -mavx512vl perf/throughput.cpp -o /tmp/throughput && /tmp/throughput
#include <immintrin.h>

#include <chrono>
#include <cstdio>

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

#define REP12(S) S(0) S(1) S(2) S(3) S(4) S(5) S(6) S(7) S(8) S(9) S(10) S(11)
#define DECLARE(k) __m512d a##k = _mm512_set1_pd(1.0 + k * 0.01);
#define SINK(k) sink += _mm512_reduce_add_pd(a##k);
#define BENCH(NAME, OP)                                                                                     \
  {                                                                                                         \
    REP12(DECLARE)                                                                                          \
    const long repeats = 20000000;                                                                          \
    const double start = now();                                                                             \
    for (long i = 0; i < repeats; ++i) {                                                                    \
      REP12(OP)                                                                                             \
    }                                                                                                       \
    const double seconds = now() - start;                                                                   \
    double sink = 0;                                                                                        \
    REP12(SINK)                                                                                             \
    std::printf("%-30s %.2f cycles each%s\n", NAME, seconds* hz / (12.0 * repeats), sink == 42 ? "!" : ""); \
  }

int main() {
  const long adds = 200000000;
  long x = 1;
  const double start = now();
  for (long i = 0; i < adds; ++i)
    asm volatile("add %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\tadd %1, %0" : "+r"(x) : "r"(i));
  const double hz = 4.0 * adds / (now() - start);
  std::printf("clock ~ %.2f GHz (dependent integer adds)\n", hz / 1e9);
  const __m512d b = _mm512_set1_pd(0.999999), c = _mm512_set1_pd(1e-7);
  const __m512i index = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
  alignas(64) static double memory[128];
  for (double& m : memory) m = 1.0;
#define DIV(k) a##k = _mm512_div_pd(b, a##k);
#define SQRT(k) a##k = _mm512_sqrt_pd(a##k);
#define FMA(k) a##k = _mm512_fmadd_pd(a##k, b, c);
#define ADD(k) a##k = _mm512_add_pd(a##k, c);
#define PERMUTE(k) a##k = _mm512_permutex2var_pd(a##k, index, b);
#define UNPACK(k) a##k = _mm512_unpacklo_pd(a##k, b);
#define LOAD(k)                                               \
  a##k = _mm512_add_pd(a##k, _mm512_load_pd(memory + 8 * k)); \
  asm volatile("" ::: "memory");
  BENCH("vdivpd zmm", DIV)
  BENCH("vsqrtpd zmm", SQRT)
  BENCH("vfmadd231pd zmm", FMA)
  BENCH("vaddpd zmm", ADD)
  BENCH("vpermt2pd zmm", PERMUTE)
  BENCH("vunpcklpd zmm", UNPACK)
  BENCH("vaddpd zmm + 64-byte L1 load", LOAD)
}
