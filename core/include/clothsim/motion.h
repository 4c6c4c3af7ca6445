#pragma once
// Moving colliders (docs/motion.md). A collider's pose at time t is a pure
// function of its base pose (as the scene places it), its Motion and t: a
// rigid transform x -> R(t) (x - c) + c + d(t) about the collider's centre c.
// The collision stage works in the collider's own (base) frame, so the shapes'
// static responses need no change and a mass in contact is carried along.
#include <Eigen/Geometry>

#include "clothsim/vec3.h"

namespace clothsim {

// x -> rotation * x + translation.
struct RigidPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation{0, 0, 0};
  Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
  Vec3 apply_inverse(const Vec3& x) const { return rotation.transpose() * (x - translation); }
};

struct Motion {
  Vec3 velocity{0, 0, 0};  // m/s, a steady drift: d = velocity t
  // d += amplitude sin(2 pi t / period + phase)
  Vec3 oscillation_amplitude{0, 0, 0};  // m
  double oscillation_period = 1.0;      // s, > 0
  double oscillation_phase = 0.0;       // rad
  // d += radius (cos(w t) u + sin(w t) axis x u), w = 2 pi / period: the
  // centre goes round the base position, counter-clockwise about `axis`
  // (u: circle_start_direction(axis)), starting at base + radius u.
  double circle_radius = 0.0;  // m
  double circle_period = 1.0;  // s, > 0
  Vec3 circle_axis{0, 1, 0};   // unit
  // R(t) = rotation by spin_rate t about spin_axis through the centre
  Vec3 spin_axis{0, 1, 0};  // unit
  double spin_rate = 0.0;   // rad/s, counter-clockwise about spin_axis
  // d += an offset ramping linearly from ramp_from at ramp_start to ramp_to at
  // ramp_end (then held): the viewer's mouse drag, which gives the collider
  // the drag's velocity over the frame. Not a scene key.
  Vec3 ramp_from{0, 0, 0}, ramp_to{0, 0, 0};
  double ramp_start = 0.0, ramp_end = 0.0;  // s

  // False when every term is zero: the collider is static and collides exactly as without motion.
  bool moves() const;
  // d(t), the offset of the centre.
  Vec3 offset(double t) const;
  // The ramp's part of d(t).
  Vec3 ramp_offset(double t) const;
  // R(t).
  Eigen::Matrix3d rotation(double t) const;
  // The rigid transform from the base pose to the pose at t, about `centre`.
  RigidPose pose(const Vec3& centre, double t) const;
};

// u of the circle: the world x axis made perpendicular to `axis` (the z axis
// when `axis` is along x), unit length.
Vec3 circle_start_direction(const Vec3& axis);

// What one step [t0, t1] needs of a collider's motion: the mass's last
// position goes into the base frame with the pose at t0, its position with
// the pose at t1, and the response comes back with the pose at t1.
struct StepPoses {
  bool moving = false;
  RigidPose start, end;
};
StepPoses step_poses(const Motion& motion, const Vec3& centre, double t0, double t1);

// Collides a mass with a (possibly moving) shape in the shape's base frame:
// `collide(position, last_position)` is its static response there. A static
// shape calls it directly; a moving one sees the position at the end pose
// and the last position at the start pose, which in world terms is the
// response to the shape at its end pose with the last position carried by
// its motion over the step, last' = end(start^-1(last)):
// new = last' + (1 - f)(target - last'). Used for meshes (colliders.h
// moves the other shapes to their pose instead, which is cheaper).
template <class Collide>
Vec3 collide_in_motion(const StepPoses& poses, const Vec3& position, const Vec3& last_position,
                       Collide&& collide) {
  if (!poses.moving) return collide(position, last_position);
  const Vec3 body = poses.end.apply_inverse(position);
  const Vec3 result = collide(body, poses.start.apply_inverse(last_position));
  // untouched: keep the position exactly (the round trip would round it)
  if (result == body) return position;
  return poses.end.apply(result);
}

}  // namespace clothsim
