#include "point_self_collision.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "lanes.h"

CLOTHSIM_SIMD_BEGIN
namespace {

// The push on i from j, in contact, is (pi - pj) times this: what brings
// them min_dist apart. One formula for a double and for Lanes, so both round alike.
template <class T>
T contact_push_scale(const T& dist2, double min_dist) {
  const T dist = square_root(dist2);
  return (min_dist - dist) / dist;
}

// The same, or 0 when they are not in contact (or coincide: no direction to push).
inline double push_scale(double dist2, double min_dist) {
  if (!((dist2 < min_dist * min_dist) & (dist2 != 0.0))) return 0.0;
  return contact_push_scale(dist2, min_dist);
}

// Buckets hold 2 to a few hundred masses, too few per loop for the
// auto-vectoriser, which leaves such loops scalar: the kernel is written in Lanes.
static_assert(lane_count <= SpatialHash::sorted_padding);

// The hash's arrays in bucket order (positions at build time, keys), so a
// bucket's masses are contiguous.
struct Sorted {
  const double *x, *y, *z;
  const CellKey* key;
};

// The pushes summed per hash entry slot, and their counts (doubles: added in
// vectors like the sums, exactly).
struct Sums {
  double *x, *y, *z, *count;
};

// Up to lane_count consecutive masses of a bucket, loaded once (the hash pads its
// arrays, so a block may run past the last mass: `lanes` has a bit for each
// mass in the bucket).
struct Block {
  int begin;
  Lanes x, y, z;
  LaneBits key;
  unsigned lanes;
};

Block load_block(const Sorted& s, int begin, int last) {
  Block b;
  b.begin = begin;
  load_lanes(b.x, s.x + begin), load_lanes(b.y, s.y + begin), load_lanes(b.z, s.z + begin);
  load_lanes(b.key, s.key + begin);
  b.lanes = lanes_before(last - begin);
  return b;
}

// Mass e with the block's lanes `later` (masses after e): their differences
// pe - p, squared distances, and the lanes in e's box and in contact with it.
struct Pairs {
  Lanes dx, dy, dz, dist2;
  unsigned contact;
};

[[gnu::always_inline]] inline Lanes squared_distance(const Lanes& dx, const Lanes& dy, const Lanes& dz) {
  return dx * dx + dy * dy + dz * dz;
}

[[gnu::always_inline]] inline Pairs pairs_with(const Sorted& s, int e, const Block& b, unsigned later,
                                               double min_dist2) {
  Pairs p;
  p.dx = s.x[e] - b.x, p.dy = s.y[e] - b.y, p.dz = s.z[e] - b.z;
  p.dist2 = squared_distance(p.dx, p.dy, p.dz);
  // (the comparisons straight into bits: as LaneBits GCC rebuilt the mask lane by lane in scalar code)
  p.contact = lanes_equal(b.key, static_cast<std::int64_t>(s.key[e]),
                          lanes_nonzero(p.dist2, lanes_below(p.dist2, min_dist2, later)));
  return p;
}

// Whether mass e is closer than min_dist to any of the block's lanes set in
// `lanes`: pairs_with()'s contact test without its key and coincidence
// tests, so true wherever that finds a contact (the same squared distances,
// to the bit), and nearly only there: the first pass over all pairs, where
// the distance alone is the cheapest test that cannot miss a contact.
[[gnu::always_inline]] inline bool near_any(const Sorted& s, int e, const Block& b, unsigned lanes,
                                            double min_dist2) {
  return lanes_below(squared_distance(s.x[e] - b.x, s.y[e] - b.y, s.z[e] - b.z), min_dist2, lanes) != 0;
}

// The block's lanes after mass e, itself in the block.
inline unsigned lanes_after(int e, const Block& b) { return b.lanes & (0xfeu << (e - b.begin)); }

// The pushes on e from the block's lanes in contact (contact_push_scale() in
// lanes; -0.0 elsewhere), the lanes in contact added to e's own sums left to
// right (a -0.0 would leave a sum as it is), so the sum is the scalar loop's
// to the bit. Each of those lanes takes the opposite push.
struct Pushes {
  Lanes x, y, z;
  unsigned contact;
};

[[gnu::always_inline]] inline Pushes pushes_of(const Pairs& p, double min_dist) {
  const Lanes nothing = Lanes{} - 0.0;
  const Lanes k = contact_push_scale(p.dist2, min_dist);
  const unsigned m = p.contact;
  return {lanes_where(m, p.dx * k, nothing), lanes_where(m, p.dy * k, nothing),
          lanes_where(m, p.dz * k, nothing), m};
}

[[gnu::always_inline]] inline void add_to_sums(int e, const Pushes& push, const Sums& sums) {
  const unsigned m = push.contact;
  sums.x[e] = add_set_lanes_in_order(sums.x[e], push.x, m), sums.y[e] = add_set_lanes_in_order(sums.y[e], push.y, m);
  sums.z[e] = add_set_lanes_in_order(sums.z[e], push.z, m), sums.count[e] += std::popcount(m);
}

[[gnu::always_inline]] inline Pushes push_on(int e, const Pairs& p, double min_dist, const Sums& sums) {
  const Pushes push = pushes_of(p, min_dist);
  add_to_sums(e, push, sums);
  return push;
}

// Whether any pair of the bucket [first, last) is near (near_any()); false
// means no contact. Each mass with the vectors of masses after it, all ORed,
// no branch. Most small buckets touch nobody, and this says so at less than
// push_bucket's cost per test (with 8 lanes a bucket of 9, the usual 3 x 3
// masses of a box, takes 8 tests, not 15).
bool any_near(const Sorted& s, int first, int last, double min_dist2) {
  bool any = false;
  for (int e = first; e < last; ++e)
    for (int start = e + 1; start < last; start += lane_count) {
      const Block b = load_block(s, start, last);
      any |= near_any(s, e, b, b.lanes, min_dist2);
    }
  return any;
}

// The pushes of bucket [first, last) into `sums`; false (sums untouched) when
// no pair is near (so none in contact). Block by block, every earlier mass e
// meets the block as one vector of pairs, then the block's masses meet the
// later ones in it. Tests run up to 64 at a time without a branch, marking in
// a bit mask the vectors with a near pair (a branch per vector mispredicted and cut short the
// square roots and divisions in flight); only those are pushed. So each mass
// takes its pushes from the masses before it (in its own block's turn), then
// from those after it, in order: the plain pair loop's order.
bool push_bucket(const Sorted& s, int first, int last, double min_dist, const Sums& sums) {
  const double min_dist2 = min_dist * min_dist;
  bool touched = false;  // the bucket's sums are zeroed
  auto touch = [&] {
    if (touched) return;
    for (int q = first; q < last; ++q) sums.x[q] = sums.y[q] = sums.z[q] = sums.count[q] = 0;
    touched = true;
  };
  constexpr int window = 64;
  for (int begin = first; begin < last; begin += lane_count) {
    const Block b = load_block(s, begin, last);
    // the masses before the block: the block's sums in registers (its slots
    // are still zero: no push has reached them)
    Lanes gx = {}, gy = {}, gz = {}, gc = {};
    bool block_pushed = false;
    for (int from = first; from < begin; from += window) {
      std::uint64_t marked = 0;
      for (int e = from; e < std::min(from + window, begin); ++e)
        marked |= std::uint64_t{near_any(s, e, b, b.lanes, min_dist2)} << (e - from);
      if (marked == 0) continue;
      touch();
      block_pushed = true;
      auto take = [&](const Pushes& p) {
        const unsigned m = p.contact;
        gx = lanes_where(m, gx - p.x, gx), gy = lanes_where(m, gy - p.y, gy),
        gz = lanes_where(m, gz - p.z, gz);
        gc = lanes_where(m, gc + 1.0, gc);
      };
      // two masses at a time: the second's square roots and divisions start
      // before the first's sums wait on its own
      while (marked) {
        const int e1 = from + std::countr_zero(marked);
        marked &= marked - 1;
        const Pushes p1 = pushes_of(pairs_with(s, e1, b, b.lanes, min_dist2), min_dist);
        if (marked) {
          const int e2 = from + std::countr_zero(marked);
          marked &= marked - 1;
          const Pushes p2 = pushes_of(pairs_with(s, e2, b, b.lanes, min_dist2), min_dist);
          add_to_sums(e1, p1, sums), take(p1);
          add_to_sums(e2, p2, sums), take(p2);
        } else {
          add_to_sums(e1, p1, sums), take(p1);
        }
      }
    }
    if (block_pushed) {
      const unsigned lanes = b.lanes;
      masked_store(sums.x + begin, lanes, gx), masked_store(sums.y + begin, lanes, gy);
      masked_store(sums.z + begin, lanes, gz), masked_store(sums.count + begin, lanes, gc);
    }
    // the block's masses with the later ones in it (at most lane_count - 1 vectors): through memory
    unsigned marked = 0;
    for (int e = begin; e < std::min(begin + lane_count, last) - 1; ++e)
      marked |= unsigned{near_any(s, e, b, lanes_after(e, b), min_dist2)} << (e - begin);
    if (marked != 0) touch();
    for (; marked; marked &= marked - 1) {
      const int e = begin + std::countr_zero(marked);
      const Pushes p = push_on(e, pairs_with(s, e, b, lanes_after(e, b), min_dist2), min_dist, sums);
      const unsigned m = p.contact;
      masked_store(sums.x + begin, m, masked_load(sums.x + begin, m) - p.x);
      masked_store(sums.y + begin, m, masked_load(sums.y + begin, m) - p.y);
      masked_store(sums.z + begin, m, masked_load(sums.z + begin, m) - p.z);
      masked_store(sums.count + begin, m, masked_load(sums.count + begin, m) + 1.0);
    }
  }
  return touched;
}

// The masses of bucket [first, last) that were pushed, each moved by the
// average of its pushes / steps: the divisions a vector at a time (rounded as
// one by one). s.x[e] is the mass's position now (sorted this step, one
// bucket per mass, nothing moved it since), so the new position is written
// without reading `position` back, a cache miss per coordinate on a large cloth.
void move_pushed(const Sorted& s, const Sums& sums, const int* entries, const std::uint8_t* pinned, double steps,
                 int first, int last, const std::array<double*, 3>& position) {
  for (int begin = first; begin < last; begin += lane_count) {
    const unsigned in_bucket = lanes_before(last - begin);
    const Lanes count = masked_load(sums.count + begin, in_bucket);
    unsigned pushed = lanes_nonzero(count, in_bucket);
    if (pushed == 0) continue;
    Lanes x, y, z;
    load_lanes(x, s.x + begin), load_lanes(y, s.y + begin), load_lanes(z, s.z + begin);
    const Lanes nx = x + masked_load(sums.x + begin, in_bucket) / count / steps;
    const Lanes ny = y + masked_load(sums.y + begin, in_bucket) / count / steps;
    const Lanes nz = z + masked_load(sums.z + begin, in_bucket) / count / steps;
    for (; pushed; pushed &= pushed - 1) {
      const int l = std::countr_zero(pushed);
      const int i = entries[begin + l];
      if (pinned[i]) continue;
      position[0][i] = nx[l], position[1][i] = ny[l], position[2][i] = nz[l];
    }
  }
}

}  // namespace

