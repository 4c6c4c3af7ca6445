#include "clothsim/motion.h"

#include <algorithm>
#include <cmath>

namespace clothsim {
namespace {
constexpr double two_pi = 2.0 * 3.14159265358979323846;
}

bool Motion::moves() const {
  return velocity != Vec3::Zero() || oscillation_amplitude != Vec3::Zero() || circle_radius != 0.0 ||
         spin_rate != 0.0 || ramp_from != Vec3::Zero() || ramp_to != Vec3::Zero();
}

Vec3 circle_start_direction(const Vec3& axis) {
  const Vec3 x = Vec3::UnitX();
  const Vec3 u = x - x.dot(axis) * axis;
  // within about 0.06 degrees of the x axis, use z (still perpendicular to axis)
  if (u.norm() < 1e-3) return (Vec3::UnitZ() - Vec3::UnitZ().dot(axis) * axis).normalized();
  return u.normalized();
}

Vec3 Motion::offset(double t) const {
  Vec3 d = velocity * t;
  if (oscillation_amplitude != Vec3::Zero())
    d += oscillation_amplitude * std::sin(two_pi * t / oscillation_period + oscillation_phase);
  if (circle_radius != 0.0) {
    const Vec3 u = circle_start_direction(circle_axis);
    const double angle = two_pi * t / circle_period;
    d += circle_radius * (std::cos(angle) * u + std::sin(angle) * circle_axis.cross(u));
  }
  if (ramp_from != Vec3::Zero() || ramp_to != Vec3::Zero()) d += ramp_offset(t);
  return d;
}

Vec3 Motion::ramp_offset(double t) const {
  const double s = ramp_end > ramp_start ? std::clamp((t - ramp_start) / (ramp_end - ramp_start), 0.0, 1.0)
                                         : (t >= ramp_end ? 1.0 : 0.0);
  return ramp_from + s * (ramp_to - ramp_from);
}

Eigen::Matrix3d Motion::rotation(double t) const {
  if (spin_rate == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(spin_rate * t, spin_axis).toRotationMatrix();
}

RigidPose Motion::pose(const Vec3& centre, double t) const {
  // x -> R (x - c) + c + d = R x + (c + d - R c)
  RigidPose p;
  p.rotation = rotation(t);
  p.translation = centre + offset(t) - p.rotation * centre;
  return p;
}

StepPoses step_poses(const Motion& motion, const Vec3& centre, double t0, double t1) {
  StepPoses poses;
  poses.moving = motion.moves();
  if (!poses.moving) return poses;
  poses.start = motion.pose(centre, t0);
  poses.end = motion.pose(centre, t1);
  return poses;
}

}  // namespace clothsim
