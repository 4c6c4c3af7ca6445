#pragma once
// The measure of a cloth passing through itself: how many times, during the
// last step, a mass went through a triangle of its own cloth.
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"

namespace clothsim {

// Pairs (mass v, triangle t), v not a corner of t, where v is strictly on one
// side of t's plane at state.last_position and strictly on the other at
// state.position, and projects inside t (closed: on an edge counts) both
// times. After a step, last_position is the previous step's end, so this is
// the step's crossings. Independent of the stepper's own tests; allocates.
int count_crossings(const ClothModel& model, const ClothState& state);

// Mesh edges (each once, from the intact triangles) that pass through an
// intact triangle of the same cloth they share no corner with: the cloth
// through itself at this instant, whatever the path that led there.
// Strict: an edge that only touches a triangle, or lies in its plane, does
// not count. Independent of the steppers; allocates.
int count_edges_through_triangles(const ClothModel& model, const ClothState& state);
// The mesh edges of the intact triangles, each once.
int count_mesh_edges(const ClothModel& model, const ClothState& state);

// Whether segment pq passes through the triangle abc: p and q strictly on
// either side of its plane, and the line strictly inside its three edges.
bool segment_through_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

// Whether p's projection onto the plane of (a, b, c) lies in the closed
// triangle; false for a degenerate triangle.
bool projects_inside(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace clothsim
