#pragma once
// Spatial hash of Part 4: space cut into boxes of size w x h x t; masses in
// the same box are collision candidates. Built by counting sort into flat
// arrays (bucket ranges / entries) that are allocated once and reused.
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
  static constexpr int parts_limit = 8;
  struct Range {
    int begin, end;
  };
  // Sizes the arrays for `particle_count` masses, built by up to `max_parts`
  // threads at once (at most parts_limit; each part's tables take 16 to 24
  // bytes per mass); building then allocates nothing.
  void reserve(int particle_count, int max_parts = 1);
  int max_parts() const { return static_cast<int>(parts_.size()); }

  // Builds on one thread: the four phases below for one part.
  void build(const Coords& position, const Vec3& box_size);

  // A counting sort in four phases, which `parts` threads (at most
  // max_parts()) may run at once, thread `part` on its share of the masses,
  // part_masses(part, parts); every thread ends a phase before any starts the
  // next (a barrier between them):
  //   count    the box and bucket of the part's masses, counted per bucket;
  //            returns how many of them changed box (since the last count)
  //   measure  the part takes the buckets whose first mass is its own
  //            (its buckets) and sums their sizes
  //   place    its buckets' ranges in entries(), after those of the parts
  //            before it, and where each part's masses go in them
  //   scatter  the part's masses, with their positions and keys, into their buckets
  // When no mass changed box since the last build, and it had as many parts
  // (a resting cloth), the buckets stay and measure() only refreshes the
  // part's share of sorted_position(). A bucket lists the masses of part 0
  // first, then those of part 1, and so on: in increasing order, as one
  // thread lists them. Only used buckets are visited after counting, so a
  // part's buckets lie in entries() in the order of their first mass, not by
  // index: each bucket is independent, so nothing depends on it.
  static Range part_masses(int particle_count, int part, int parts);
  int count(const Coords& position, const Vec3& box_size, int part, int parts);
  void measure(const Coords& position, int part, int parts);
  void place(int part, int parts);
  void scatter(const Coords& position, int part, int parts);

  int bucket_count() const { return static_cast<int>(mask_) + 1; }
  // Bucket b's masses are entries()[bucket_begin(b) .. bucket_end(b)), in
  // increasing order (empty when b is unused). A bucket may hold masses of two
  // boxes: compare sorted_key().
  int bucket_begin(int b) const { return bucket_begin_[b]; }
  int bucket_end(int b) const { return bucket_end_[b]; }
  // The buckets holding two masses or more (the only ones with pairs to test),
  // as ranges of entries(): part p's are crowded_ranges()[crowded_of(p)],
  // in their order in entries(). Ranges, not bucket numbers: at 400 x 400 the
  // per-bucket tables are megabytes, and looking a bucket up in them missed
  // the cache for every crowded bucket.
  const std::vector<Range>& crowded_ranges() const { return crowded_; }
  Range crowded_of(int part) const;  // empty for a part the last build did not have
  // Share `share` of `shares` of all parts' crowded buckets, cut so that each
  // share has about as many pairs to test (where the cloth folds, one part's
  // buckets hold most of them): a run of crowded_ranges() in each of up to
  // every part, run[0 .. count).
  struct Runs {
    Range run[parts_limit];
    int count = 0;
  };
  Runs crowded_share(int share, int shares) const;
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

  // One part's tables and lists.
  struct Part {
    std::vector<int> count;    // per bucket: this part's masses in it (0 where it has none)
    std::vector<int> cursor;   // per bucket: scatter()'s next slot (place() sets it where count > 0)
    std::vector<int> touched;  // the buckets its masses are in, in order of first use, touched_count of them
    std::vector<int> owned;    // its buckets (first mass its own), owned_count of them
    int touched_count = 0, owned_count = 0;
    int counted_parts = 0;      // the parts of its last count (0: its counts are empty)
    int changed = 0;            // its masses that changed box since the last build
    int size = 0;               // masses in its buckets
    int crowded_count = 0;      // its crowded buckets, listed in crowded_ from part_masses().begin
    bool refresh_only = false;  // this build keeps the buckets (decided in measure())
  };

  int particle_count_ = 0;
  std::uint32_t mask_ = 0;          // bucket count - 1 (a power of two)
  std::vector<CellKey> key_;        // per mass
  std::vector<std::uint32_t> bucket_of_;  // per mass
  std::vector<int> bucket_begin_, bucket_end_;  // per bucket; 0, 0 when unused
  std::vector<int> entries_;        // masses grouped by bucket
  Coords sorted_position_;          // positions in entries_ order
  std::vector<CellKey> sorted_key_; // keys in entries_ order
  std::vector<Range> crowded_;      // entries of the buckets with >= 2 masses, per part
  // per part, from part_masses().begin + part: [k] = sum of size^2 of its first k crowded buckets
  std::vector<long long> crowded_work_;
  std::vector<Part> parts_;
  void clear_counts(Part& part);
  int built_parts_ = 0;  // the parts of the last build (0: none since reserve)
};

}  // namespace clothsim
