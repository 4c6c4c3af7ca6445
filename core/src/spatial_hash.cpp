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

void SpatialHash::reserve(int particle_count, int max_parts) {
  // At least as many buckets as masses: a box holds about nine masses of a
  // flat cloth, so buckets outnumber boxes and few buckets hold two boxes.
  const std::uint32_t buckets = std::bit_ceil(static_cast<std::uint32_t>(std::max(particle_count, 2)));
  particle_count_ = particle_count;
  mask_ = buckets - 1;
  key_.assign(particle_count, 0);
  bucket_of_.assign(particle_count, 0);
  entries_.assign(particle_count, 0);
  bucket_begin_.assign(buckets, 0);
  bucket_end_.assign(buckets, 0);
  for (auto& axis : sorted_position_) axis.assign(particle_count + sorted_padding, 0.0);
  sorted_key_.assign(particle_count + sorted_padding, 0);
  crowded_.assign(particle_count, Range{0, 0});
  const int parts = std::clamp(max_parts, 1, parts_limit);
  crowded_work_.assign(particle_count + parts, 0);
  parts_.assign(parts, Part{});
  for (Part& part : parts_) {
    part.count.assign(buckets, 0);
    part.cursor.assign(buckets, 0);
    part.touched.assign(particle_count, 0);
    part.owned.assign(particle_count, 0);
  }
  built_parts_ = 0;
}

SpatialHash::Range SpatialHash::part_masses(int particle_count, int part, int parts) {
  auto cut = [&](int k) { return static_cast<int>(static_cast<long long>(particle_count) * k / parts); };
  return {cut(part), cut(part + 1)};
}

void SpatialHash::clear_counts(Part& part) {
  // its touched buckets are its only non-zero counts
  for (int k = 0; k < part.touched_count; ++k) part.count[part.touched[k]] = 0;
  part.touched_count = 0;
  part.counted_parts = 0;
}

int SpatialHash::count(const Coords& position, const Vec3& box_size, int part, int parts) {
  // the counts of a last build with more parts, emptied by the part that takes them over
  for (int u = part + parts; u < built_parts_; u += parts) clear_counts(parts_[u]);
  const Range mine = part_masses(particle_count_, part, parts);
  Part& me = parts_[part];
  const int changed =
      keys_and_buckets(position[0].data(), position[1].data(), position[2].data(), box_size.x(), box_size.y(),
                       box_size.z(), mask_, key_.data(), bucket_of_.data(), mine.begin, mine.end);
  me.changed += changed;
  if (changed == 0 && me.counted_parts == parts)
    return 0;  // the same masses in the same boxes: the same counts
  clear_counts(me);
  int* count = me.count.data();
  int* touched = me.touched.data();
  int used = 0;
  for (int i = mine.begin; i < mine.end; ++i) {
    const std::uint32_t b = bucket_of_[i];
    touched[used] = static_cast<int>(b);
    used += count[b]++ == 0;  // branch-free append of a bucket new to this part
  }
  me.touched_count = used;
  me.counted_parts = parts;
  return changed;
}

void SpatialHash::measure(const Coords& position, int part, int parts) {
  Part& me = parts_[part];
  int changed = 0;
  for (int u = 0; u < parts; ++u) changed += parts_[u].changed;
  me.refresh_only = changed == 0 && built_parts_ == parts;
  if (me.refresh_only) {  // the same masses in the same buckets: only the positions move
    const Range share = part_masses(particle_count_, part, parts);
    const int* entries = entries_.data();
    for (int axis = 0; axis < 3; ++axis) {
      const double* __restrict p = position[axis].data();
      double* __restrict out = sorted_position_[axis].data();
      for (int e = share.begin; e < share.end; ++e) out[e] = p[entries[e]];
    }
    return;
  }
  // the buckets of the last build become unused again
  for (int u = part; u < built_parts_; u += parts) {
    Part& old = parts_[u];
    for (int k = 0; k < old.owned_count; ++k) bucket_begin_[old.owned[k]] = bucket_end_[old.owned[k]] = 0;
    old.owned_count = 0;
    old.crowded_count = 0;
  }
  // this part's buckets: those no part before it has a mass in
  int owned = 0, size = 0;
  for (int k = 0; k < me.touched_count; ++k) {
    const int b = me.touched[k];
    bool first = true;
    for (int u = 0; u < part; ++u) first &= parts_[u].count[b] == 0;
    if (!first) continue;
    me.owned[owned++] = b;
    for (int u = part; u < parts; ++u) size += parts_[u].count[b];
  }
  me.owned_count = owned;
  me.size = size;
}

