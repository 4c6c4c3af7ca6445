#include "clothsim/spatial_hash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "clothsim/simd.h"
#include "hash_keys.h"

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

// The key kernel has its own vector code per SIMD target (AVX2 converts
// through 32 bits); each must give cell_key()'s keys, bucket()'s buckets and
// the exact count of changed keys, over an odd range with a vector's tail,
// for negative, boundary, far, infinite and NaN coordinates.
TEST(KeysAndBuckets, EveryTargetGivesTheFormulasKeysAndCountsTheChanged) {
  const double inf = INFINITY, nan = std::nan("");
  const std::vector<double> coords = {0.01, -0.01, -0.0,   0.06, -0.06, 1e300,    -1e300,   inf,
                                      -inf, nan,   0.0599, 7e4,  -7e4,  62914.44, -62914.5, 0.5};
  const int n = static_cast<int>(coords.size());
  // three different coordinates per mass, so the axes' bits are checked apart
  std::vector<double> x(n), y(n), z(n);
  for (int i = 0; i < n; ++i) x[i] = coords[i], y[i] = coords[(i + 5) % n], z[i] = coords[(i + 11) % n];
  const std::uint32_t mask = 0xff;
  std::vector<CellKey> expected(n);
  for (int i = 0; i < n; ++i) expected[i] = cell_key(x[i], y[i], z[i], box);
  const int begin = 1, end = n - 2;  // 13 masses: past whole vectors of 4 and 8, from an odd start
  for (const std::string& target : supported_simd_targets()) {
    SCOPED_TRACE(target);
    use_simd_target(target);
    std::vector<CellKey> key = expected;
    key[0] = key[n - 1] = 7;                 // outside the range: left alone
    key[3] = key[begin] = key[end - 1] = 0;  // three stale keys in the range
    std::vector<std::uint32_t> bucket(n, 0xdeadbeef);
    const int changed = keys_and_buckets(x.data(), y.data(), z.data(), box.x(), box.y(), box.z(), mask,
                                         key.data(), bucket.data(), begin, end);
    EXPECT_EQ(changed, 3);
    EXPECT_EQ(key[0], 7u);
    EXPECT_EQ(key[n - 1], 7u);
    EXPECT_EQ(bucket[0], 0xdeadbeefu);
    for (int i = begin; i < end; ++i) {
      EXPECT_EQ(key[i], expected[i]) << "mass " << i;
      EXPECT_EQ(bucket[i], hash_keys::bucket_of(expected[i], mask)) << "mass " << i;
    }
    EXPECT_EQ(keys_and_buckets(x.data(), y.data(), z.data(), box.x(), box.y(), box.z(), mask, key.data(),
                               bucket.data(), begin, end),
              0);
  }
  use_simd_target(supported_simd_targets().front());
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

// The four phases for every part in turn, each phase for all parts before
// the next: what `parts` threads with a barrier between phases compute.
// Returns how many masses count() found in other boxes.
int build_in_parts(SpatialHash& hash, const Coords& pos, int parts) {
  int changed = 0;
  for (int p = 0; p < parts; ++p) changed += hash.count(pos, box, p, parts);
  for (int p = 0; p < parts; ++p) hash.measure(pos, p, parts);
  for (int p = 0; p < parts; ++p) hash.place(p, parts);
  for (int p = 0; p < parts; ++p) hash.scatter(pos, p, parts);
  return changed;
}

// Each bucket's masses, by bucket number.
std::vector<std::vector<int>> bucket_lists(const SpatialHash& hash) {
  std::vector<std::vector<int>> lists(hash.bucket_count());
  for (int b = 0; b < hash.bucket_count(); ++b)
    for (int e = hash.bucket_begin(b); e < hash.bucket_end(b); ++e) lists[b].push_back(hash.entries()[e]);
  return lists;
}

// Every mass is listed once, in the bucket of its box, in increasing order
// within a bucket, with its position and key alongside; built by one part
// and by three, for mass counts that do not split evenly, and for fewer
// masses than parts.
TEST(SpatialHash, EveryMassIsListedOnceInIncreasingOrderWithinItsBucket) {
  for (const int count : {1, 2, 3, 5, 601})
    for (const int parts : {1, 3}) {
      const Coords pos = random_positions(count, 11);
      SpatialHash hash;
      hash.reserve(count, parts);
      build_in_parts(hash, pos, parts);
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
          if (cell_key(pos[0][i], pos[1][i], pos[2][i], box) ==
              cell_key(pos[0][j], pos[1][j], pos[2][j], box)) {
            EXPECT_EQ(listed_bucket[i], listed_bucket[j]);
          }
      }
    }
}

