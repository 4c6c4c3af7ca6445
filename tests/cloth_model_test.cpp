#include "clothsim/cloth_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

ClothSpec grid(int n, int m, Orientation o = Orientation::horizontal) {
  ClothSpec s;
  s.width = 2.0;
  s.height = 1.0;
  s.num_width_points = n;
  s.num_height_points = m;
  s.orientation = o;
  return s;
}

TEST(ClothModel, HorizontalGridPositionsInRowMajorOrder) {
  const ClothModel m = build_cloth_model(grid(3, 2));
  ASSERT_EQ(m.particle_count, 6);
  const Vec3 expected[] = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {0, 1, 1}, {1, 1, 1}, {2, 1, 1}};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(m.rest_position[i], expected[i]) << "mass " << i;
}

TEST(ClothModel, VerticalGridVariesOverXyWithSmallSeededZ) {
  ClothSpec s = grid(4, 3, Orientation::vertical);
  const ClothModel m = build_cloth_model(s);
  EXPECT_EQ(m.rest_position[0].head<2>(), Vec2(0, 0));
  EXPECT_EQ(m.rest_position[11].head<2>(), Vec2(2, 1));  // last mass at (width, height)
  EXPECT_DOUBLE_EQ(m.rest_position[m.index(1, 2)].x(), 2.0 / 3.0);
  bool any_nonzero = false;
  for (const Vec3& p : m.rest_position) {
    EXPECT_LE(std::abs(p.z()), 1e-3);
    any_nonzero = any_nonzero || p.z() != 0.0;
  }
  EXPECT_TRUE(any_nonzero);
  // same seed, same cloth, bit for bit; another seed, another cloth
  EXPECT_EQ(build_cloth_model(s).rest_position, m.rest_position);
  s.seed = 2;
  EXPECT_NE(build_cloth_model(s).rest_position, m.rest_position);
}

struct Counts {
  int n, m;
  std::size_t structural, shearing, bending;
};

class SpringCounts : public ::testing::TestWithParam<Counts> {};

TEST_P(SpringCounts, MatchTheFormulas) {
  const Counts c = GetParam();
  const ClothModel m = build_cloth_model(grid(c.n, c.m));
  EXPECT_EQ(m.spring_count(SpringType::structural), c.structural);
  EXPECT_EQ(m.spring_count(SpringType::shearing), c.shearing);
  EXPECT_EQ(m.spring_count(SpringType::bending), c.bending);
  EXPECT_EQ(m.spring_count(), c.structural + c.shearing + c.bending);
}

// 2nm - n - m structural, 2(n-1)(m-1) shearing, 2nm - 2n - 2m bending (n, m >= 2);
// a single row or column has only its own line of springs.
INSTANTIATE_TEST_SUITE_P(Grids, SpringCounts,
                         ::testing::Values(Counts{50, 50, 4900, 4802, 4800}, Counts{3, 4, 17, 12, 10},
                                           Counts{2, 2, 4, 2, 0}, Counts{1, 5, 4, 0, 3},
                                           Counts{5, 1, 4, 0, 3}, Counts{1, 1, 0, 0, 0},
                                           Counts{1, 2, 1, 0, 0}));

TEST(ClothModel, SpringsJoinTheAssignmentsNeighbours) {
  const int n = 4, rows = 3;
  const ClothModel m = build_cloth_model(grid(n, rows));
  std::set<std::tuple<int, int, SpringType>> got, want;
  for (std::size_t s = 0; s < m.spring_count(); ++s) got.insert({m.spring_a[s], m.spring_b[s], m.spring_type[s]});
  auto add = [&](int x, int y, int bx, int by, SpringType t) {
    if (bx >= 0 && bx < n && by >= 0 && by < rows) want.insert({m.index(x, y), m.index(bx, by), t});
  };
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < n; ++x) {
      add(x, y, x - 1, y, SpringType::structural);  // left
      add(x, y, x, y - 1, SpringType::structural);  // above
      add(x, y, x - 1, y - 1, SpringType::shearing);  // upper left
      add(x, y, x + 1, y - 1, SpringType::shearing);  // upper right
      add(x, y, x - 2, y, SpringType::bending);     // two left
      add(x, y, x, y - 2, SpringType::bending);     // two above
    }
  EXPECT_EQ(got, want);
  EXPECT_EQ(got.size(), m.spring_count());  // no duplicates
}

