#pragma once
// Collision shapes (Part 3). Each shape's response is a pure function of the
// mass's position and last position; the step applies them in turn. A shape
// with a Motion moves (motion.h): the response then runs in its moving frame.
#include <vector>

#include "clothsim/box_collider.h"
#include "clothsim/capsule_collider.h"
#include "clothsim/collision_response.h"
#include "clothsim/mesh_collider.h"
#include "clothsim/motion.h"
#include "clothsim/vec3.h"

namespace clothsim {

struct Sphere {
  Vec3 origin{0, 0, 0};
  double radius = 1.0;    // m
  double friction = 0.0;  // 0 (none) .. 1 (sticks)
  Motion motion;          // about `origin`
};

struct Plane {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 1, 0};   // unit length (the loader normalises it)
  double friction = 0.0;
  Motion motion;          // about `point`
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

// Each shape's static response by one name, for the generic code below.
inline Vec3 collide_shape(const Sphere& s, const Vec3& p, const Vec3& last) { return collide_sphere(s, p, last); }
inline Vec3 collide_shape(const Plane& s, const Vec3& p, const Vec3& last) { return collide_plane(s, p, last); }
inline Vec3 collide_shape(const Box& s, const Vec3& p, const Vec3& last) { return collide_box(s, p, last); }
inline Vec3 collide_shape(const Capsule& s, const Vec3& p, const Vec3& last) { return collide_capsule(s, p, last); }
inline Vec3 collide_shape(const MeshCollider& s, const Vec3& p, const Vec3& last) { return collide_mesh(s, p, last); }

// The point each shape's spin turns about (and the one the viewer drags).
inline Vec3 motion_centre(const Sphere& s) { return s.origin; }
inline Vec3 motion_centre(const Plane& s) { return s.point; }
inline Vec3 motion_centre(const Box& s) { return s.center; }
inline Vec3 motion_centre(const Capsule& s) { return 0.5 * (s.a + s.b); }
inline Vec3 motion_centre(const MeshCollider& s) { return 0.5 * (s.bvh.bounds().lo + s.bvh.bounds().hi); }

// The shape's poses over the step [t0, t1].
template <class Shape>
StepPoses step_poses(const Shape& shape, double t0, double t1) {
  return step_poses(shape.motion, motion_centre(shape), t0, t1);
}

// One shape's response over the step whose poses are `poses` (moving frame when it moves).
template <class Shape>
Vec3 collide_posed(const Shape& shape, const StepPoses& poses, const Vec3& position, const Vec3& last_position) {
  return collide_in_motion(poses, position, last_position,
                           [&](const Vec3& p, const Vec3& last) { return collide_shape(shape, p, last); });
}

// Calls visit(shape) for every shape, in the order spheres, planes, boxes, capsules, meshes.
template <class Visit>
void for_each_collider(const Colliders& colliders, Visit&& visit) {
  for (const Sphere& s : colliders.spheres) visit(s);
  for (const Plane& p : colliders.planes) visit(p);
  for (const Box& b : colliders.boxes) visit(b);
  for (const Capsule& c : colliders.capsules) visit(c);
  for (const MeshCollider& m : colliders.meshes) visit(m);
}

// Applies every shape in that order to a mass stepping over [t0, t1] (moving
// shapes at their poses then; static ones ignore the times).
inline Vec3 collide_all(const Colliders& colliders, Vec3 position, const Vec3& last_position, double t0 = 0.0,
                        double t1 = 0.0) {
  for_each_collider(colliders, [&](const auto& shape) {
    position = collide_posed(shape, step_poses(shape, t0, t1), position, last_position);
  });
  return position;
}

}  // namespace clothsim
