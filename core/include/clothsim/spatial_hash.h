#pragma once
// Spatial hash of Part 4: space cut into boxes of size w x h x t; masses in
// the same box are collision candidates. Built by counting sort into flat
// arrays (bucket ranges / entries) that are allocated once and reused.
#include <atomic>
#include <cstdint>
#include <vector>

#include "clothsim/cloth_state.h"
#include "clothsim/vec3.h"

namespace clothsim {

// Integer box coordinates packed into 64 bits: 21 bits per axis, so every box
// within about a million boxes of the origin has its own key. Integers, not a
// float: a float key of x + y*K + z*K^2 rounds distinct boxes onto one value.
using CellKey = std::uint64_t;
CellKey cell_key(double x, double y, double z, const Vec3& box_size);
inline CellKey cell_key(const Vec3& p, const Vec3& box_size) { return cell_key(p.x(), p.y(), p.z(), box_size); }

class SpatialHash {
 public:
  static constexpr int sorted_padding = 8;
  // Sizes the arrays for `particle_count` masses; building then allocates nothing.
  void reserve(int particle_count);
  // Building is a counting sort in two phases:
  //   compute_keys  the box and bucket of masses [begin, end) (threads may
  //                 share it, by range); returns how many of them changed box
  //                 and adds that to the hash's own count
  //   sort          counts, places and scatters every mass into its bucket (one
  //                 thread, after every range's compute_keys): when no mass
  //                 changed box since the last sort (a resting cloth) the
  //                 buckets stay and only the sorted positions are refreshed
  // build() runs both on one thread. Only used buckets are visited after
  // counting (a few hundred of 4096 at 50 x 50), so the buckets lie in
  // entries() in the order they were first used, not by index: each bucket
  // is independent, so nothing depends on it.
  int compute_keys(const Coords& position, const Vec3& box_size, int begin, int end);
  void sort(const Coords& position);
  void build(const Coords& position, const Vec3& box_size);

  int bucket_count() const { return static_cast<int>(mask_) + 1; }
  // Bucket b's masses are entries()[bucket_begin(b) .. bucket_end(b)), in
  // increasing order (empty when b is unused). A bucket may hold masses of two
  // boxes: compare sorted_key().
  int bucket_begin(int b) const { return bucket_begin_[b]; }
  int bucket_end(int b) const { return bucket_end_[b]; }
  struct Range {
    int begin, end;
  };
  // The buckets holding two masses or more (the only ones with pairs to test),
  // as their ranges of entries(), crowded_ranges()[0 .. crowded_count()), in
  // their order in entries(). Ranges, not bucket numbers: at 400 x 400 the
  // per-bucket tables are megabytes, and looking a bucket up in them missed
  // the cache for every crowded bucket.
  const std::vector<Range>& crowded_ranges() const { return crowded_; }
  int crowded_count() const { return crowded_count_; }
  // Part `part` of `parts` of the crowded buckets, [begin, end) into
  // crowded_ranges(), cut so that each part has about as many pairs to test.
  Range crowded_share(int part, int parts) const;
  const std::vector<int>& entries() const { return entries_; }
  // The positions at build time in entries() order, so a bucket's masses are
  // contiguous in memory: sorted_position()[axis][e] is entries()[e]'s.
  // Both are padded with sorted_padding zeros past the last mass, so a kernel
  // may read a whole vector of lanes from any mass on (and mask the extra ones).
  const Coords& sorted_position() const { return sorted_position_; }
  const std::vector<CellKey>& sorted_key() const { return sorted_key_; }

  // Calls fn(j) for every mass j != i in the same box as i, in increasing order.
  template <class Fn>
  void for_each_neighbour(int i, Fn&& fn) const {
    const CellKey k = key_[i];
    const std::uint32_t b = bucket(k);
    for (int e = bucket_begin_[b]; e < bucket_end_[b]; ++e) {
      const int j = entries_[e];
      if (j != i && key_[j] == k) fn(j);
    }
  }

  // Calls fn(e) for every entry e whose mass (entries()[e], position at build
  // sorted_position()[axis][e]) lies in the box with key k, in increasing order.
  template <class Fn>
  void for_each_entry_in_box(CellKey k, Fn&& fn) const {
    const std::uint32_t b = bucket(k);
    for (int e = bucket_begin_[b]; e < bucket_end_[b]; ++e)
      if (sorted_key_[e] == k) fn(e);
  }

 private:
  std::uint32_t bucket(CellKey key) const;

  std::uint32_t mask_ = 0;          // bucket count - 1 (a power of two)
  std::vector<CellKey> key_;        // per mass
  std::vector<std::uint32_t> bucket_of_;  // per mass
  std::vector<int> bucket_begin_, bucket_end_;  // per bucket; 0, 0 when unused
  std::vector<int> used_;           // the buckets used by the last build, first used_count_
  int used_count_ = 0;
  std::vector<int> entries_;        // masses grouped by bucket
  Coords sorted_position_;          // positions in entries_ order
  std::vector<CellKey> sorted_key_; // keys in entries_ order
  std::vector<Range> crowded_;      // entries of the buckets with >= 2 masses, first crowded_count_ used
  std::vector<long long> crowded_work_;  // [k] = sum of size^2 of crowded buckets before k
  int crowded_count_ = 0;
  void count_buckets();
  void place_buckets();
  void scatter(const Coords& position);
  std::vector<int> cursor_;      // per bucket: count, then write cursor (0 where unused)
  std::vector<int> first_used_;  // the buckets used, in the order of their first mass, first_used_count_ of them
  int first_used_count_ = 0;
  std::atomic<int> boxes_changed_{0};  // masses that changed box since the last sort, every range
  bool sorted_ = false;          // a sort has placed every mass (since reserve)
};

}  // namespace clothsim
