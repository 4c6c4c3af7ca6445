#include "clothsim/spatial_hash.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "hash_keys.h"

namespace clothsim {
using namespace hash_keys;

CellKey cell_key(double x, double y, double z, const Vec3& box_size) {
  return axis_bits(x, box_size.x()) | (axis_bits(y, box_size.y()) << bits_per_axis) |
         (axis_bits(z, box_size.z()) << (2 * bits_per_axis));
}

std::uint32_t SpatialHash::bucket(CellKey key) const { return bucket_of(key, mask_); }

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
