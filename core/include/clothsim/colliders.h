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
// last_position + (1 - friction) * (tangent - last_position) with the
// sphere's friction (the verlet solver's response), or as a given Friction
// says (collision_response.h: the xpbd solver's, along the surface only).
inline Vec3 collide_sphere(const Sphere& sphere, const Vec3& position, const Vec3& last_position,
                           Friction friction) {
  const Vec3 from_origin = position - sphere.origin;
  const double dist2 = from_origin.squaredNorm();
  if (dist2 > sphere.radius * sphere.radius) return position;
  // The ray from the origin through the mass; a mass exactly at the origin
  // has none, so it goes back out the way it came (or straight up).
  Vec3 dir = from_origin;
  if (dist2 == 0.0) dir = last_position - sphere.origin;
  if (dir.squaredNorm() == 0.0) dir = Vec3(0, 1, 0);
  const Vec3 outward = dir.normalized(), tangent = sphere.origin + sphere.radius * outward;
  return friction_response(last_position, tangent, outward, friction);
}
inline Vec3 collide_sphere(const Sphere& sphere, const Vec3& position, const Vec3& last_position) {
  return collide_sphere(sphere, position, last_position, {sphere.friction});
}

// When the mass crossed the plane this step, it goes back to the side it came
// from: target = tangent point (its projection on the plane) + SURFACE_OFFSET
// along that side's normal; new = last + (1 - friction) * (target - last).
inline Vec3 collide_plane(const Plane& plane, const Vec3& position, const Vec3& last_position,
                          Friction friction) {
  const double side_now = (position - plane.point).dot(plane.normal);
  const double side_before = (last_position - plane.point).dot(plane.normal);
  // A mass exactly on the plane counts as on the normal's side.
  const bool was_above = side_before >= 0.0;
  if (was_above == (side_now >= 0.0)) return position;
  const Vec3 tangent = position - side_now * plane.normal;
  const Vec3 outward = was_above ? plane.normal : Vec3(-plane.normal);
  return friction_response(last_position, tangent + surface_offset * outward, outward, friction);
}
inline Vec3 collide_plane(const Plane& plane, const Vec3& position, const Vec3& last_position) {
  return collide_plane(plane, position, last_position, {plane.friction});
}

// Each shape's static response by one name, for the generic code below,
// with a given friction.
inline Vec3 collide_shape(const Sphere& s, const Vec3& p, const Vec3& last, Friction friction) {
  return collide_sphere(s, p, last, friction);
}
inline Vec3 collide_shape(const Plane& s, const Vec3& p, const Vec3& last, Friction friction) {
  return collide_plane(s, p, last, friction);
}
inline Vec3 collide_shape(const Box& s, const Vec3& p, const Vec3& last, Friction friction) {
  return collide_box(s, p, last, friction);
}
inline Vec3 collide_shape(const Capsule& s, const Vec3& p, const Vec3& last, Friction friction) {
  return collide_capsule(s, p, last, friction);
}
inline Vec3 collide_shape(const MeshCollider& s, const Vec3& p, const Vec3& last, Friction friction) {
  return collide_mesh(s, p, last, friction);
}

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

// A shape moved by a rigid pose.
inline Sphere posed(Sphere s, const RigidPose& x) {
  s.origin = x.apply(s.origin);
  return s;
}
inline Plane posed(Plane s, const RigidPose& x) {
  s.point = x.apply(s.point);
  s.normal = x.rotation * s.normal;
  return s;
}
inline Box posed(Box s, const RigidPose& x) {
  s.center = x.apply(s.center);
  s.rotation = x.rotation * s.rotation;
  return s;
}
inline Capsule posed(Capsule s, const RigidPose& x) {
  s.a = x.apply(s.a);
  s.b = x.apply(s.b);
  return s;
}

// One shape made ready for the step [t0, t1], once per sweep. Static, it
// calls the shape's response as it is (bit for bit as before motion existed).
// Moving, the response runs in the collider's frame (docs/motion.md): the
// shape at its pose at t1, and the last position carried by the collider's
// motion over the step, last' = X_t1 X_t0^-1 last, so
// new = last' + (1 - friction) (target - last') and friction drags the mass along.
template <class Shape>
class ShapeInStep {
 public:
  ShapeInStep(const Shape& shape, double t0, double t1) : shape_(shape) {
    const StepPoses poses = step_poses(shape, t0, t1);
    moving_ = poses.moving;
    if (!moving_) return;
    carry_.rotation = poses.end.rotation * poses.start.rotation.transpose();
    carry_.translation = poses.end.translation - carry_.rotation * poses.start.translation;
    at_end_ = posed(shape, poses.end);
  }
  Vec3 collide(const Vec3& position, const Vec3& last_position, Friction friction) const {
    if (!moving_) return collide_shape(shape_, position, last_position, friction);
    return collide_shape(at_end_, position, carry_.apply(last_position), friction);
  }
  Vec3 collide(const Vec3& position, const Vec3& last_position) const {
    return collide(position, last_position, {shape_.friction});
  }

 private:
  const Shape& shape_;
  bool moving_ = false;
  RigidPose carry_;
  Shape at_end_;
};

// A mesh is not copied to its pose: the mass goes into its base frame instead
// (collide_in_motion), which is the same response.
template <>
class ShapeInStep<MeshCollider> {
 public:
  ShapeInStep(const MeshCollider& mesh, double t0, double t1) : mesh_(mesh), poses_(step_poses(mesh, t0, t1)) {}
  Vec3 collide(const Vec3& position, const Vec3& last_position, Friction friction) const {
    return collide_in_motion(poses_, position, last_position, [&](const Vec3& p, const Vec3& last) {
      return collide_mesh(mesh_, p, last, friction);
    });
  }
  Vec3 collide(const Vec3& position, const Vec3& last_position) const {
    return collide(position, last_position, {mesh_.friction});
  }

 private:
  const MeshCollider& mesh_;
  StepPoses poses_;
};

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
    position = ShapeInStep(shape, t0, t1).collide(position, last_position);
  });
  return position;
}

}  // namespace clothsim
