#pragma once
// A capsule collider (the points within `radius` of the segment a-b): a pure
// function of the mass's position and last position. a == b is a sphere.
#include <algorithm>

#include "clothsim/collision_response.h"
#include "clothsim/motion.h"

namespace clothsim {

struct Capsule {
  Vec3 a{0, 0, 0}, b{1, 0, 0};  // m, the axis segment's ends
  double radius = 0.1;          // m, > 0
  double friction = 0.0;        // 0 (none) .. 1 (sticks)
  Motion motion;                // about the axis midpoint (motion.h)
};

// The point of segment a-b closest to p: a + t (b - a), t = (p - a).(b - a) / |b - a|^2 clamped to [0, 1].
inline Vec3 closest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

// A mass inside (or on) the capsule goes out along the ray from the closest
// axis point q through it: surface = q + r (p - q)/|p - q|, the outward normal
// that ray's direction; then the shared response with SURFACE_OFFSET. A mass
// exactly on the axis leaves the way it came, or perpendicular to the axis.
inline Vec3 collide_capsule(const Capsule& capsule, const Vec3& position, const Vec3& last_position,
                            Friction friction) {
  const Vec3 q = closest_on_segment(capsule.a, capsule.b, position);
  Vec3 dir = position - q;
  const double dist2 = dir.squaredNorm();
  if (dist2 > capsule.radius * capsule.radius) return position;
  if (dist2 == 0.0) {
    const Vec3 axis = capsule.b - capsule.a;
    dir = last_position - q;
    if (axis.squaredNorm() > 0.0) dir -= dir.dot(axis) / axis.squaredNorm() * axis;  // across the axis
    if (dir.squaredNorm() == 0.0) dir = axis.squaredNorm() > 0.0 ? axis.unitOrthogonal() : Vec3(0, 1, 0);
  }
  const Vec3 outward = dir.normalized();
  return collision_response(last_position, q + capsule.radius * outward, outward, friction);
}
inline Vec3 collide_capsule(const Capsule& capsule, const Vec3& position, const Vec3& last_position) {
  return collide_capsule(capsule, position, last_position, {capsule.friction});
}

}  // namespace clothsim
