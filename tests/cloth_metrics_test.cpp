#include "clothsim/cloth_metrics.h"

#include <gtest/gtest.h>

#include "clothsim/cloth_mesh.h"

namespace clothsim {
namespace {

ClothModel small_cloth() {
  ClothSpec spec;
  spec.num_width_points = 3;
  spec.num_height_points = 3;
  return build_cloth_model(spec);
}

TEST(ClothMetrics, CentroidLowestPointAndStretch) {
  const ClothModel m = small_cloth();
  ClothState s = m.initial_state();
  EXPECT_NEAR((centroid(s) - Vec3(0.5, 1, 0.5)).norm(), 0, 1e-15);
  EXPECT_DOUBLE_EQ(max_stretch(m, s), 1.0);
  s.set(8, {1.0, 0.25, 1.5});  // corner (2,2) pulled 0.5 m out along z and down
  EXPECT_EQ(lowest_point(s), Vec3(1.0, 0.25, 1.5));
  // its structural spring to (2,1) at (1,1,0.5): length sqrt(0.75^2 + 1) over rest 0.5
  EXPECT_NEAR(max_stretch(m, s), std::sqrt(0.75 * 0.75 + 1.0) / 0.5, 1e-12);
  EXPECT_TRUE(all_finite(s));
  s.last_position[2][3] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(all_finite(s));
}

TEST(ClothMetrics, KineticEnergyFromVerletVelocity) {
  const ClothModel m = small_cloth();
  ClothState s = m.initial_state();
  SimParams p;
  for (int i = 0; i < 9; ++i) s.last_position[1][i] += p.dt() * 2.0;  // all moving down at 2 m/s
  EXPECT_NEAR(kinetic_energy(m, p, s), 0.5 * 9 * m.point_mass(p) * 4.0, 1e-9);
}

TEST(ClothMesh, FlatClothNormalsAreUnitAndPerpendicular) {
  const ClothModel m = small_cloth();
  std::vector<Vec3> normals;
  compute_vertex_normals(m, m.initial_state(), normals);
  ASSERT_EQ(normals.size(), 9u);
  for (const Vec3& n : normals) EXPECT_NEAR(std::abs(n.y()), 1.0, 1e-15);
  EXPECT_EQ(normals[0], normals[8]);  // one consistent side
}

TEST(ClothMesh, NormalsAverageTheTrianglesAroundAVertexByArea) {
  ClothSpec spec;
  spec.num_width_points = 2;
  spec.num_height_points = 2;
  const ClothModel m = build_cloth_model(spec);
  ClothState s = m.initial_state();
  s.set(3, {1, 2, 1});  // lift the far corner: the second triangle tilts
  std::vector<Vec3> normals;
  compute_vertex_normals(m, s, normals);
  // vertex 0 touches only the flat triangle (0,2,1)
  EXPECT_NEAR((normals[0] - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  // vertex 3 touches only the tilted one (1, 2, 3): normal of (p2-p1) x (p3-p1)
  const Vec3 tilted = (s.get(2) - s.get(1)).cross(s.get(3) - s.get(1)).normalized();
  EXPECT_NEAR((normals[3] - tilted).norm(), 0, 1e-15);
  // vertex 1 is shared: area-weighted sum of both
  const Vec3 flat2 = (s.get(2) - s.get(0)).cross(s.get(1) - s.get(0));
  const Vec3 tilt2 = (s.get(2) - s.get(1)).cross(s.get(3) - s.get(1));
  EXPECT_NEAR((normals[1] - (flat2 + tilt2).normalized()).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace clothsim
