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

}  // namespace

CellKey cell_key(double x, double y, double z, const Vec3& box_size) {
  return axis_bits(x, box_size.x()) | (axis_bits(y, box_size.y()) << bits_per_axis) |
         (axis_bits(z, box_size.z()) << (2 * bits_per_axis));
}

std::uint32_t SpatialHash::bucket(CellKey key) const { return bucket_of(key, mask_); }

void SpatialHash::reserve(int particle_count) {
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
  crowded_.assign(used_.size(), Range{0, 0});
  crowded_work_.assign(used_.size() + 1, 0);
  crowded_count_ = 0;
  cursor_.assign(buckets, 0);
  boxes_changed_.store(0, std::memory_order_relaxed);
  sorted_ = false;
  first_used_.assign(particle_count, 0);
  first_used_count_ = 0;
}

namespace {

// Returns how many masses changed box.
int keys_and_buckets(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                     double bx, double by, double bz, std::uint32_t mask, CellKey* __restrict key,
                     std::uint32_t* __restrict bucket, int begin, int end) {
  int changed = 0;
  for (int i = begin; i < end; ++i) {
    const CellKey k =
        axis_bits(x[i], bx) | (axis_bits(y[i], by) << bits_per_axis) | (axis_bits(z[i], bz) << (2 * bits_per_axis));
    changed += k != key[i];
    key[i] = k;
  }
  for (int i = begin; i < end; ++i) bucket[i] = bucket_of(key[i], mask);
  return changed;
}

}  // namespace

int SpatialHash::compute_keys(const Coords& position, const Vec3& box_size, int begin, int end) {
  const int changed = keys_and_buckets(position[0].data(), position[1].data(), position[2].data(), box_size.x(),
                                       box_size.y(), box_size.z(), mask_, key_.data(), bucket_of_.data(), begin, end);
  boxes_changed_.fetch_add(changed, std::memory_order_relaxed);  // sort() runs after a barrier or on this thread
  return changed;
}

void SpatialHash::count_buckets() {
  int* count = cursor_.data();
  // the cursors of the last build are the only non-zero counts
  for (int k = 0; k < first_used_count_; ++k) count[first_used_[k]] = 0;
  int* first = first_used_.data();
  int used = 0;
  for (std::uint32_t b : bucket_of_) {
    first[used] = static_cast<int>(b);
    used += count[b]++ == 0;  // branch-free append of a bucket new to this build
  }
  first_used_count_ = used;
}

void SpatialHash::place_buckets() {
  // the buckets of the last build become unused again
  for (int k = 0; k < used_count_; ++k) bucket_begin_[used_[k]] = bucket_end_[used_[k]] = 0;
  used_count_ = 0;
  crowded_count_ = 0;
  // each used bucket starts after every mass of the buckets placed before it;
  // counts become write cursors
  int running = 0;
  for (int k = 0; k < first_used_count_; ++k) {
    const int b = first_used_[k];
    const int start = running;
    running += cursor_[b];
    cursor_[b] = start;
    bucket_begin_[b] = start;
    bucket_end_[b] = running;
    used_[used_count_++] = b;
    const long long size = running - start;
    crowded_[crowded_count_] = {start, running};
    crowded_work_[crowded_count_ + 1] = crowded_work_[crowded_count_] + size * size;
    crowded_count_ += size >= 2;  // branch-free append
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

void SpatialHash::scatter(const Coords& position) {
  int* cursor = cursor_.data();
  const std::uint32_t* bucket = bucket_of_.data();
  const CellKey* key = key_.data();
  const double *x = position[0].data(), *y = position[1].data(), *z = position[2].data();
  int* entries = entries_.data();
  double *sx = sorted_position_[0].data(), *sy = sorted_position_[1].data(), *sz = sorted_position_[2].data();
  CellKey* sorted_key = sorted_key_.data();
  for (int i = 0; i < static_cast<int>(key_.size()); ++i) {
    const int e = cursor[bucket[i]]++;  // masses in increasing order within each bucket
    entries[e] = i;
    // positions and keys go along, so a bucket's are contiguous for the kernel
    sx[e] = x[i], sy[e] = y[i], sz[e] = z[i];
    sorted_key[e] = key[i];
  }
}

void SpatialHash::sort(const Coords& position) {
  const int boxes_changed = boxes_changed_.exchange(0, std::memory_order_relaxed);
  if (boxes_changed == 0 && sorted_) {  // the same masses in the same buckets: only the positions move
    const int* entries = entries_.data();
    for (int axis = 0; axis < 3; ++axis) {
      const double* __restrict p = position[axis].data();
      double* __restrict out = sorted_position_[axis].data();
      for (int e = 0; e < static_cast<int>(entries_.size()); ++e) out[e] = p[entries[e]];
    }
    return;
  }
  count_buckets();
  place_buckets();
  scatter(position);
  sorted_ = true;
}

void SpatialHash::build(const Coords& position, const Vec3& box_size) {
  compute_keys(position, box_size, 0, static_cast<int>(key_.size()));
  sort(position);
}

}  // namespace clothsim
