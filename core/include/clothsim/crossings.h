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

// Whether p's projection onto the plane of (a, b, c) lies in the closed
// triangle; false for a degenerate triangle.
bool projects_inside(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace clothsim
