#pragma once
// Vertex-triangle geometry of the robust self-collision mode
// (docs/self-collision.md): closest point, swept (continuous) test, the
// contact that keeps a vertex a gap away from a triangle on the side it came
// from, and how that contact moves the four masses. Pure functions.
#include <array>
#include <optional>

#include "clothsim/vec3.h"

namespace clothsim {

// A vertex and a triangle (a, b, c) at one instant.
struct VertexTriangle {
  Vec3 p, a, b, c;
};

// The point of triangle (a, b, c) nearest to p: point = weights[0] a +
// weights[1] b + weights[2] c. interior: p projects strictly inside the
// triangle (the nearest point is not on an edge or a corner).
struct TrianglePoint {
  Vec3 point;
  Vec3 weights;
  bool interior = false;
};
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// The vertex passing through the triangle's interior while all four points
// move linearly from `start` to `end`: the earliest time in [0, 1] at which it
// is in the triangle's plane and inside it (the cubic coplanarity equation,
// solved by bisection on its monotone pieces), with the weights there.
struct SweptHit {
  double time = 0.0;
  Vec3 weights;
};
std::optional<SweptHit> vertex_triangle_sweep(const VertexTriangle& start, const VertexTriangle& end);

// What keeps the end-of-step vertex `gap` from the triangle: move the vertex
// along +normal and the triangle's point weights . (a, b, c) along -normal
// until their distance along normal has grown by `depth`.
struct TriangleContact {
  Vec3 normal;   // unit, the triangle's end normal turned toward the side the vertex started on
  Vec3 weights;  // of the triangle point the vertex meets
  double depth = 0.0;  // m
};

// The contact for a vertex and a triangle from the start to the end of a step,
// or none. The side is the one the vertex was on at the start. A vertex that
// ends over the triangle (interior projection) closer than the target
// distance, or that changed side through the interior (vertex_triangle_sweep),
// is pushed to the target: `gap` when it came from outside the gap, else its
// start distance plus `ease` of the rest of the way to `gap` (a vertex already
// inside the gap is eased out, never thrown out in one step).
std::optional<TriangleContact> vertex_triangle_contact(const VertexTriangle& start, const VertexTriangle& end,
                                                       double gap, double ease);

// Moves that satisfy a contact exactly (a linear constraint, solved once):
// with inverse masses (1 free, 0 pinned), lambda = depth / (m_p + sum m_i w_i^2),
// the vertex moves m_p lambda n and triangle corner i moves -m_i w_i lambda n.
// All zero when nothing can move.
struct ContactMoves {
  Vec3 vertex = Vec3::Zero();
  std::array<Vec3, 3> corner{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};
ContactMoves resolve_contact(const TriangleContact& contact, double vertex_inverse_mass,
                             const std::array<double, 3>& corner_inverse_mass);

}  // namespace clothsim
