#include "clothsim/spatial_hash.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace clothsim {
namespace {

constexpr int bits_per_axis = 21;
constexpr std::int64_t axis_limit = (std::int64_t{1} << (bits_per_axis - 1)) - 1;  // +-1,048,575 boxes

// floor(), not truncation: truncation would merge boxes -1 and 0.
// Far-away (or non-finite) coordinates are clamped into the outermost box.
std::uint64_t axis_bits(double coord, double box) {
  const double cell = std::floor(coord / box);
  std::int64_t c = 0;
  if (cell >= static_cast<double>(axis_limit)) c = axis_limit;
  else if (cell <= static_cast<double>(-axis_limit)) c = -axis_limit;
  else if (cell == cell) c = static_cast<std::int64_t>(cell);  // NaN stays in box 0
  return static_cast<std::uint64_t>(c + axis_limit + 1);       // 1 .. 2^21 - 1
}

}  // namespace

CellKey cell_key(double x, double y, double z, const Vec3& box_size) {
  return axis_bits(x, box_size.x()) | (axis_bits(y, box_size.y()) << bits_per_axis) |
         (axis_bits(z, box_size.z()) << (2 * bits_per_axis));
}

std::uint32_t SpatialHash::bucket(CellKey key) const {
  // splitmix64 finaliser: neighbouring boxes land in unrelated buckets.
  key ^= key >> 30;
  key *= 0xbf58476d1ce4e5b9ull;
  key ^= key >> 27;
  key *= 0x94d049bb133111ebull;
  key ^= key >> 31;
  return static_cast<std::uint32_t>(key) & mask_;
}

void SpatialHash::reserve(int particle_count) {
  // Twice as many buckets as masses keeps most buckets to one box.
  const std::uint32_t buckets = std::bit_ceil(static_cast<std::uint32_t>(std::max(2 * particle_count, 2)));
  mask_ = buckets - 1;
  key_.assign(particle_count, 0);
  entries_.assign(particle_count, 0);
  cell_start_.assign(buckets + 1, 0);
}

void SpatialHash::build(const Coords& position, const Vec3& box_size) {
  const int n = static_cast<int>(key_.size());
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  // count masses per bucket (shifted by one so the prefix sum gives starts)
  for (int i = 0; i < n; ++i) {
    key_[i] = cell_key(position[0][i], position[1][i], position[2][i], box_size);
    ++cell_start_[bucket(key_[i]) + 1];
  }
  for (std::size_t b = 1; b < cell_start_.size(); ++b) cell_start_[b] += cell_start_[b - 1];
  // scatter, walking masses backwards so each bucket lists them in increasing order
  for (int i = n - 1; i >= 0; --i) {
    const std::uint32_t b = bucket(key_[i]);
    entries_[--cell_start_[b + 1]] = i;
  }
  // cell_start_[b + 1] now holds bucket b's start; shift back to [b]
  for (std::size_t b = 0; b + 1 < cell_start_.size(); ++b) cell_start_[b] = cell_start_[b + 1];
  cell_start_.back() = n;
}

}  // namespace clothsim
