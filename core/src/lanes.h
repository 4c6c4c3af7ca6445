#pragma once
// A vector of doubles (or 64-bit integers), through GCC's and clang's vector
// extensions: the step's hand-vectorised kernels use them where the
// auto-vectoriser gives up (short buckets, values carried between
// iterations). Eight lanes, one AVX-512 register, on the avx512 target; four
// below it, one AVX register on avx2 and two SSE ones on sse4 and sse2 (with
// eight the fused force kernel's live vectors outgrow the 16 registers and
// spill); eight on the generic targets (simd_target.h). The kernels are
// written over lane_count: each lane is one mass, spring or pair, summed in
// the same order at any width, and each function below has the same lanes'
// results on every target.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

#if defined(CLOTHSIM_SIMD_AVX2) && !defined(CLOTHSIM_SIMD_AVX512)
#define CLOTHSIM_LANES_ONE_AVX_REGISTER 1
#define CLOTHSIM_LANE_COUNT 4
#elif defined(__SSE2__) && !defined(CLOTHSIM_SIMD_AVX2)
#define CLOTHSIM_LANE_COUNT 4
#else
#define CLOTHSIM_LANE_COUNT 8
#endif
constexpr int lane_count = CLOTHSIM_LANE_COUNT;
using Lanes = double __attribute__((vector_size(lane_count * sizeof(double))));
using LaneBits = std::int64_t __attribute__((vector_size(lane_count * sizeof(double))));
using FloatLanes = float __attribute__((vector_size(lane_count * sizeof(float))));
// The mask with a bit for every lane.
constexpr unsigned all_lanes = (1u << lane_count) - 1;

// Unaligned loads and stores of a whole vector (memcpy: no aliasing rules broken).
template <class Vector, class T>
inline void load_lanes(Vector& v, const T* p) {
  std::memcpy(&v, p, sizeof v);
}

template <class Vector, class T>
inline void store_lanes(T* p, const Vector& v) {
  std::memcpy(p, &v, sizeof v);
}

#if defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
// A vector as its AVX register and back, and mask bits as lanes of all ones
// (the form the AVX2 masked and blend instructions take).
inline __m256d as_register(const Lanes& v) { return reinterpret_cast<const __m256d&>(v); }
inline Lanes from_register(__m256d r) { return reinterpret_cast<const Lanes&>(r); }
inline __m256i bits_as_lanes(unsigned bits) {
  const __m256i each = _mm256_set_epi64x(8, 4, 2, 1);
  return _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(bits), each), each);
}
#endif