// Built by 2, 3 or 8 parts, in any order of part counts from build to build,
// every bucket lists the same masses in the same order as one part lists
// them, with their positions and keys alongside.
TEST(SpatialHash, PartsListEveryBucketAsOnePartDoes) {
  const int n = 1001;
  SpatialHash one, split;
  one.reserve(n);
  split.reserve(n, 8);
  unsigned seed = 21;
  for (const int parts : {2, 3, 8, 1, 3, 3, 2}) {
    const Coords pos = random_positions(n, seed++);
    one.build(pos, box);
    build_in_parts(split, pos, parts);
    EXPECT_EQ(bucket_lists(split), bucket_lists(one)) << parts << " parts";
    for (int e = 0; e < n; ++e) {
      const int i = split.entries()[e];
      for (int axis = 0; axis < 3; ++axis) ASSERT_EQ(split.sorted_position()[axis][e], pos[axis][i]);
      ASSERT_EQ(split.sorted_key()[e], cell_key(pos[0][i], pos[1][i], pos[2][i], box));
    }
  }
}

// A rebuild where no mass changed box keeps the buckets and refreshes the
// A rebuild where no mass changed box keeps the buckets and refreshes the
// positions; one mass moved to another box makes it sort again.
TEST(SpatialHash, RebuildWithTheSameBoxesRefreshesPositionsOnly) {
  const int n = 601;
  Coords pos = random_positions(n, 13);
  SpatialHash hash;
  hash.reserve(n, 2);
  EXPECT_EQ(build_in_parts(hash, pos, 2), n);  // all new (no build yet)
  const std::vector<int> entries = hash.entries();
  // nudge every mass toward the centre of its box: same boxes, new positions
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i < n; ++i) {
      const double size = box[axis], cell = std::floor(pos[axis][i] / size);
      pos[axis][i] = 0.5 * pos[axis][i] + 0.5 * (cell + 0.5) * size;
    }
  EXPECT_EQ(build_in_parts(hash, pos, 2), 0);
  EXPECT_EQ(hash.entries(), entries);
  for (int e = 0; e < n; ++e)
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(hash.sorted_position()[axis][e], pos[axis][hash.entries()[e]]);
  // mass 600 (part 1's) into a box of its own, far away: both parts sort again, and it is in a bucket by
  // itself
  pos[0][600] = 5.0;
  EXPECT_EQ(build_in_parts(hash, pos, 2), 1);
  int listed = 0;
  hash.for_each_entry_in_box(cell_key(pos[0][600], pos[1][600], pos[2][600], box), [&](int e) {
    EXPECT_EQ(hash.entries()[e], 600);
    EXPECT_EQ(hash.sorted_position()[0][e], 5.0);
    ++listed;
  });
  EXPECT_EQ(listed, 1);
  EXPECT_NE(hash.entries(), entries);
}

