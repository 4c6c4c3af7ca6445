#pragma once
// Eight doubles (or 64-bit integers) in one vector register, through GCC's
// and clang's vector extensions: the step's hand-vectorised kernels use them
// where the auto-vectoriser gives up (short buckets, values carried between
// iterations). One AVX-512 register with -march=native, two or four narrower
// ones otherwise.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace clothsim {

using Lanes = double __attribute__((vector_size(8 * sizeof(double))));
using LaneBits = std::int64_t __attribute__((vector_size(8 * sizeof(double))));
using FloatLanes = float __attribute__((vector_size(8 * sizeof(float))));
constexpr int lane_count = 8;

// Unaligned loads and stores of a whole vector (memcpy: no aliasing rules broken).
template <class Vector, class T>
inline void load_lanes(Vector& v, const T* p) {
  std::memcpy(&v, p, sizeof v);
}

template <class Vector, class T>
inline void store_lanes(T* p, const Vector& v) {
  std::memcpy(p, &v, sizeof v);
}

// The lanes whose bit is set in `mask` read from / written to p[lane]; the
// others are neither read nor written (so a vector may end past an array, or
// run into slots another thread owns). Read lanes outside the mask are 0.
inline Lanes masked_load(const double* p, unsigned mask) {
#if defined(__AVX512F__)
  const __m512d r = _mm512_maskz_loadu_pd(static_cast<__mmask8>(mask), p);
  return reinterpret_cast<const Lanes&>(r);
#else
  Lanes r = {};
  for (int l = 0; l < lane_count; ++l)
    if (mask >> l & 1) r[l] = p[l];
  return r;
#endif
}

inline void masked_store(double* p, unsigned mask, const Lanes& v) {
#if defined(__AVX512F__)
  _mm512_mask_storeu_pd(p, static_cast<__mmask8>(mask), reinterpret_cast<const __m512d&>(v));
#else
  for (int l = 0; l < lane_count; ++l)
    if (mask >> l & 1) p[l] = v[l];
#endif
}

// s plus the lanes of v whose bit is set in `mask`, added left to right:
// where the other lanes hold -0.0 this is s + v[0] + ... + v[7], a scalar
// loop's rounding, to the bit (x + -0.0 is x, +0.0 and -0.0 included), with
// as many additions as lanes set. A vector of contacts mostly has one or two (200x200 fold: 91%).
inline double add_set_lanes_in_order(double s, const Lanes& v, unsigned mask) {
#if defined(__AVX512F__)
  // the set lanes packed to the front, -0.0 behind them
  const __m512d packed = _mm512_mask_compress_pd(_mm512_set1_pd(-0.0), static_cast<__mmask8>(mask),
                                                 reinterpret_cast<const __m512d&>(v));
  const Lanes& p = reinterpret_cast<const Lanes&>(packed);
  s = s + p[0] + p[1];
  for (int l = 2, n = std::popcount(mask); l < n; ++l) s += p[l];
  return s;
#else
  for (int l = 0; l < lane_count; ++l)
    if (mask >> l & 1) s += v[l];
  return s;
#endif
}

// Bit l set where lane l is set (all ones): a comparison's lanes as a mask.
// One instruction with AVX-512DQ; GCC extracts the lanes one by one otherwise.
[[gnu::always_inline]] inline unsigned lane_mask(const LaneBits& v) {
#if defined(__AVX512DQ__)
  return _mm512_movepi64_mask(reinterpret_cast<__m512i>(v));
#else
  unsigned bits = 0;
  for (int l = 0; l < lane_count; ++l) bits |= static_cast<unsigned>(v[l] & 1) << l;
  return bits;
#endif
}

// Bit l set where v[l] < limit and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_below(const Lanes& v, double limit, unsigned within) {
#if defined(__AVX512F__)
  // straight into a mask register (through LaneBits GCC ran each comparison
  // into a vector and back)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(v),
                                 _mm512_set1_pd(limit), _CMP_LT_OQ);
#else
  return lane_mask(v < limit) & within;
#endif
}

// Bit l set where a[l] < b[l] (false with a NaN) and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_less(const Lanes& a, const Lanes& b, unsigned within) {
#if defined(__AVX512F__)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(a),
                                 reinterpret_cast<const __m512d&>(b), _CMP_LT_OQ);
#else
  return lane_mask(a < b) & within;
#endif
}

// Bit l set where v[l] != 0.0 (NaN included) and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_nonzero(const Lanes& v, unsigned within) {
#if defined(__AVX512F__)
  return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512d&>(v),
                                 _mm512_setzero_pd(), _CMP_NEQ_UQ);
#else
  return lane_mask(v != 0.0) & within;
#endif
}

// Bit l set where v[l] == value and bit l of `within` is set.
[[gnu::always_inline]] inline unsigned lanes_equal(const LaneBits& v, std::int64_t value, unsigned within) {
#if defined(__AVX512F__)
  return _mm512_mask_cmpeq_epi64_mask(static_cast<__mmask8>(within), reinterpret_cast<const __m512i&>(v),
                                      _mm512_set1_epi64(value));
#else
  return lane_mask(v == value) & within;
#endif
}

// The lanes below `count` (0 <= count; all eight from 8 on).
inline unsigned lanes_before(int count) { return count >= lane_count ? 0xffu : (1u << count) - 1; }

// a[l] where bit l of `mask` is set, b[l] elsewhere.
[[gnu::always_inline]] inline Lanes lanes_where(unsigned mask, const Lanes& a, const Lanes& b) {
#if defined(__AVX512F__)
  const __m512d r = _mm512_mask_blend_pd(static_cast<__mmask8>(mask), reinterpret_cast<const __m512d&>(b),
                                         reinterpret_cast<const __m512d&>(a));
  return reinterpret_cast<const Lanes&>(r);
#else
  Lanes r;
  for (int l = 0; l < lane_count; ++l) r[l] = mask >> l & 1 ? a[l] : b[l];
  return r;
#endif
}

inline double square_root(double v) { return std::sqrt(v); }

// Lane by lane, correctly rounded as std::sqrt.
inline Lanes square_root(const Lanes& v) {
#if defined(__AVX512F__)
  // (the maskz form: GCC 12 warns of _mm512_sqrt_pd's undefined pass-through)
  const __m512d r = _mm512_maskz_sqrt_pd(0xff, reinterpret_cast<const __m512d&>(v));
  return reinterpret_cast<const Lanes&>(r);
#elif defined(__wasm_simd128__)
  // WebAssembly (the browser build): two lanes per instruction; the loop
  // below stays scalar there
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  Lanes r;
  for (int k = 0; k < lane_count; k += 2) {
    const Pair root = __builtin_wasm_sqrt_f64x2(Pair{v[k], v[k + 1]});
    r[k] = root[0], r[k + 1] = root[1];
  }
  return r;
#else
  Lanes r;
  for (int l = 0; l < lane_count; ++l) r[l] = std::sqrt(v[l]);
  return r;
#endif
}

// Lanes first .. 7 of a, then lanes 0 .. first - 1 of b (0 <= first < 8):
// eight consecutive values of two consecutive vectors.
inline Lanes joined_lanes(const Lanes& a, const Lanes& b, int first) {
#if defined(__AVX512F__)
  const __m512i index = _mm512_add_epi64(_mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0), _mm512_set1_epi64(first));
  const __m512d r = _mm512_permutex2var_pd(reinterpret_cast<const __m512d&>(a), index, reinterpret_cast<const __m512d&>(b));
  return reinterpret_cast<const Lanes&>(r);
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

}  // namespace clothsim