// Below AVX-512, GCC lowers a vector comparison lane by lane through scalar
// registers; the comparisons are written per register instead: one AVX one
// or two SSE2 ones, with the same ordered / unordered semantics.
#if defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
#define CLOTHSIM_LANES_BY_REGISTER 1
using Register = __m256d;
constexpr int register_lanes = 4;
inline Register broadcast(double v) { return _mm256_set1_pd(v); }
inline Register less_than(Register a, Register b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline Register not_equal(Register a, Register b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ); }
inline Register bits_and(Register a, Register b) { return _mm256_and_pd(a, b); }
inline Register equal_int64(Register a, std::int64_t v) {
  return _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_castpd_si256(a), _mm256_set1_epi64x(v)));
}
inline unsigned sign_bits(Register r) { return static_cast<unsigned>(_mm256_movemask_pd(r)); }
#elif defined(__SSE2__) && !defined(CLOTHSIM_SIMD_AVX512)
#define CLOTHSIM_LANES_BY_REGISTER 1
using Register = __m128d;
constexpr int register_lanes = 2;
inline Register broadcast(double v) { return _mm_set1_pd(v); }
inline Register less_than(Register a, Register b) { return _mm_cmplt_pd(a, b); }
inline Register not_equal(Register a, Register b) { return _mm_cmpneq_pd(a, b); }
inline Register bits_and(Register a, Register b) { return _mm_and_pd(a, b); }
inline Register equal_int64(Register a, std::int64_t v) {
  // both 32-bit halves equal (SSE2 compares 32 bits at a time)
  const __m128i e = _mm_cmpeq_epi32(_mm_castpd_si128(a), _mm_set1_epi64x(v));
  return _mm_castsi128_pd(_mm_and_si128(e, _mm_shuffle_epi32(e, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline unsigned sign_bits(Register r) { return static_cast<unsigned>(_mm_movemask_pd(r)); }
#endif

#if defined(CLOTHSIM_LANES_BY_REGISTER)
constexpr int registers_per_vector = lane_count / register_lanes;
template <class Vector>
[[gnu::always_inline]] inline const Register* registers_of(const Vector& v) {
  return reinterpret_cast<const Register*>(&v);
}
// Bit l set where lane l of register_test(r) (r = 0, 1, ...) is all ones.
template <class Test>
[[gnu::always_inline]] inline unsigned mask_of(Test register_test) {
  unsigned bits = 0;
  for (int r = 0; r < registers_per_vector; ++r) bits |= sign_bits(register_test(r)) << (r * register_lanes);
  return bits;
}
#endif

// The lanes whose bit is set in `mask` read from / written to p[lane]; the
// others are neither read nor written (so a vector may end past an array, or
// run into slots another thread owns). Read lanes outside the mask are 0.
inline Lanes masked_load(const double* p, unsigned mask) {
#if defined(CLOTHSIM_SIMD_AVX512)
  const __m512d r = _mm512_maskz_loadu_pd(static_cast<__mmask8>(mask), p);
  return reinterpret_cast<const Lanes&>(r);
#elif defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  return from_register(_mm256_maskload_pd(p, bits_as_lanes(mask)));
#else
  Lanes r = {};
  for (unsigned m = mask & all_lanes; m != 0; m &= m - 1) r[std::countr_zero(m)] = p[std::countr_zero(m)];
  return r;
#endif
}

inline void masked_store(double* p, unsigned mask, const Lanes& v) {
#if defined(CLOTHSIM_SIMD_AVX512)
  _mm512_mask_storeu_pd(p, static_cast<__mmask8>(mask), reinterpret_cast<const __m512d&>(v));
#elif defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  _mm256_maskstore_pd(p, bits_as_lanes(mask), as_register(v));
#else
  for (unsigned m = mask & all_lanes; m != 0; m &= m - 1) p[std::countr_zero(m)] = v[std::countr_zero(m)];
#endif
}

// s plus the lanes of v whose bit is set in `mask`, added left to right:
// where the other lanes hold -0.0 this is s + v[0] + v[1] + ..., a scalar
// loop's rounding, to the bit (x + -0.0 is x, +0.0 and -0.0 included), with
// as many additions as lanes set. A vector of contacts mostly has one or two (200x200 fold: 91%).
inline double add_set_lanes_in_order(double s, const Lanes& v, unsigned mask) {
#if defined(CLOTHSIM_SIMD_AVX512)
  // the set lanes packed to the front, -0.0 behind them
  const __m512d packed = _mm512_mask_compress_pd(_mm512_set1_pd(-0.0), static_cast<__mmask8>(mask),
                                                 reinterpret_cast<const __m512d&>(v));
  const Lanes& p = reinterpret_cast<const Lanes&>(packed);
  s = s + p[0] + p[1];
  for (int l = 2, n = std::popcount(mask); l < n; ++l) s += p[l];
  return s;
#else
  for (unsigned m = mask & all_lanes; m != 0; m &= m - 1) s += v[std::countr_zero(m)];
  return s;
#endif
}

// Bit l set where lane l is set (all ones): a comparison's lanes as a mask.
// One instruction with AVX-512DQ, a sign-bit gather per register below it
// (GCC would extract the lanes one by one).
[[gnu::always_inline]] inline unsigned lane_mask(const LaneBits& v) {
#if defined(CLOTHSIM_SIMD_AVX512)
  return _mm512_movepi64_mask(reinterpret_cast<__m512i>(v));
#elif defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  return static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<const __m256d&>(v)));
#elif defined(__SSE2__)
  return mask_of([&](int r) { return registers_of(v)[r]; });
#elif defined(__wasm_simd128__)
  // WebAssembly: one bitmask per pair of lanes (clang keeps the lane-by-lane
  // loop below a loop, through memory)
  return __builtin_wasm_bitmask_i64x2(__builtin_shufflevector(v, v, 0, 1)) |
         __builtin_wasm_bitmask_i64x2(__builtin_shufflevector(v, v, 2, 3)) << 2 |
         __builtin_wasm_bitmask_i64x2(__builtin_shufflevector(v, v, 4, 5)) << 4 |
         __builtin_wasm_bitmask_i64x2(__builtin_shufflevector(v, v, 6, 7)) << 6;
#else
  unsigned bits = 0;
  for (int l = 0; l < lane_count; ++l) bits |= static_cast<unsigned>(v[l] & 1) << l;
  return bits;
#endif
}

// Bit l set where v[l] < limit and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_below(const Lanes& v, double limit, unsigned within) {
#if defined(CLOTHSIM_SIMD_AVX512)
  // straight into a mask register (through LaneBits GCC ran each comparison
  // into a vector and back)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(v),
                                 _mm512_set1_pd(limit), _CMP_LT_OQ);
#elif defined(CLOTHSIM_LANES_BY_REGISTER)
  const Register l = broadcast(limit);
  return mask_of([&](int r) { return less_than(registers_of(v)[r], l); }) & within;
#else
  return lane_mask(v < limit) & within;
#endif
}

// Bit l set where a[l] < b[l] (false with a NaN) and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_less(const Lanes& a, const Lanes& b, unsigned within) {
#if defined(CLOTHSIM_SIMD_AVX512)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(a),
                                 reinterpret_cast<const __m512d&>(b), _CMP_LT_OQ);
#elif defined(CLOTHSIM_LANES_BY_REGISTER)
  return mask_of([&](int r) { return less_than(registers_of(a)[r], registers_of(b)[r]); }) & within;
#else
  return lane_mask(a < b) & within;
#endif
}

