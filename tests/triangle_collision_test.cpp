// The vertex-triangle geometry of the robust mode against hand computation.
#include <gtest/gtest.h>

#include "clothsim/triangle_collision.h"

namespace clothsim {
namespace {

// The unit right triangle in z = 0: a at the origin, b on x, c on y.
const Vec3 A(0, 0, 0), B(1, 0, 0), C(0, 1, 0);

void expect_near(const Vec3& got, const Vec3& want, double tol = 1e-15) {
  EXPECT_NEAR((got - want).norm(), 0.0, tol) << got.transpose() << " vs " << want.transpose();
}

TEST(ClosestPointOnTriangle, FaceEdgeAndCornerRegions) {
  // over the face: straight down, weights (1 - x - y, x, y)
  TrianglePoint q = closest_point_on_triangle({0.2, 0.3, 0.5}, A, B, C);
  EXPECT_TRUE(q.interior);
  expect_near(q.point, {0.2, 0.3, 0});
  expect_near(q.weights, {0.5, 0.2, 0.3});
  // beside edge ab: its midpoint
  q = closest_point_on_triangle({0.5, -0.5, 0.1}, A, B, C);
  EXPECT_FALSE(q.interior);
  expect_near(q.point, {0.5, 0, 0});
  expect_near(q.weights, {0.5, 0.5, 0});
  // beyond the hypotenuse bc: its midpoint
  q = closest_point_on_triangle({1, 1, 0}, A, B, C);
  EXPECT_FALSE(q.interior);
  expect_near(q.weights, {0, 0.5, 0.5});
  // behind corner a
  q = closest_point_on_triangle({-1, -2, 3}, A, B, C);
  EXPECT_FALSE(q.interior);
  EXPECT_EQ(q.point, A);
  EXPECT_EQ(q.weights, Vec3(1, 0, 0));
}

TEST(VertexTriangleSweep, VertexThroughAStillTriangle) {
  // from z = 1 to z = -1 at (0.2, 0.2): in the plane half way
  const std::optional<SweptHit> hit = vertex_triangle_sweep({{0.2, 0.2, 1}, A, B, C}, {{0.2, 0.2, -1}, A, B, C});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->time, 0.5, 1e-14);
  expect_near(hit->weights, {0.6, 0.2, 0.2}, 1e-13);
}

TEST(VertexTriangleSweep, TriangleRisingThroughAStillVertex) {
  // the triangle moves from z = 0 to z = 1; the vertex waits at z = 0.75
  const Vec3 up(0, 0, 1), p(0.25, 0.25, 0.75);
  const std::optional<SweptHit> hit = vertex_triangle_sweep({p, A, B, C}, {p, A + up, B + up, C + up});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->time, 0.75, 1e-14);
  expect_near(hit->weights, {0.5, 0.25, 0.25}, 1e-13);
}

