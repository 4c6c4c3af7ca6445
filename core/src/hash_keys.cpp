// The spatial hash's key loop (hash_keys.h): a kernel file, compiled once per
// SIMD target, so the floor, clamp and conversions run in the target's vectors.
#include "hash_keys.h"

#include <bit>

#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN
using namespace ::clothsim::hash_keys;

#if defined(CLOTHSIM_SIMD_AVX2) && !defined(CLOTHSIM_SIMD_AVX512)
namespace {

// axis_bits() of four coordinates. AVX2 converts doubles to 32-bit integers
// only (GCC left the whole loop scalar); the clamped box index is a whole
// number within +-2^20, which that conversion gives exactly.
inline __m256i axis_bits4(__m256d coord, double box) {
  __m256d cell = _mm256_floor_pd(_mm256_div_pd(coord, _mm256_set1_pd(box)));
  cell = _mm256_and_pd(cell, _mm256_cmp_pd(cell, cell, _CMP_ORD_Q));  // NaN: box 0
  cell = _mm256_min_pd(_mm256_max_pd(cell, _mm256_set1_pd(-double(axis_limit))),
                       _mm256_set1_pd(double(axis_limit)));
  return _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(cell)),
                          _mm256_set1_epi64x(axis_limit + 1));
}

// Masses [begin, end) four at a time (the rest left to the caller): their
// keys into key[]; returns how many changed.
int keys_by_four(const double* x, const double* y, const double* z, double bx, double by, double bz,
                 CellKey* key, int begin, int end) {
  int changed = 0;
  for (int i = begin; i + 4 <= end; i += 4) {
    const __m256i k = _mm256_or_si256(
        _mm256_or_si256(axis_bits4(_mm256_loadu_pd(x + i), bx),
                        _mm256_slli_epi64(axis_bits4(_mm256_loadu_pd(y + i), by), bits_per_axis)),
        _mm256_slli_epi64(axis_bits4(_mm256_loadu_pd(z + i), bz), 2 * bits_per_axis));
    __m256i* slot = reinterpret_cast<__m256i*>(key + i);
    const __m256i same = _mm256_cmpeq_epi64(k, _mm256_loadu_si256(slot));
    changed += 4 - std::popcount(static_cast<unsigned>(_mm256_movemask_pd(_mm256_castsi256_pd(same))));
    _mm256_storeu_si256(slot, k);
  }
  return changed;
}

}  // namespace
#endif

int keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                     double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                     std::uint32_t* __restrict bucket, int begin, int end) {
  int changed = 0;
  int i = begin;
#if defined(CLOTHSIM_SIMD_AVX2) && !defined(CLOTHSIM_SIMD_AVX512)
  changed += keys_by_four(x, y, z, bx, by, bz, key, begin, end);
  i = begin + (end - begin) / 4 * 4;
#endif
  for (; i < end; ++i) {
    const CellKey k = axis_bits(x[i], bx) | (axis_bits(y[i], by) << bits_per_axis) |
                      (axis_bits(z[i], bz) << (2 * bits_per_axis));
    changed += k != key[i];
    key[i] = k;
  }
  for (int i = begin; i < end; ++i) bucket[i] = bucket_of(key[i], mask);
  return changed;
}

CLOTHSIM_SIMD_END
