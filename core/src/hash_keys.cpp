// The spatial hash's key loop (hash_keys.h): a kernel file, compiled once per
// SIMD target, so the floor, clamp and conversions run in the target's vectors.
#include "hash_keys.h"

#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN
using namespace ::clothsim::hash_keys;

int keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                     double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                     std::uint32_t* __restrict bucket, int begin, int end) {
  int changed = 0;
  for (int i = begin; i < end; ++i) {
    const CellKey k = axis_bits(x[i], bx) | (axis_bits(y[i], by) << bits_per_axis) |
                      (axis_bits(z[i], bz) << (2 * bits_per_axis));
    changed += k != key[i];
    key[i] = k;
  }
  for (int i = begin; i < end; ++i) bucket[i] = bucket_of(key[i], mask);
  return changed;
}

CLOTHSIM_SIMD_END