void SpatialHash::place(int part, int parts) {
  Part& me = parts_[part];
  me.changed = 0;  // every part has read it (in measure)
  if (me.refresh_only) return;
  int running = 0;  // after the buckets of the parts before
  for (int u = 0; u < part; ++u) running += parts_[u].size;
  const int first_crowded = part_masses(particle_count_, part, parts).begin;
  Range* crowded = crowded_.data() + first_crowded;
  long long* work = crowded_work_.data() + first_crowded + part;
  work[0] = 0;
  int crowded_count = 0;
  for (int k = 0; k < me.owned_count; ++k) {
    const int b = me.owned[k];
    const int start = running;
    // each part's masses after those of the parts before
    for (int u = part; u < parts; ++u) {
      parts_[u].cursor[b] = running;
      running += parts_[u].count[b];
    }
    bucket_begin_[b] = start;
    bucket_end_[b] = running;
    const long long size = running - start;
    crowded[crowded_count] = {start, running};
    work[crowded_count + 1] = work[crowded_count] + size * size;
    crowded_count += size >= 2;  // branch-free append
  }
  me.crowded_count = crowded_count;
}

void SpatialHash::scatter(const Coords& position, int part, int parts) {
  Part& me = parts_[part];
  if (me.refresh_only) return;
  const Range mine = part_masses(particle_count_, part, parts);
  int* cursor = me.cursor.data();
  const std::uint32_t* bucket = bucket_of_.data();
  const CellKey* key = key_.data();
  const double *x = position[0].data(), *y = position[1].data(), *z = position[2].data();
  int* entries = entries_.data();
  double *sx = sorted_position_[0].data(), *sy = sorted_position_[1].data(), *sz = sorted_position_[2].data();
  CellKey* sorted_key = sorted_key_.data();
  for (int i = mine.begin; i < mine.end; ++i) {
    const int e = cursor[bucket[i]]++;  // masses in increasing order within each bucket
    entries[e] = i;
    // positions and keys go along, so a bucket's are contiguous for the kernel
    sx[e] = x[i], sy[e] = y[i], sz[e] = z[i];
    sorted_key[e] = key[i];
  }
  if (part == 0) built_parts_ = parts;  // read only in the next build, after the barriers
}

SpatialHash::Range SpatialHash::crowded_of(int part) const {
  if (part >= built_parts_) return {0, 0};  // (no build yet, or not a part of the last one)
  const int first = part_masses(particle_count_, part, built_parts_).begin;
  return {first, first + parts_[part].crowded_count};
}

SpatialHash::Runs SpatialHash::crowded_share(int share, int shares) const {
  // the pairs of a bucket of c masses grow as c^2: cut where the sums of c^2
  // over the parts' lists, one after another, are equal
  long long total = 0;
  for (int p = 0; p < built_parts_; ++p) {
    const Range crowded = crowded_of(p);
    total += crowded_work_[crowded.begin + p + (crowded.end - crowded.begin)];
  }
  const long long from = total * share / shares, to = total * (share + 1) / shares;
  Runs runs;
  long long before = 0;  // the work of the parts before p
  for (int p = 0; p < built_parts_; ++p) {
    const Range crowded = crowded_of(p);
    const long long* work = crowded_work_.data() + crowded.begin + p;
    const int count = crowded.end - crowded.begin;
    // the first bucket whose work starts at or after `at`, as in the whole list
    auto cut = [&](long long at) {
      return crowded.begin + static_cast<int>(std::lower_bound(work, work + count, at - before) - work);
    };
    const int begin = share == 0 ? crowded.begin : cut(from);
    const int end = share == shares - 1 ? crowded.end : cut(to);
    if (begin < end) runs.run[runs.count++] = {begin, end};
    before += work[count];
  }
  return runs;
}

void SpatialHash::build(const Coords& position, const Vec3& box_size) {
  count(position, box_size, 0, 1);
  measure(position, 0, 1);
  place(0, 1);
  scatter(position, 0, 1);
}

}  // namespace clothsim