void self_collide_buckets(const ClothModel& model, const SimParams& params, ClothState& state,
                          StepWorkspace& ws, SpatialHash::Range buckets) {
  const SpatialHash& hash = ws.hash;
  const Sorted s{hash.sorted_position()[0].data(), hash.sorted_position()[1].data(),
                 hash.sorted_position()[2].data(), hash.sorted_key().data()};
  const Sums sums{ws.push_sum[0].data(), ws.push_sum[1].data(), ws.push_sum[2].data(), ws.push_count.data()};
  const int* entries = hash.entries().data();
  const double min_dist = 2.0 * model.thickness;
  const double steps = params.simulation_steps;
  // masses: plane 50x50 lying flat has buckets of 18 (two boxes of 3 x 3 hashed together), none in contact
  constexpr int small_bucket = 32;
  // a bucket is mostly the same masses from step to step, and so is whether
  // it has a contact: a small one that had one skips any_near(), which would only say so again
  std::uint8_t* touched_last_step = ws.carried.bucket_touched_last_step.data();
  const std::array<double*, 3> position = {state.position[0].data(), state.position[1].data(),
                                           state.position[2].data()};
  for (int c = buckets.begin; c < buckets.end; ++c) {
    const auto [first, last] = hash.crowded_ranges()[c];
    std::uint8_t& touched = touched_last_step[entries[first]];
    if (last - first <= small_bucket && !touched && !any_near(s, first, last, min_dist * min_dist)) continue;
    touched = push_bucket(s, first, last, min_dist, sums);
    if (!touched) continue;
    move_pushed(s, sums, entries, model.pinned.data(), steps, first, last, position);
  }
}

Vec3 self_collision_push(const Vec3& pi, const Vec3& pj, double thickness) {
  const Vec3 d = pi - pj;
  return d * push_scale(d.squaredNorm(), 2.0 * thickness);
}

CLOTHSIM_SIMD_END