// Bit l set where v[l] != 0.0 (NaN included) and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_nonzero(const Lanes& v, unsigned within) {
#if defined(CLOTHSIM_SIMD_AVX512)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(v),
                                 _mm512_setzero_pd(), _CMP_NEQ_UQ);
#elif defined(CLOTHSIM_LANES_BY_REGISTER)
  return mask_of([&](int r) { return not_equal(registers_of(v)[r], broadcast(0.0)); }) & within;
#else
  return lane_mask(v != 0.0) & within;
#endif
}

// Bit l set where v[l] == value and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_equal(const LaneBits& v, std::int64_t value, unsigned within) {
#if defined(CLOTHSIM_SIMD_AVX512)
  return _mm512_mask_cmpeq_epi64_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512i&>(v),
                                      _mm512_set1_epi64(value));
#elif defined(CLOTHSIM_LANES_BY_REGISTER)
  return mask_of([&](int r) { return equal_int64(registers_of(v)[r], value); }) & within;
#else
  return lane_mask(v == value) & within;
#endif
}

// The lanes below `count` (0 <= count; all of them from lane_count on).
inline unsigned lanes_before(int count) { return count >= lane_count ? all_lanes : (1u << count) - 1; }

// a[l] where bit l of `mask` is set, b[l] elsewhere.
[[gnu::always_inline]] inline Lanes lanes_where(unsigned mask, const Lanes& a, const Lanes& b) {
#if defined(CLOTHSIM_SIMD_AVX512)
  const __m512d r = _mm512_mask_blend_pd(static_cast<__mmask8>(mask), reinterpret_cast<const __m512d&>(b),
                                         reinterpret_cast<const __m512d&>(a));
  return reinterpret_cast<const Lanes&>(r);
#elif defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  return from_register(
      _mm256_blendv_pd(as_register(b), as_register(a), _mm256_castsi256_pd(bits_as_lanes(mask))));
#elif defined(__SSE2__)
  Lanes r;
  __m128d* out = reinterpret_cast<__m128d*>(&r);
  for (int k = 0; k < registers_per_vector; ++k) {
    const unsigned two = mask >> (2 * k);
    const __m128d m = _mm_castsi128_pd(_mm_set_epi64x(-std::int64_t(two >> 1 & 1), -std::int64_t(two & 1)));
    out[k] = _mm_or_pd(_mm_and_pd(m, registers_of(a)[k]), _mm_andnot_pd(m, registers_of(b)[k]));
  }
  return r;
#elif defined(__wasm_simd128__)
  // WebAssembly: the mask's bits as lanes of all ones, then one select
  const LaneBits bit = {1, 2, 4, 8, 16, 32, 64, 128};
  return ((LaneBits{} + mask) & bit) != 0 ? a : b;
#else
  Lanes r;
  for (int l = 0; l < lane_count; ++l) r[l] = mask >> l & 1 ? a[l] : b[l];
  return r;
#endif
}

// v where cond > 0.0, +0.0 elsewhere (NaN included): an AND with the
// comparison, per register below AVX-512.
inline double where_positive(double cond, double v) { return cond > 0.0 ? v : 0.0; }
[[gnu::always_inline]] inline Lanes where_positive(const Lanes& cond, const Lanes& v) {
#if defined(CLOTHSIM_SIMD_AVX512)
  return cond > 0.0 ? v : Lanes{};
#elif defined(CLOTHSIM_LANES_BY_REGISTER)
  Lanes r;
  Register* out = reinterpret_cast<Register*>(&r);
  for (int k = 0; k < registers_per_vector; ++k)
    out[k] = bits_and(registers_of(v)[k], less_than(broadcast(0.0), registers_of(cond)[k]));
  return r;
#else
  return cond > 0.0 ? v : Lanes{};
#endif
}

