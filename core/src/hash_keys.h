#pragma once
// The spatial hash's box keys and buckets (spatial_hash.h): the formulas,
// shared by spatial_hash.cpp and the key kernel, and that kernel,
// keys_and_buckets(), compiled once per SIMD target (hash_keys.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "clothsim/spatial_hash.h"

namespace clothsim {
namespace hash_keys {

constexpr int bits_per_axis = 21;
constexpr std::int64_t axis_limit = (std::int64_t{1} << (bits_per_axis - 1)) - 1;  // +-1,048,575 boxes

// floor(), not truncation: truncation would merge boxes -1 and 0.
// Far-away coordinates are clamped into the outermost box; NaN lands in box 0.
// Branch-free so the key loop vectorises.
inline std::uint64_t axis_bits(double coord, double box) {
  double cell = std::floor(coord / box);
  cell = cell == cell ? cell : 0.0;
  cell = std::min(std::max(cell, -double(axis_limit)), double(axis_limit));
  // straight to 64 bits (one conversion per lane with AVX-512DQ; through 32
  // bits the vectorised loop widened and shuffled every lane)
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(cell) + (axis_limit + 1));  // 1 .. 2^21 - 1
}

// splitmix64 finaliser: neighbouring boxes land in unrelated buckets.
inline std::uint64_t mix(std::uint64_t key) {
  key ^= key >> 30;
  key *= 0xbf58476d1ce4e5b9ull;
  key ^= key >> 27;
  key *= 0x94d049bb133111ebull;
  key ^= key >> 31;
  return key;
}

// The bucket of a box: boxes in one 2 x 2 x 2 block share a run of eight
// neighbouring buckets (their low coordinate bits pick which), and blocks are
// scattered by mix(). Masses next to each other in the grid then hit the
// bucket tables a cache line at a time instead of at random.
constexpr CellKey low_bits = CellKey{1} | (CellKey{1} << bits_per_axis) | (CellKey{1} << (2 * bits_per_axis));
inline std::uint32_t bucket_of(CellKey key, std::uint32_t mask) {
  const auto local = static_cast<std::uint32_t>((key & 1) | ((key >> (bits_per_axis - 1)) & 2) |
                                                ((key >> (2 * bits_per_axis - 2)) & 4));
  return ((static_cast<std::uint32_t>(mix(key & ~low_bits)) << 3) | local) & mask;
}

}  // namespace hash_keys

// Masses [begin, end): their box keys into key[] and buckets into bucket[];
// returns how many masses changed box.
int keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                     double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                     std::uint32_t* __restrict bucket, int begin, int end);

}  // namespace clothsim
