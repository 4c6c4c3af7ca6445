#pragma once
// Vector types of the library: double precision throughout (see docs/design.md,
// "Precision": at dt = 1/2700 s gravity moves a mass 1.3e-6 m per step, about
// ten float32 spacings near 1 m).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace clothsim {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

}  // namespace clothsim
