// Orbit camera maths without a window: framing, rotation, pan, zoom limits, matrices.
#include "clothsim_viewer/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace clothsim;

namespace {
constexpr double pi = 3.14159265358979323846;

OrbitCamera framed() {
  OrbitCamera c;
  c.frame(Vec3(0, 0, 0), Vec3(1, 1, 1), 1.0);
  return c;
}
}  // namespace

TEST(Camera, FrameTargetsTheBoxCentreFromWhereTheWholeBoxIsInView) {
  OrbitCamera c;
  const Vec3 low(0, 0, 0), high(2, 0.8, 0.5);
  c.frame(low, high, 2.0);
  EXPECT_TRUE(c.target().isApprox(Vec3(1, 0.4, 0.25)));
  EXPECT_NEAR(c.limits().min_distance, 0.18, 1e-12);
  EXPECT_NEAR(c.limits().max_distance, 36.0, 1e-12);
  EXPECT_NEAR((c.position() - c.target()).norm(), c.distance(), 1e-12);
  // every corner lands within 90% of the half height and width (a square
  // window), and one corner on that bound: no farther than needed
  const Mat4 to_clip = c.projection_matrix(1.0) * c.view_matrix();
  double widest = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
    const Eigen::Vector4d clip = to_clip * corner.homogeneous();
    widest = std::max({widest, std::abs(clip.x() / clip.w()), std::abs(clip.y() / clip.w())});
  }
  EXPECT_NEAR(widest, 0.9, 1e-9);
}

TEST(Camera, FrameOfASmallBoxStaysAtTheOriginalsStartDistance) {
  OrbitCamera c;
  c.frame(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1), 1.0);
  EXPECT_NEAR(c.distance(), 2.0 * 0.9, 1e-12);  // twice the canonical 0.9 size
}

TEST(Camera, FrameOfANonFiniteBoxLooksAtTheOrigin) {
  OrbitCamera c;
  const double inf = std::numeric_limits<double>::infinity();
  c.frame(Vec3(inf, inf, inf), Vec3(-inf, -inf, -inf), 1.0);  // an empty Aabb
  EXPECT_TRUE(c.target().isApprox(Vec3::Zero()));
  EXPECT_TRUE(std::isfinite(c.distance()));
}

TEST(Camera, AxesAreOrthonormalAndForwardPointsAtTarget) {
  OrbitCamera c = framed();
  c.rotate(0.7, -0.3);
  EXPECT_NEAR(c.forward().norm(), 1, 1e-12);
  EXPECT_NEAR(c.right().norm(), 1, 1e-12);
  EXPECT_NEAR(c.up().norm(), 1, 1e-12);
  EXPECT_NEAR(c.forward().dot(c.right()), 0, 1e-12);
  EXPECT_NEAR(c.forward().dot(c.up()), 0, 1e-12);
  EXPECT_GT(c.up().y(), 0);  // never upside down
  EXPECT_TRUE((c.position() + c.distance() * c.forward()).isApprox(c.target(), 1e-12));
}

TEST(Camera, RotationKeepsDistanceAndTarget) {
  OrbitCamera c = framed();
  const double d = c.distance();
  c.rotate(1.0, 0.2);
  EXPECT_NEAR((c.position() - c.target()).norm(), d, 1e-12);
  EXPECT_TRUE(c.target().isApprox(Vec3(0.5, 0.5, 0.5)));
}

TEST(Camera, AzimuthQuarterTurnMovesEyeAroundY) {
  OrbitCamera c = framed();
  c.rotate(-c.azimuth(), -c.elevation());  // eye on +z of the target, level
  EXPECT_TRUE((c.position() - c.target()).normalized().isApprox(Vec3(0, 0, 1), 1e-12));
  c.rotate(pi / 2, 0);
  EXPECT_TRUE((c.position() - c.target()).normalized().isApprox(Vec3(1, 0, 0), 1e-12));
  EXPECT_TRUE(c.right().isApprox(Vec3(0, 0, -1), 1e-12));
}

