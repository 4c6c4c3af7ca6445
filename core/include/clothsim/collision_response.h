#pragma once
// The response every collider shares (Part 3 of the assignment): a mass found
// inside a shape goes to a target just outside its surface, and friction
// keeps it back toward where it was: new = last + (1 - friction) * (target - last).
#include "clothsim/vec3.h"

namespace clothsim {

inline constexpr double surface_offset = 1e-4;  // m, SURFACE_OFFSET of the assignment

// How a response keeps a mass back toward where it was: `share` of its way
// to the target taken away. The verlet solver's (the assignment's) takes it
// of the whole way; the xpbd solver's of the way along the surface only,
// the mass going out of the shape in full (a position projection), with
// the share converted to its substep (SimParams::friction_per_step).
struct Friction {
  double share = 0.0;
  bool along_surface_only = false;
};

// From last_position toward target, `outward` the unit outward normal there.
inline Vec3 friction_response(const Vec3& last_position, const Vec3& target, const Vec3& outward,
                              Friction friction) {
  if (!friction.along_surface_only) return last_position + (1.0 - friction.share) * (target - last_position);
  const Vec3 way = target - last_position, out = way.dot(outward) * outward;
  return last_position + out + (1.0 - friction.share) * (way - out);
}

// `surface` is the closest surface point (the tangent point), `outward` the unit
// outward normal there; the target is surface + surface_offset * outward.
inline Vec3 collision_response(const Vec3& last_position, const Vec3& surface, const Vec3& outward,
                               Friction friction) {
  const Vec3 target = surface + surface_offset * outward;
  return friction_response(last_position, target, outward, friction);
}

}  // namespace clothsim