TEST(SpatialHash, OtherPartCountsOrAChangeSinceTheLastBuildMakeItSort) {
  const int n = 601;
  Coords pos = random_positions(n, 17);
  SpatialHash hash, one;
  hash.reserve(n, 3);
  one.reserve(n);
  build_in_parts(hash, pos, 3);
  // no mass moved, but two parts now: their buckets, not the three parts' ones
  EXPECT_EQ(build_in_parts(hash, pos, 2), 0);
  one.build(pos, box);
  EXPECT_EQ(bucket_lists(hash), bucket_lists(one));
  for (int p = 0; p < 2; ++p) {  // each part's crowded buckets start with one of its masses
    const SpatialHash::Range part = SpatialHash::part_masses(n, p, 2), crowded = hash.crowded_of(p);
    for (int c = crowded.begin; c < crowded.end; ++c) {
      const int first = hash.entries()[hash.crowded_ranges()[c].begin];
      EXPECT_GE(first, part.begin);
      EXPECT_LT(first, part.end);
    }
  }
  // keys counted twice before one build: the second count finds nothing new,
  // but the first moved a mass, so the build must not keep the old buckets
  pos[0][0] = 5.0;
  EXPECT_EQ(hash.count(pos, box, 0, 1), 1);
  EXPECT_EQ(build_in_parts(hash, pos, 1), 0);
  one.build(pos, box);
  EXPECT_EQ(bucket_lists(hash), bucket_lists(one));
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

TEST(SpatialHash, CrowdedBucketsAreExactlyThoseWithTwoMassesInEveryPart) {
  const int n = 2000;
  const Coords pos = random_positions(n, 5);
  SpatialHash hash;
  hash.reserve(n);
  hash.build(pos, box);
  using Span = std::pair<int, int>;
  std::vector<Span> want;
  for (int b = 0; b < hash.bucket_count(); ++b) {
    const int size = hash.bucket_end(b) - hash.bucket_begin(b);
    if (size >= 2) want.emplace_back(hash.bucket_begin(b), hash.bucket_end(b));
  }
  ASSERT_GT(want.size(), 10u);
  std::vector<Span> got;
  for (int c = hash.crowded_of(0).begin; c < hash.crowded_of(0).end; ++c)
    got.emplace_back(hash.crowded_ranges()[c].begin, hash.crowded_ranges()[c].end);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  // built by three parts: their crowded buckets together are the same buckets
  SpatialHash split;
  split.reserve(n, 3);
  build_in_parts(split, pos, 3);
  std::vector<std::vector<int>> want_lists, got_lists;
  for (const Span& span : want)
    want_lists.emplace_back(hash.entries().begin() + span.first, hash.entries().begin() + span.second);
  for (int p = 0; p < 3; ++p)
    for (int c = split.crowded_of(p).begin; c < split.crowded_of(p).end; ++c)
      got_lists.emplace_back(split.entries().begin() + split.crowded_ranges()[c].begin,
                             split.entries().begin() + split.crowded_ranges()[c].end);
  std::sort(want_lists.begin(), want_lists.end());
  std::sort(got_lists.begin(), got_lists.end());
  EXPECT_EQ(got_lists, want_lists);
}

// Two shares of three parts' crowded buckets (as when the parts' work is
// uneven) and three of one part's: every crowded bucket in exactly one share,
// each share's pairs off its fraction of them by less than the largest bucket's.
TEST(SpatialHash, SharesCoverEveryCrowdedBucketOnceWithEvenWork) {
  const int n = 2000;
  Coords pos = random_positions(n, 5);
  for (int i = 0; i < n / 3; ++i)  // the first third crowded into a small region: part 0 has most pairs
    for (auto& axis : pos) axis[i] *= 0.6;
  for (const auto& [parts, shares] : {std::pair{3, 2}, std::pair{1, 3}}) {
    SpatialHash hash;
    hash.reserve(n, parts);
    build_in_parts(hash, pos, parts);
    std::vector<int> seen(n, 0);
    long long total = 0, largest = 0;
    std::vector<long long> share_work(shares, 0);
    for (int s = 0; s < shares; ++s) {
      const SpatialHash::Runs runs = hash.crowded_share(s, shares);
      for (int k = 0; k < runs.count; ++k)
        for (int c = runs.run[k].begin; c < runs.run[k].end; ++c) {
          const auto [first, last] = hash.crowded_ranges()[c];
          ASSERT_GE(last - first, 2);
          share_work[s] += 1LL * (last - first) * (last - first);
          largest = std::max(largest, 1LL * (last - first) * (last - first));
          for (int e = first; e < last; ++e) ++seen[e];
        }
      total += share_work[s];
    }
    for (int b = 0; b < hash.bucket_count(); ++b)
      for (int e = hash.bucket_begin(b); e < hash.bucket_end(b); ++e)
        EXPECT_EQ(seen[e], hash.bucket_end(b) - hash.bucket_begin(b) >= 2 ? 1 : 0) << "entry " << e;
    EXPECT_LT(largest, total / 20);  // (so the bound below says something)
    for (int s = 0; s < shares; ++s)
      EXPECT_NEAR(static_cast<double>(share_work[s]), total / double(shares), largest)
          << parts << " parts, share " << s;
  }
}

}  // namespace
}  // namespace clothsim
