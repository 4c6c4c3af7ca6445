#pragma once
// Spatial hash of Part 4: space cut into boxes of size w x h x t; masses in
// the same box are collision candidates. Built by counting sort into flat
// arrays (cell_start / entries) that are allocated once and reused.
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
  // Sizes the arrays for `particle_count` masses; building then allocates nothing.
  void reserve(int particle_count);
  // Building is two phases so threads can share the first:
  // the keys of masses [begin, end) (any thread, disjoint ranges), then
  // the counting sort that groups masses by bucket (one thread).
  void compute_keys(const Coords& position, const Vec3& box_size, int begin, int end);
  void sort_by_bucket(const Coords& position);
  void build(const Coords& position, const Vec3& box_size);

  int bucket_count() const { return static_cast<int>(mask_) + 1; }
  // Bucket b's masses are entries()[bucket_start(b) .. bucket_start(b + 1)), in
  // increasing order. A bucket may hold masses of two boxes: compare sorted_key().
  int bucket_start(int b) const { return cell_start_[b]; }
  const std::vector<int>& entries() const { return entries_; }
  // The positions at build time in entries() order, so a bucket's masses are
  // contiguous in memory: sorted_position()[axis][e] is entries()[e]'s.
  const Coords& sorted_position() const { return sorted_position_; }
  const std::vector<CellKey>& sorted_key() const { return sorted_key_; }

  // Calls fn(j) for every mass j != i in the same box as i, in increasing order.
  template <class Fn>
  void for_each_neighbour(int i, Fn&& fn) const {
    const CellKey k = key_[i];
    const std::uint32_t b = bucket(k);
    for (int e = cell_start_[b]; e < cell_start_[b + 1]; ++e) {
      const int j = entries_[e];
      if (j != i && key_[j] == k) fn(j);
    }
  }

  // Calls fn(e) for every entry e whose mass (entries()[e], position at build
  // sorted_position()[axis][e]) lies in the box with key k, in increasing order.
  template <class Fn>
  void for_each_entry_in_box(CellKey k, Fn&& fn) const {
    const std::uint32_t b = bucket(k);
    for (int e = cell_start_[b]; e < cell_start_[b + 1]; ++e)
      if (sorted_key_[e] == k) fn(e);
  }

 private:
  std::uint32_t bucket(CellKey key) const;

  std::uint32_t mask_ = 0;          // bucket count - 1 (a power of two)
  std::vector<CellKey> key_;        // per mass
  std::vector<std::uint32_t> bucket_of_;  // per mass
  std::vector<int> cell_start_;     // per bucket, prefix sums; size buckets + 1
  std::vector<int> entries_;        // masses grouped by bucket
  Coords sorted_position_;          // positions in entries_ order
  std::vector<CellKey> sorted_key_; // keys in entries_ order
};

}  // namespace clothsim
