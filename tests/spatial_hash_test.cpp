#include "clothsim/spatial_hash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace clothsim {
namespace {

const Vec3 box(0.06, 0.06, 0.06);

TEST(CellKey, SameBoxEqualNeighbouringBoxesDiffer) {
  EXPECT_EQ(cell_key({0.01, 0.02, 0.03}, box), cell_key({0.05, 0.059, 0.001}, box));
  EXPECT_NE(cell_key({0.05, 0.0, 0.0}, box), cell_key({0.07, 0.0, 0.0}, box));
  EXPECT_NE(cell_key({0.0, 0.05, 0.0}, box), cell_key({0.0, 0.07, 0.0}, box));
  EXPECT_NE(cell_key({0.0, 0.0, 0.05}, box), cell_key({0.0, 0.0, 0.07}, box));
}

TEST(CellKey, NegativeCoordinatesHaveTheirOwnBoxes) {
  // truncation toward zero would put -0.01 and 0.01 in one box
  EXPECT_NE(cell_key({-0.01, 0, 0}, box), cell_key({0.01, 0, 0}, box));
  EXPECT_EQ(cell_key({-0.01, 0, 0}, box), cell_key({-0.05, 0, 0}, box));
  EXPECT_NE(cell_key({0, -0.01, 0}, box), cell_key({0, 0.01, 0}, box));
  EXPECT_NE(cell_key({0, 0, -0.01}, box), cell_key({0, 0, 0.01}, box));
}

TEST(CellKey, AxesDoNotAlias) {
  // a float key x + y*K + z*K^2 can map (1,0,0) and (0,1/K,0) together; packed bits cannot
  std::set<CellKey> keys;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) keys.insert(cell_key(Vec3(x + 0.5, y + 0.5, z + 0.5) * 0.06, box));
  EXPECT_EQ(keys.size(), 343u);
}

TEST(CellKey, FarAndNonFiniteCoordinatesDoNotOverflow) {
  EXPECT_EQ(cell_key({1e300, 0, 0}, box), cell_key({1e299, 0, 0}, box));
  EXPECT_NE(cell_key({1e300, 0, 0}, box), cell_key({-1e300, 0, 0}, box));
  (void)cell_key({std::nan(""), 0, 0}, box);
}

TEST(SpatialHash, NeighboursAreExactlyTheMassesInTheSameBox) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const int n = 600;
  Coords pos;
  for (auto& axis : pos) {
    axis.resize(n);
    for (double& v : axis) v = u(rng);
  }
  SpatialHash hash;
  hash.reserve(n);
  hash.build(pos, box);
  for (int i = 0; i < n; ++i) {
    std::set<int> got, want;
    hash.for_each_neighbour(i, [&](int j) { EXPECT_TRUE(got.insert(j).second); });
    const CellKey ki = cell_key(pos[0][i], pos[1][i], pos[2][i], box);
    for (int j = 0; j < n; ++j)
      if (j != i && cell_key(pos[0][j], pos[1][j], pos[2][j], box) == ki) want.insert(j);
    EXPECT_EQ(got, want) << "mass " << i;
  }
}

// Random masses in a small region, so buckets hold several boxes and masses.
Coords random_positions(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Coords pos;
  for (auto& axis : pos) {
    axis.resize(n);
    for (double& v : axis) v = u(rng);
  }
  return pos;
}

// The sort walks four interleaved quarters of the masses: every mass is
// listed once, in the bucket of its box, in increasing order within a bucket,
// with its position and key alongside; for mass counts that do not split
// evenly, and for fewer masses than quarters.
TEST(SpatialHash, EveryMassIsListedOnceInIncreasingOrderWithinItsBucket) {
  for (const int count : {1, 2, 3, 5, 601}) {
    const Coords pos = random_positions(count, 11);
    SpatialHash hash;
    hash.reserve(count);
    hash.build(pos, box);
    std::vector<int> listed_bucket(count, -1);
    for (int b = 0; b < hash.bucket_count(); ++b) {
      for (int e = hash.bucket_begin(b); e < hash.bucket_end(b); ++e) {
        const int i = hash.entries()[e];
        ASSERT_EQ(listed_bucket[i], -1) << "mass " << i << " listed twice";
        listed_bucket[i] = b;
        if (e > hash.bucket_begin(b)) {
          EXPECT_LT(hash.entries()[e - 1], i) << "bucket " << b;
        }
        EXPECT_EQ(hash.sorted_position()[0][e], pos[0][i]);
        EXPECT_EQ(hash.sorted_position()[1][e], pos[1][i]);
        EXPECT_EQ(hash.sorted_position()[2][e], pos[2][i]);
        EXPECT_EQ(hash.sorted_key()[e], cell_key(pos[0][i], pos[1][i], pos[2][i], box));
      }
    }
    for (int i = 0; i < count; ++i) {
      ASSERT_NE(listed_bucket[i], -1) << "mass " << i << " of " << count << " not listed";
      for (int j = 0; j < i; ++j)  // one box, one bucket
        if (cell_key(pos[0][i], pos[1][i], pos[2][i], box) == cell_key(pos[0][j], pos[1][j], pos[2][j], box)) {
          EXPECT_EQ(listed_bucket[i], listed_bucket[j]);
        }
    }
  }
}