TEST(VertexTriangleSweep, TriangleSwingingAboutAnEdge) {
  // c swings from z = -1 to z = 1 about edge ab (a quadratic in t): the plane
  // z = y (2t - 1) holds (0.2, 0.5, 0) at t = 1/2, when c is back at (0, 1, 0)
  const Vec3 p(0.2, 0.5, 0);
  const std::optional<SweptHit> hit = vertex_triangle_sweep({p, A, B, {0, 1, -1}}, {p, A, B, {0, 1, 1}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->time, 0.5, 1e-14);
  expect_near(hit->weights, {0.3, 0.2, 0.5}, 1e-13);
}

TEST(VertexTriangleSweep, MissesBesideTheTriangleAndWithoutCrossing) {
  // through the plane outside the triangle
  EXPECT_FALSE(vertex_triangle_sweep({{0.8, 0.8, 1}, A, B, C}, {{0.8, 0.8, -1}, A, B, C}));
  // approaching but stopping short of the plane
  EXPECT_FALSE(vertex_triangle_sweep({{0.2, 0.2, 1}, A, B, C}, {{0.2, 0.2, 0.1}, A, B, C}));
  // in the plane all along: no crossing time exists
  EXPECT_FALSE(vertex_triangle_sweep({{0.2, 0.2, 0}, A, B, C}, {{0.3, 0.2, 0}, A, B, C}));
}

// gap 0.01 m, ease 0.1, the triangle still
std::optional<TriangleContact> contact(const Vec3& p0, const Vec3& p1) {
  return vertex_triangle_contact({p0, A, B, C}, {p1, A, B, C}, 0.01, 0.1);
}

TEST(VertexTriangleContact, ApproachFromOutsideTheGapStopsAtTheGap) {
  const auto c = contact({0.2, 0.3, 0.05}, {0.2, 0.3, 0.004});
  ASSERT_TRUE(c);
  expect_near(c->normal, {0, 0, 1});
  expect_near(c->weights, {0.5, 0.2, 0.3});
  EXPECT_NEAR(c->depth, 0.01 - 0.004, 1e-15);
}

TEST(VertexTriangleContact, CrossingIsUndoneOnTheSideItCameFrom) {
  auto c = contact({0.2, 0.3, 0.02}, {0.2, 0.3, -0.003});  // from above, through
  ASSERT_TRUE(c);
  expect_near(c->normal, {0, 0, 1});
  EXPECT_NEAR(c->depth, 0.013, 1e-15);
  c = contact({0.2, 0.3, -0.02}, {0.2, 0.3, 0.003});  // from below, through
  ASSERT_TRUE(c);
  expect_near(c->normal, {0, 0, -1});
  EXPECT_NEAR(c->depth, 0.013, 1e-15);
}

TEST(VertexTriangleContact, FastCrossingEndingBesideTheTriangleIsFoundBySweeping) {
  // enters at (0.5, 0.2) half way down, ends beyond edge ab at y = -0.1:
  // pushed back up where it went through, weights (0.3, 0.5, 0.2)
  const auto c = contact({0.5, 0.5, 0.02}, {0.5, -0.1, -0.02});
  ASSERT_TRUE(c);
  expect_near(c->normal, {0, 0, 1});
  expect_near(c->weights, {0.3, 0.5, 0.2}, 1e-12);
  EXPECT_NEAR(c->depth, 0.01 + 0.02, 1e-15);
}

TEST(VertexTriangleContact, InsideTheGapAlreadyIsEasedOut) {
  // started 4 mm over it: target 4 mm + 0.1 of the 6 mm left
  const auto c = contact({0.2, 0.3, 0.004}, {0.2, 0.3, 0.004});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.0006, 1e-15);
}

TEST(VertexTriangleContact, NoContact) {
  EXPECT_FALSE(contact({0.2, 0.3, 0.05}, {0.2, 0.3, 0.02}));    // further than the gap
  EXPECT_FALSE(contact({2.0, 2.0, 0.02}, {2.0, 2.0, 0.001}));   // beside the triangle
  // changed side round edge ac (x = 0): in the plane at x = -0.05, outside
  EXPECT_FALSE(contact({-0.1, 0.3, 0.001}, {0.05, 0.3, -0.002}));
  // a degenerate triangle has no side
  EXPECT_FALSE(vertex_triangle_contact({{0.2, 0.3, 0.05}, A, B, B}, {{0.2, 0.3, 0.0}, A, B, B}, 0.01, 0.1));
}

TEST(ResolveContact, BarycentricSplitRestoresTheDepthExactly) {
  const TriangleContact c{{0, 0, 1}, {0.5, 0.2, 0.3}, 0.006};
  // all free: lambda = 0.006 / (1 + 0.25 + 0.04 + 0.09)
  const double lambda = 0.006 / 1.38;
  ContactMoves m = resolve_contact(c, 1.0, {1.0, 1.0, 1.0});
  expect_near(m.vertex, {0, 0, lambda});
  expect_near(m.corner[0], {0, 0, -0.5 * lambda});
  expect_near(m.corner[1], {0, 0, -0.2 * lambda});
  expect_near(m.corner[2], {0, 0, -0.3 * lambda});
  // the vertex's height over the weighted triangle point grows by the depth
  const double grown = m.vertex.z() - (0.5 * m.corner[0].z() + 0.2 * m.corner[1].z() + 0.3 * m.corner[2].z());
  EXPECT_NEAR(grown, 0.006, 1e-17);
  // a pinned triangle: the vertex takes it all
  m = resolve_contact(c, 1.0, {0.0, 0.0, 0.0});
  expect_near(m.vertex, {0, 0, 0.006});
  EXPECT_EQ(m.corner[0], Vec3::Zero());
  // a pinned vertex and corner b: a and c move, lambda = 0.006 / (0.25 + 0.09)
  m = resolve_contact(c, 0.0, {1.0, 0.0, 1.0});
  EXPECT_EQ(m.vertex, Vec3::Zero());
  EXPECT_EQ(m.corner[1], Vec3::Zero());
  expect_near(m.corner[0], {0, 0, -0.5 * 0.006 / 0.34});
  expect_near(m.corner[2], {0, 0, -0.3 * 0.006 / 0.34});
  // nothing can move
  m = resolve_contact(c, 0.0, {0.0, 0.0, 0.0});
  EXPECT_EQ(m.vertex, Vec3::Zero());
}

}  // namespace
}  // namespace clothsim