// Each float as a double (exact).
[[gnu::always_inline]] inline Lanes widened(const FloatLanes& v) {
#if defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  // one instruction (GCC 12 converted the vector a half at a time, through memory)
  return from_register(_mm256_cvtps_pd(reinterpret_cast<const __m128&>(v)));
#else
  return __builtin_convertvector(v, Lanes);
#endif
}

inline double square_root(double v) { return std::sqrt(v); }

// Lane by lane, correctly rounded as std::sqrt.
inline Lanes square_root(const Lanes& v) {
#if defined(CLOTHSIM_SIMD_AVX512)
  // (the maskz form: GCC 12 warns of _mm512_sqrt_pd's undefined pass-through)
  const __m512d r = _mm512_maskz_sqrt_pd(0xff, reinterpret_cast<const __m512d&>(v));
  return reinterpret_cast<const Lanes&>(r);
#elif defined(CLOTHSIM_LANES_ONE_AVX_REGISTER)
  return from_register(_mm256_sqrt_pd(as_register(v)));
#elif defined(__SSE2__)
  Lanes r;
  const __m128d* q = reinterpret_cast<const __m128d*>(&v);
  __m128d* out = reinterpret_cast<__m128d*>(&r);
  for (int h = 0; h < registers_per_vector; ++h) out[h] = _mm_sqrt_pd(q[h]);
  return r;
#elif defined(__wasm_simd128__)
  // WebAssembly (the browser build): two lanes per instruction, split and
  // joined by constant shuffles (a loop over the pairs indexes the vector
  // through memory)
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  const Pair r0 = __builtin_wasm_sqrt_f64x2(__builtin_shufflevector(v, v, 0, 1));
  const Pair r1 = __builtin_wasm_sqrt_f64x2(__builtin_shufflevector(v, v, 2, 3));
  const Pair r2 = __builtin_wasm_sqrt_f64x2(__builtin_shufflevector(v, v, 4, 5));
  const Pair r3 = __builtin_wasm_sqrt_f64x2(__builtin_shufflevector(v, v, 6, 7));
  return __builtin_shufflevector(__builtin_shufflevector(r0, r1, 0, 1, 2, 3),
                                 __builtin_shufflevector(r2, r3, 0, 1, 2, 3), 0, 1, 2, 3, 4, 5, 6, 7);
#else
  Lanes r;
  for (int l = 0; l < lane_count; ++l) r[l] = std::sqrt(v[l]);
  return r;
#endif
}

// Lanes first .. lane_count - 1 of a, then lanes 0 .. first - 1 of b
// (0 <= first < lane_count): lane_count consecutive values of two
// consecutive vectors.
inline Lanes joined_lanes(const Lanes& a, const Lanes& b, int first) {
#if defined(CLOTHSIM_SIMD_AVX512)
  const __m512i index = _mm512_add_epi64(_mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0), _mm512_set1_epi64(first));
  const __m512d r = _mm512_permutex2var_pd(reinterpret_cast<const __m512d&>(a), index, reinterpret_cast<const __m512d&>(b));
  return reinterpret_cast<const Lanes&>(r);
#elif defined(__GNUC__) && !defined(__clang__)
  // (first is a constant where the kernels call this: GCC then picks the shuffles)
#if CLOTHSIM_LANE_COUNT == 4
  return __builtin_shuffle(a, b, LaneBits{0, 1, 2, 3} + first);
#else
  return __builtin_shuffle(a, b, LaneBits{0, 1, 2, 3, 4, 5, 6, 7} + first);
#endif
#else
#if defined(__wasm_simd128__)
  // the browser build: shuffles for the row families' shifts, not a lane-by-lane select
  if (first == 1) return __builtin_shufflevector(a, b, 1, 2, 3, 4, 5, 6, 7, 8);
  if (first == 2) return __builtin_shufflevector(a, b, 2, 3, 4, 5, 6, 7, 8, 9);
#endif
  Lanes r;
  for (int l = 0; l < lane_count; ++l) r[l] = l + first < lane_count ? a[l + first] : b[l + first - lane_count];
  return r;
#endif
}

CLOTHSIM_SIMD_END
