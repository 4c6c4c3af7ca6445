#include "clothsim/spatial_hash.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace clothsim {
namespace {

constexpr int bits_per_axis = 21;
constexpr std::int64_t axis_limit = (std::int64_t{1} << (bits_per_axis - 1)) - 1;  // +-1,048,575 boxes

// floor(), not truncation: truncation would merge boxes -1 and 0.
// Far-away coordinates are clamped into the outermost box; NaN lands in box 0.
// Branch-free so the key loop vectorises.
inline std::uint64_t axis_bits(double coord, double box) {
  double cell = std::floor(coord / box);
  cell = cell == cell ? cell : 0.0;
  cell = std::min(std::max(cell, -double(axis_limit)), double(axis_limit));
  const std::int32_t c = static_cast<std::int32_t>(cell) + static_cast<std::int32_t>(axis_limit + 1);
  return static_cast<std::uint32_t>(c);  // 1 .. 2^21 - 1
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

}  // namespace

CellKey cell_key(double x, double y, double z, const Vec3& box_size) {
  return axis_bits(x, box_size.x()) | (axis_bits(y, box_size.y()) << bits_per_axis) |
         (axis_bits(z, box_size.z()) << (2 * bits_per_axis));
}

std::uint32_t SpatialHash::bucket(CellKey key) const { return static_cast<std::uint32_t>(mix(key)) & mask_; }

void SpatialHash::reserve(int particle_count, int max_parts) {
  // At least as many buckets as masses: a box holds about nine masses of a
  // flat cloth, so buckets outnumber boxes and few buckets hold two boxes.
  const std::uint32_t buckets = std::bit_ceil(static_cast<std::uint32_t>(std::max(particle_count, 2)));
  mask_ = buckets - 1;
  key_.assign(particle_count, 0);
  bucket_of_.assign(particle_count, 0);
  entries_.assign(particle_count, 0);
  bucket_begin_.assign(buckets, 0);
  bucket_end_.assign(buckets, 0);
  used_.assign(std::min<std::size_t>(buckets, particle_count), 0);
  used_count_ = 0;
  for (auto& axis : sorted_position_) axis.assign(particle_count + sorted_padding, 0.0);
  sorted_key_.assign(particle_count + sorted_padding, 0);
  crowded_.assign(used_.size(), 0);
  crowded_work_.assign(used_.size() + 1, 0);
  crowded_count_ = 0;
  const int parts = std::max(max_parts, 1);
  part_cursor_.assign(parts, std::vector<int>(buckets, 0));
  first_used_.assign(parts, std::vector<int>(particle_count, 0));
  first_used_count_.assign(parts, 0);
}

namespace {

void keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                      double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                      std::uint32_t* __restrict bucket, int begin, int end) {
  for (int i = begin; i < end; ++i)
    key[i] = axis_bits(x[i], bx) | (axis_bits(y[i], by) << bits_per_axis) | (axis_bits(z[i], bz) << (2 * bits_per_axis));
  for (int i = begin; i < end; ++i) bucket[i] = static_cast<std::uint32_t>(mix(key[i])) & mask;
}

}  // namespace

void SpatialHash::compute_keys(const Coords& position, const Vec3& box_size, int begin, int end) {
  keys_and_buckets(position[0].data(), position[1].data(), position[2].data(), box_size.x(), box_size.y(),
                   box_size.z(), mask_, key_.data(), bucket_of_.data(), begin, end);
}

void SpatialHash::count_range(int part, int begin, int end) {
  int* count = part_cursor_[part].data();
  // the part's cursors of its last build are the only non-zero counts
  const std::vector<int>& previous = first_used_[part];
  for (int k = 0; k < first_used_count_[part]; ++k) count[previous[k]] = 0;
  int* first = first_used_[part].data();
  int used = 0;
  for (int i = begin; i < end; ++i) {
    const std::uint32_t b = bucket_of_[i];
    first[used] = static_cast<int>(b);
    used += count[b]++ == 0;  // branch-free append of a bucket new to this part
  }
  first_used_count_[part] = used;
}

void SpatialHash::place_buckets(int parts) {
  // the buckets of the last build become unused again
  for (int k = 0; k < used_count_; ++k) bucket_begin_[used_[k]] = bucket_end_[used_[k]] = 0;
  used_count_ = 0;
  crowded_count_ = 0;
  // each used bucket starts after every mass of the buckets placed before it;
  // within it, part p's masses come after those of parts 0 .. p - 1, so it
  // lists its masses in increasing order. Counts become write cursors.
  int running = 0;
  for (int p = 0; p < parts; ++p) {
    for (int k = 0; k < first_used_count_[p]; ++k) {
      const int b = first_used_[p][k];
      if (bucket_end_[b] > 0) continue;  // an earlier part placed it
      const int start = running;
      for (int q = p; q < parts; ++q) {  // parts before p have no mass in b
        const int count = part_cursor_[q][b];
        part_cursor_[q][b] = count > 0 ? running : 0;  // zero stays zero (count_range resets only its own)
        running += count;
      }
      bucket_begin_[b] = start;
      bucket_end_[b] = running;
      used_[used_count_++] = b;
      const long long size = running - start;
      crowded_[crowded_count_] = b;
      crowded_work_[crowded_count_ + 1] = crowded_work_[crowded_count_] + size * size;
      crowded_count_ += size >= 2;  // branch-free append
    }
  }
}

SpatialHash::Range SpatialHash::crowded_share(int part, int parts) const {
  // the pairs of a bucket of c masses grow as c^2: cut where the sums of c^2 are equal
  const long long total = crowded_work_[crowded_count_];
  auto cut = [&](int p) {
    if (p == parts) return crowded_count_;
    const long long* first = crowded_work_.data();
    return static_cast<int>(std::lower_bound(first, first + crowded_count_, total * p / parts) - first);
  };
  return {cut(part), cut(part + 1)};
}

void SpatialHash::scatter_range(int part, const Coords& position, int begin, int end) {
  int* cursor = part_cursor_[part].data();
  for (int i = begin; i < end; ++i) {
    const int e = cursor[bucket_of_[i]]++;
    entries_[e] = i;
    // positions and keys go along, so a bucket's are contiguous for the kernel
    for (int axis = 0; axis < 3; ++axis) sorted_position_[axis][e] = position[axis][i];
    sorted_key_[e] = key_[i];
  }
}

void SpatialHash::build(const Coords& position, const Vec3& box_size) {
  const int n = static_cast<int>(key_.size());
  compute_keys(position, box_size, 0, n);
  count_range(0, 0, n);
  place_buckets(1);
  scatter_range(0, position, 0, n);
}

}  // namespace clothsim