TEST(Camera, AzimuthWrapsAndElevationStopsShortOfThePoles) {
  OrbitCamera c = framed();
  c.rotate(10 * pi + 0.1, 0);
  EXPECT_GT(c.azimuth(), -pi);
  EXPECT_LE(c.azimuth(), pi);
  c.rotate(0, 100.0);
  EXPECT_NEAR(c.elevation(), pi / 2 - CameraLimits::pole_margin, 1e-12);
  c.rotate(0, -100.0);
  EXPECT_NEAR(c.elevation(), -(pi / 2 - CameraLimits::pole_margin), 1e-12);
  EXPECT_TRUE(c.view_matrix().allFinite());
}

TEST(Camera, RotateByPixelsTurnsPiAcrossTheWindow) {
  OrbitCamera c = framed();
  const double a0 = c.azimuth(), e0 = c.elevation();
  c.rotate_by_pixels(512, 0, 1024, 800);
  EXPECT_NEAR(std::remainder(c.azimuth() - a0, 2 * pi), -pi / 2, 1e-12);
  c.rotate_by_pixels(0, -80, 1024, 800);
  EXPECT_NEAR(c.elevation(), e0 - pi / 10, 1e-12);
}

TEST(Camera, PanMovesTargetInTheViewPlane) {
  OrbitCamera c = framed();
  const Vec3 t0 = c.target(), f = c.forward();
  c.pan(0.3, -0.2);
  const Vec3 moved = c.target() - t0;
  EXPECT_NEAR(moved.dot(f), 0, 1e-12);
  EXPECT_TRUE(moved.isApprox(0.3 * c.right() - 0.2 * c.up(), 1e-12));
  EXPECT_TRUE(c.forward().isApprox(f, 1e-12));  // panning does not turn the camera
}

TEST(Camera, PanByPixelsFollowsTheCursorAtTargetDepth) {
  OrbitCamera c = framed();
  const Vec3 t0 = c.target();
  // dragging right by the whole window height moves the scene right by the view height at the target
  c.pan_by_pixels(800, 0, 800);
  const double view_height = 2 * c.distance() * std::tan(OrbitCamera::vertical_fov / 2);
  EXPECT_TRUE((c.target() - t0).isApprox(-view_height * c.right(), 1e-12));
}

TEST(Camera, ZoomIsClampedToTheLimits) {
  OrbitCamera c = framed();
  const double d = c.distance();
  c.zoom(1);
  EXPECT_NEAR(c.distance(), 0.9 * d, 1e-12);
  c.zoom(-1);
  EXPECT_NEAR(c.distance(), d, 1e-12);
  c.zoom(1000);
  EXPECT_DOUBLE_EQ(c.distance(), c.limits().min_distance);
  c.zoom(-1000);
  EXPECT_DOUBLE_EQ(c.distance(), c.limits().max_distance);
}

TEST(Camera, ResetReturnsToTheFraming) {
  OrbitCamera c = framed();
  const Vec3 eye = c.position();
  c.rotate(1, 0.5);
  c.pan(1, 1);
  c.zoom(5);
  c.reset();
  EXPECT_TRUE(c.position().isApprox(eye, 1e-12));
  EXPECT_TRUE(c.target().isApprox(Vec3(0.5, 0.5, 0.5)));
}

TEST(Camera, MatricesProjectTheTargetToTheScreenCentre) {
  OrbitCamera c = framed();
  c.rotate(0.3, 0.2);
  const Eigen::Vector4d clip =
      c.projection_matrix(1024.0 / 800.0) * c.view_matrix() * c.target().homogeneous();
  EXPECT_NEAR(clip.x() / clip.w(), 0, 1e-12);
  EXPECT_NEAR(clip.y() / clip.w(), 0, 1e-12);
  const double depth = clip.z() / clip.w();
  EXPECT_GT(depth, -1);
  EXPECT_LT(depth, 1);
  // a point to the camera's right lands right of centre, one above it above
  const Eigen::Vector4d r = c.projection_matrix(1.28) * c.view_matrix() * (c.target() + 0.1 * c.right()).homogeneous();
  const Eigen::Vector4d u = c.projection_matrix(1.28) * c.view_matrix() * (c.target() + 0.1 * c.up()).homogeneous();
  EXPECT_GT(r.x() / r.w(), 0);
  EXPECT_GT(u.y() / u.w(), 0);
}
