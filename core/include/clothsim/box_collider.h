#pragma once
// An oriented box collider: a pure function of the mass's position and last position.
#include <cmath>

#include "clothsim/collision_response.h"
#include "clothsim/motion.h"

namespace clothsim {

struct Box {
  Vec3 center{0, 0, 0};               // m
  Vec3 half_extents{0.5, 0.5, 0.5};   // m, along the box's own axes, each > 0
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: the box axes in world space
  double friction = 0.0;              // 0 (none) .. 1 (sticks)
  Motion motion;                      // about `center` (motion.h)
};

// Rotation from angles in degrees about x, then y, then z (world axes):
// R = Rz * Ry * Rx, so a point is turned about x first.
inline Eigen::Matrix3d rotation_from_degrees(const Vec3& degrees) {
  constexpr double to_rad = 3.14159265358979323846 / 180.0;
  return (Eigen::AngleAxisd(degrees.z() * to_rad, Vec3::UnitZ()) *
          Eigen::AngleAxisd(degrees.y() * to_rad, Vec3::UnitY()) *
          Eigen::AngleAxisd(degrees.x() * to_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

// A mass inside (or on) the box goes to the closest point of its surface: in
// box coordinates, the face whose plane is nearest (smallest h_k - |p_k|), the
// mass projected onto it; the outward normal is that face's. Then the shared
// response (collision_response.h) with SURFACE_OFFSET along that normal.
inline Vec3 collide_box(const Box& box, const Vec3& position, const Vec3& last_position, Friction friction) {
  const Vec3 local = box.rotation.transpose() * (position - box.center);
  int axis = -1;
  double least = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double gap = box.half_extents[k] - std::abs(local[k]);  // distance in from face k
    if (gap < 0.0) return position;                                // outside along k
    if (axis < 0 || gap < least) {
      axis = k;
      least = gap;
    }
  }
  // which of the two faces: the mass's side; exactly on the mid-plane, the side it came from
  double side = local[axis];
  if (side == 0.0) side = (box.rotation.transpose() * (last_position - box.center))[axis];
  const double sign = side < 0.0 ? -1.0 : 1.0;
  Vec3 surface_local = local;
  surface_local[axis] = sign * box.half_extents[axis];
  const Vec3 surface = box.center + box.rotation * surface_local;
  const Vec3 outward = sign * box.rotation.col(axis);
  return collision_response(last_position, surface, outward, friction);
}
inline Vec3 collide_box(const Box& box, const Vec3& position, const Vec3& last_position) {
  return collide_box(box, position, last_position, {box.friction});
}

}  // namespace clothsim