TEST(ClothModel, RestLengthIsTheInitialDistance) {
  const ClothModel m = build_cloth_model(grid(5, 4, Orientation::vertical));
  for (std::size_t s = 0; s < m.spring_count(); ++s)
    EXPECT_EQ(m.spring_rest_length[s], (m.rest_position[m.spring_a[s]] - m.rest_position[m.spring_b[s]]).norm());
}

// Provot's vector pre-test compares against this float: it must never be
// above (1.1 rest)^2 (or a spring over its limit would be skipped), and be the
// largest float that is not (so it lets through as little as a float can).
TEST(ClothModel, ProvotLimitIsTheLargestFloatNotAboveTheSquaredLimit) {
  const ClothModel m = build_cloth_model(grid(7, 5, Orientation::vertical));
  int springs = 0;
  for (const SpringFamily& fam : m.spring_families) {
    ASSERT_EQ(fam.provot_limit_squared.size(), static_cast<std::size_t>(m.particle_count));
    for (int a = 0; a < m.particle_count; ++a) {
      const float limit = fam.provot_limit_squared[a];
      if (fam.exists[a] == 0.0) {
        EXPECT_EQ(limit, std::numeric_limits<float>::infinity());
        continue;
      }
      ++springs;
      const double max_len = 1.1 * fam.rest_length[a];
      EXPECT_LE(double(limit), max_len * max_len);
      EXPECT_GT(double(std::nextafter(limit, std::numeric_limits<float>::infinity())), max_len * max_len);
    }
  }
  EXPECT_EQ(springs, static_cast<int>(m.spring_count()));
}

TEST(ClothModel, PinnedFlagsFollowGridIndices) {
  ClothSpec s = grid(5, 4);
  s.pinned = {{0, 0}, {4, 0}, {2, 3}};
  const ClothModel m = build_cloth_model(s);
  int pinned = 0;
  for (int i = 0; i < m.particle_count; ++i) pinned += m.pinned[i];
  EXPECT_EQ(pinned, 3);
  EXPECT_TRUE(m.pinned[m.index(0, 0)] && m.pinned[m.index(4, 0)] && m.pinned[m.index(2, 3)]);
  EXPECT_EQ(m.free_weight[m.index(2, 3)], 0.0);
  EXPECT_EQ(m.free_weight[m.index(1, 1)], 1.0);
}

TEST(ClothModel, PointMassAndHashBox) {
  const ClothModel m = build_cloth_model(grid(4, 5));
  SimParams p;
  p.density = 150;
  EXPECT_DOUBLE_EQ(m.point_mass(p), 2.0 * 1.0 * 150 / 4 / 5);
  EXPECT_EQ(m.hash_box_size(), Vec3(1.5, 0.6, 1.5));  // w = 3*2/4, h = 3*1/5, t = max
}

TEST(ClothModel, TrianglesCoverEveryCellAndUvsSpanTheUnitSquare) {
  const ClothModel m = build_cloth_model(grid(3, 4));
  EXPECT_EQ(m.triangles.size(), 2u * 2 * 3);
  EXPECT_EQ(m.uv.front(), Vec2(0, 0));
  EXPECT_EQ(m.uv.back(), Vec2(1, 1));
}

TEST(ClothModel, RejectsGridsThatMakeNoSense) {
  ClothSpec s = grid(3, 3);
  s.pinned = {{3, 0}};
  EXPECT_THROW(build_cloth_model(s), ParamError);
  s = grid(0, 3);
  EXPECT_THROW(build_cloth_model(s), ParamError);
  s = grid(3, 3);
  s.width = -1;
  EXPECT_THROW(build_cloth_model(s), ParamError);
}

}  // namespace
}  // namespace clothsim
