#include "clothsim/spatial_hash.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace clothsim
