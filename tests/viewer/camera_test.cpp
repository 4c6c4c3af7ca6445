// Orbit camera maths without a window: framing, rotation, pan, zoom limits, matrices.
#include "clothsim_viewer/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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

namespace {
// The window pixels (x right, y down) of the box's corners as the camera draws them in its view area.
std::vector<Eigen::Vector2d> corner_pixels(const OrbitCamera& c, const Vec3& low, const Vec3& high) {
  const ViewArea& a = c.view_area();
  const Mat4 to_clip = c.projection_matrix() * c.view_matrix();
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
    const Eigen::Vector4d clip = to_clip * corner.homogeneous();
    out.emplace_back((clip.x() / clip.w() + 1) / 2 * a.width, (1 - clip.y() / clip.w()) / 2 * a.height);
  }
  return out;
}
}  // namespace

TEST(Camera, FrameFitsTheBoxInTheFreePartRightOfThePanel) {
  // a wide box (2 m by 0.8 m) in a 1024 x 800 window whose left 310 pixels the panel covers
  const Vec3 low(0, 0, 0), high(2, 0.8, 0.5);
  const ViewArea area{1024, 800, 310};
  OrbitCamera c;
  c.frame(low, high, 2.0, area);
  // the free part is 714 x 800, centred at x = 667: every corner within 90%
  // of its half extents (321.3 and 360 pixels) from there, one on that bound
  double widest = 0;
  for (const Eigen::Vector2d& p : corner_pixels(c, low, high)) {
    EXPECT_GT(p.x(), 310.0);
    EXPECT_LT(p.x(), 1024.0);
    widest = std::max({widest, std::abs(p.x() - 667.0) / 357.0, std::abs(p.y() - 400.0) / 400.0});
  }
  EXPECT_NEAR(widest, 0.9, 1e-9);
  // the target, on the view axis, is drawn at the free part's centre
  const Eigen::Vector4d clip = c.projection_matrix() * c.view_matrix() * c.target().homogeneous();
  EXPECT_NEAR((clip.x() / clip.w() + 1) / 2 * 1024, 667.0, 1e-9);
  EXPECT_NEAR(clip.y() / clip.w(), 0.0, 1e-12);
  // with the whole window free the same box is framed nearer (it is the width that binds)
  OrbitCamera whole;
  whole.frame(low, high, 2.0, ViewArea{1024, 800, 0});
  EXPECT_LT(whole.distance(), c.distance());
}

TEST(Camera, ANewViewAreaReframesOnlyACameraTheUserHasNotMoved) {
  const Vec3 low(0, 0, 0), high(2, 0.8, 0.5);
  OrbitCamera c;
  c.frame(low, high, 2.0, ViewArea{1024, 800, 310});
  EXPECT_TRUE(c.at_home());
  // the panel hidden: framed again for the whole window
  c.set_view_area(ViewArea{1024, 800, 0});
  OrbitCamera whole;
  whole.frame(low, high, 2.0, ViewArea{1024, 800, 0});
  EXPECT_EQ(c.distance(), whole.distance());
  EXPECT_TRUE(c.at_home());
  // moved by the user: a resize keeps the view; SPACE then frames for the new size
  c.rotate(0.4, 0.1);
  const double azimuth = c.azimuth();
  c.set_view_area(ViewArea{600, 800, 310});
  EXPECT_EQ(c.azimuth(), azimuth);
  EXPECT_FALSE(c.at_home());
  c.reset();
  for (const Eigen::Vector2d& p : corner_pixels(c, low, high)) {
    EXPECT_GT(p.x(), 310.0);
    EXPECT_LT(p.x(), 600.0);
    EXPECT_GT(p.y(), 0.0);
    EXPECT_LT(p.y(), 800.0);
  }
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
