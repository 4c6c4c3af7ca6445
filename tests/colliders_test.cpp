#include "clothsim/colliders.h"

#include <gtest/gtest.h>

#include "expect_vec3.h"

namespace clothsim {
namespace {

using test::expect_near;

TEST(Sphere, OutsideIsUntouched) {
  const Sphere s{{0, 0, 0}, 1.0, 0.3};
  EXPECT_EQ(collide_sphere(s, {0, 1.5, 0}, {0, 1.6, 0}), Vec3(0, 1.5, 0));
}

TEST(Sphere, InsideGoesToTheTangentPointWithoutFriction) {
  const Sphere s{{1, 0, 0}, 2.0, 0.0};
  // tangent point: origin + r * (p - o)/|p - o| = (1,0,0) + 2 * (0,1,0)
  expect_near(collide_sphere(s, {1, 1.5, 0}, {1.2, 2.1, 0}), {1, 2, 0});
}

TEST(Sphere, FrictionScalesTheCorrectionFromTheLastPosition) {
  const Sphere s{{0, 0, 0}, 1.0, 0.25};
  const Vec3 last(0.3, 1.2, 0), pos(0.6, 0.8 * 0.9, 0);  // |pos| < 1
  const Vec3 tangent = pos.normalized();
  expect_near(collide_sphere(s, pos, last), last + 0.75 * (tangent - last));
}

TEST(Sphere, MassAtTheOriginLeavesTheWayItCame) {
  const Sphere s{{0, 0, 0}, 1.0, 0.0};
  expect_near(collide_sphere(s, {0, 0, 0}, {0, 0, 2}), {0, 0, 1});
}

TEST(Plane, CrossingFromAboveComesBackJustAbove) {
  const Plane p{{0, 0, 0}, {0, 1, 0}, 0.0};
  // tangent point (0.5, 0, 0.2), offset 1e-4 up
  expect_near(collide_plane(p, {0.5, -0.01, 0.2}, {0.4, 0.02, 0.2}), {0.5, surface_offset, 0.2});
}

TEST(Plane, CrossingFromBelowComesBackJustBelow) {
  const Plane p{{0, 1, 0}, {0, 1, 0}, 0.0};
  expect_near(collide_plane(p, {0, 1.02, 0}, {0, 0.99, 0}), {0, 1 - surface_offset, 0});
}

TEST(Plane, FrictionScalesTheCorrection) {
  const Plane p{{0, 0, 0}, {0, 1, 0}, 0.5};
  const Vec3 last(0, 0.01, 0), pos(0.1, -0.01, 0);
  const Vec3 target(0.1, surface_offset, 0);
  expect_near(collide_plane(p, pos, last), last + 0.5 * (target - last));
  // full friction: the mass stays where it was
  expect_near(collide_plane({{0, 0, 0}, {0, 1, 0}, 1.0}, pos, last), last);
}

TEST(Plane, NoCrossingIsUntouched) {
  const Plane p{{0, 0, 0}, {0, 0, 1}, 0.5};
  EXPECT_EQ(collide_plane(p, {1, 1, 0.5}, {1, 1, 0.7}), Vec3(1, 1, 0.5));
  EXPECT_EQ(collide_plane(p, {1, 1, -0.5}, {1, 1, -0.7}), Vec3(1, 1, -0.5));
}

TEST(Plane, TiltedPlaneProjectsAlongItsNormal) {
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const Plane p{{0, 0, 0}, n, 0.0};
  const Vec3 pos(0.1, -0.3, 0);  // below: side = -0.2/sqrt2
  const Vec3 got = collide_plane(p, pos, {1, 1, 0});
  EXPECT_NEAR((got - p.point).dot(n), surface_offset, 1e-15);
  expect_near(got, pos - pos.dot(n) * n + surface_offset * n);
}

TEST(Colliders, AllShapesApplyInOrder) {
  Colliders c;
  c.spheres.push_back({{0, 0, 0}, 0.5, 0.0});
  c.planes.push_back({{0, 0, 0}, {0, 1, 0}, 0.0});
  // pushed out of the sphere (to y = -0.5), then back over the plane
  const Vec3 got = collide_all(c, {0, -0.1, 0}, {0, 0.2, 0});
  expect_near(got, {0, surface_offset, 0});
}

}  // namespace
}  // namespace clothsim
