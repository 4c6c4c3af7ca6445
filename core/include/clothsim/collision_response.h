#pragma once
// The response every collider shares (Part 3 of the assignment): a mass found
// inside a shape goes to a target just outside its surface, and friction
// keeps it back toward where it was: new = last + (1 - friction) * (target - last).
#include "clothsim/vec3.h"

namespace clothsim {

inline constexpr double surface_offset = 1e-4;  // m, SURFACE_OFFSET of the assignment

// `surface` is the closest surface point (the tangent point), `outward` the unit
// outward normal there; the target is surface + surface_offset * outward.
inline Vec3 collision_response(const Vec3& last_position, const Vec3& surface, const Vec3& outward,
                               double friction) {
  const Vec3 target = surface + surface_offset * outward;
  return last_position + (1.0 - friction) * (target - last_position);
}

}  // namespace clothsim
