#include "clothsim_viewer/light_view.h"

#include <gtest/gtest.h>

namespace clothsim {
namespace {

Eigen::Vector4d apply(const Mat4& m, const Vec3& p) { return m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0); }

TEST(LightView, TheBoundingSphereFitsTheShadowMapsBox) {
  const Vec3 light(1, 3.5, 2.5), centre(0.5, 1, 0.5);
  const double radius = 2.2;
  const Mat4 m = light_view_projection(light, centre, radius);
  // the centre is in the middle of the map, halfway in depth
  const Eigen::Vector4d c = apply(m, centre);
  EXPECT_NEAR(c.x(), 0, 1e-12);
  EXPECT_NEAR(c.y(), 0, 1e-12);
  EXPECT_NEAR(c.z(), 0, 1e-12);
  // points on the sphere stay inside [-1, 1]; nearer the light is smaller depth
  const Vec3 towards_light = (light - centre).normalized();
  EXPECT_NEAR(apply(m, centre + radius * towards_light).z(), -1, 1e-12);
  EXPECT_NEAR(apply(m, centre - radius * towards_light).z(), 1, 1e-12);
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-0.6, 0.8, 0)}) {
    const Eigen::Vector4d p = apply(m, centre + radius * d);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(p[k]), 1 + 1e-12);
  }
  // texture space is [0, 1]
  const Eigen::Vector4d t = clip_to_texture() * Eigen::Vector4d(-1, 1, 0, 1);
  EXPECT_DOUBLE_EQ(t.x(), 0);
  EXPECT_DOUBLE_EQ(t.y(), 1);
  EXPECT_DOUBLE_EQ(t.z(), 0.5);
}

TEST(LightView, ALightStraightAboveStillHasAnUpVector) {
  const Mat4 m = light_view_projection(Vec3(0, 5, 0), Vec3(0, 0, 0), 1.0);
  EXPECT_TRUE(m.allFinite());
  EXPECT_NEAR(apply(m, Vec3(0, 1, 0)).z(), -1, 1e-12);
}

}  // namespace
}  // namespace clothsim