// A rebuild where no mass changed box keeps the buckets and refreshes the
// positions; one mass moved to another box makes it sort again.
TEST(SpatialHash, RebuildWithTheSameBoxesRefreshesPositionsOnly) {
  const int n = 601;
  Coords pos = random_positions(n, 13);
  SpatialHash hash;
  hash.reserve(n);
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n), n);  // all new (no build yet)
  hash.sort(pos);
  const std::vector<int> entries = hash.entries();
  // nudge every mass toward the centre of its box: same boxes, new positions
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i < n; ++i) {
      const double size = box[axis], cell = std::floor(pos[axis][i] / size);
      pos[axis][i] = 0.5 * pos[axis][i] + 0.5 * (cell + 0.5) * size;
    }
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n / 2) + hash.compute_keys(pos, box, n / 2, n), 0);
  hash.sort(pos);
  EXPECT_EQ(hash.entries(), entries);
  for (int e = 0; e < n; ++e)
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(hash.sorted_position()[axis][e], pos[axis][hash.entries()[e]]);
  // mass 0 into a box of its own, far away: sorted again, in a bucket by itself
  pos[0][0] = 5.0;
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n), 1);
  hash.sort(pos);
  int listed = 0;
  hash.for_each_entry_in_box(cell_key(pos[0][0], pos[1][0], pos[2][0], box), [&](int e) {
    EXPECT_EQ(hash.entries()[e], 0);
    EXPECT_EQ(hash.sorted_position()[0][e], 5.0);
    ++listed;
  });
  EXPECT_EQ(listed, 1);
}

TEST(SpatialHash, ChangesCountedByEveryKeyPassSinceTheLastSortMakeItSort) {
  // keys computed twice before one sort: the second pass finds nothing new,
  // but the first moved a mass, so the sort must not keep the old buckets
  const int n = 601;
  Coords pos = random_positions(n, 17);
  SpatialHash hash;
  hash.reserve(n);
  hash.build(pos, box);
  pos[0][0] = 5.0;
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n), 1);
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n), 0);
  hash.sort(pos);
  int listed = 0;
  hash.for_each_entry_in_box(cell_key(pos[0][0], pos[1][0], pos[2][0], box), [&](int e) {
    EXPECT_EQ(hash.entries()[e], 0);
    ++listed;
  });
  EXPECT_EQ(listed, 1);
  // and the count starts again: a sort with no change since keeps the buckets
  const std::vector<int> entries = hash.entries();
  EXPECT_EQ(hash.compute_keys(pos, box, 0, n), 0);
  hash.sort(pos);
  EXPECT_EQ(hash.entries(), entries);
}

TEST(SpatialHash, RebuildingEmptiesTheBucketsOfTheLastBuild) {
  const int n = 601;
  const Coords pos = random_positions(n, 11);
  SpatialHash whole;
  whole.reserve(n);
  whole.build(pos, box);
  Coords moved = pos;
  for (double& v : moved[0]) v += 10.0;
  whole.build(moved, box);
  for (int b = 0; b < whole.bucket_count(); ++b)
    for (int e = whole.bucket_begin(b); e < whole.bucket_end(b); ++e)
      EXPECT_GT(whole.sorted_position()[0][e], 9.0);
  int listed = 0;
  for (int b = 0; b < whole.bucket_count(); ++b) listed += whole.bucket_end(b) - whole.bucket_begin(b);
  EXPECT_EQ(listed, n);
}

TEST(SpatialHash, CrowdedBucketsAreExactlyThoseWithTwoMassesAndTheSharesCoverThem) {
  const int n = 2000;
  const Coords pos = random_positions(n, 5);
  SpatialHash hash;
  hash.reserve(n);
  hash.build(pos, box);
  using Span = std::pair<int, int>;
  std::vector<Span> want;
  long long pairs_work = 0;
  for (int b = 0; b < hash.bucket_count(); ++b) {
    const int size = hash.bucket_end(b) - hash.bucket_begin(b);
    if (size >= 2) want.emplace_back(hash.bucket_begin(b), hash.bucket_end(b)), pairs_work += 1LL * size * size;
  }
  ASSERT_GT(want.size(), 10u);
  std::vector<Span> got;
  for (int c = 0; c < hash.crowded_count(); ++c) got.emplace_back(hash.crowded_ranges()[c].begin, hash.crowded_ranges()[c].end);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  // three shares: contiguous, covering every crowded bucket, each with about a third of the work
  int next = 0;
  for (int p = 0; p < 3; ++p) {
    const SpatialHash::Range r = hash.crowded_share(p, 3);
    EXPECT_EQ(r.begin, next);
    next = r.end;
    long long work = 0;
    for (int c = r.begin; c < r.end; ++c) {
      const long long size = hash.crowded_ranges()[c].end - hash.crowded_ranges()[c].begin;
      work += size * size;
    }
    EXPECT_NEAR(static_cast<double>(work), pairs_work / 3.0, pairs_work * 0.1) << "part " << p;
  }
  EXPECT_EQ(next, hash.crowded_count());
}

}  // namespace
}  // namespace clothsim
