#pragma once
// Static collision shapes (Part 3). Each shape's response is a pure function
// of the mass's position and last position; the step applies them in turn.
#include <vector>

#include "clothsim/vec3.h"

namespace clothsim {

inline constexpr double surface_offset = 1e-4;  // m, SURFACE_OFFSET of the assignment

struct Sphere {
  Vec3 origin{0, 0, 0};
  double radius = 1.0;    // m
  double friction = 0.0;  // 0 (none) .. 1 (sticks)
};

struct Plane {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 1, 0};   // unit length (the loader normalises it)
  double friction = 0.0;
};

struct Colliders {
  std::vector<Sphere> spheres;
  std::vector<Plane> planes;
  bool empty() const { return spheres.empty() && planes.empty(); }
};

// A mass at `position` that came from `last_position` this step. When it is
// inside (or on) the sphere, it is bumped to the tangent point: the surface
// point on the ray from the origin through `position`; the new position is
// last_position + (1 - friction) * (tangent - last_position).
Vec3 collide_sphere(const Sphere& sphere, const Vec3& position, const Vec3& last_position);

// When the mass crossed the plane this step, it goes back to the side it came
// from: target = tangent point (its projection on the plane) + SURFACE_OFFSET
// along that side's normal; new = last + (1 - friction) * (target - last).
Vec3 collide_plane(const Plane& plane, const Vec3& position, const Vec3& last_position);

// Applies every shape, in the order spheres then planes.
Vec3 collide_all(const Colliders& colliders, Vec3 position, const Vec3& last_position);

}  // namespace clothsim
