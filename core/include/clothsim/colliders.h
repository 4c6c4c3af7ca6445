#pragma once
// Static collision shapes (Part 3). Each shape's response is a pure function
// of the mass's position and last position; the step applies them in turn.
#include <vector>

#include "clothsim/box_collider.h"
#include "clothsim/capsule_collider.h"
#include "clothsim/collision_response.h"
#include "clothsim/mesh_collider.h"
#include "clothsim/vec3.h"

namespace clothsim {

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
  std::vector<Box> boxes;
  std::vector<Capsule> capsules;
  std::vector<MeshCollider> meshes;
  bool empty() const {
    return spheres.empty() && planes.empty() && boxes.empty() && capsules.empty() && meshes.empty();
  }
};

// A mass at `position` that came from `last_position` this step. When it is
// inside (or on) the sphere, it is bumped to the tangent point: the surface
// point on the ray from the origin through `position`; the new position is
// last_position + (1 - friction) * (tangent - last_position).
inline Vec3 collide_sphere(const Sphere& sphere, const Vec3& position, const Vec3& last_position) {
  const Vec3 from_origin = position - sphere.origin;
  const double dist2 = from_origin.squaredNorm();
  if (dist2 > sphere.radius * sphere.radius) return position;
  // The ray from the origin through the mass; a mass exactly at the origin
  // has none, so it goes back out the way it came (or straight up).
  Vec3 dir = from_origin;
  if (dist2 == 0.0) dir = last_position - sphere.origin;
  if (dir.squaredNorm() == 0.0) dir = Vec3(0, 1, 0);
  const Vec3 tangent = sphere.origin + sphere.radius * dir.normalized();
  return last_position + (1.0 - sphere.friction) * (tangent - last_position);
}

// When the mass crossed the plane this step, it goes back to the side it came
// from: target = tangent point (its projection on the plane) + SURFACE_OFFSET
// along that side's normal; new = last + (1 - friction) * (target - last).
inline Vec3 collide_plane(const Plane& plane, const Vec3& position, const Vec3& last_position) {
  const double side_now = (position - plane.point).dot(plane.normal);
  const double side_before = (last_position - plane.point).dot(plane.normal);
  // A mass exactly on the plane counts as on the normal's side.
  const bool was_above = side_before >= 0.0;
  if (was_above == (side_now >= 0.0)) return position;
  const Vec3 tangent = position - side_now * plane.normal;
  const Vec3 target = tangent + (was_above ? surface_offset : -surface_offset) * plane.normal;
  return last_position + (1.0 - plane.friction) * (target - last_position);
}

// Applies every shape, in the order spheres, planes, boxes, capsules, meshes.
inline Vec3 collide_all(const Colliders& colliders, Vec3 position, const Vec3& last_position) {
  for (const Sphere& s : colliders.spheres) position = collide_sphere(s, position, last_position);
  for (const Plane& p : colliders.planes) position = collide_plane(p, position, last_position);
  for (const Box& b : colliders.boxes) position = collide_box(b, position, last_position);
  for (const Capsule& c : colliders.capsules) position = collide_capsule(c, position, last_position);
  for (const MeshCollider& m : colliders.meshes) position = collide_mesh(m, position, last_position);
  return position;
}

}  // namespace clothsim
