#include "clothsim_viewer/light_view.h"

#include <cmath>

namespace clothsim {

Mat4 light_view_projection(const Vec3& light_position, const Vec3& centre, double radius) {
  Vec3 forward = centre - light_position;
  forward = forward.norm() > 0 ? Vec3(forward.normalized()) : Vec3(0, -1, 0);
  // any up that is not parallel to the light's direction
  const Vec3 helper = std::abs(forward.y()) < 0.99 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 right = forward.cross(helper).normalized();
  const Vec3 up = right.cross(forward);
  // the eye sits on the light's side, 2 radii from the centre: the box spans radius .. 3 radius
  const Vec3 eye = centre - 2.0 * radius * forward;
  const Mat4 view = look_at_matrix(eye, forward, right, up);
  const double near = radius, far = 3.0 * radius;
  Mat4 ortho = Mat4::Identity();
  ortho(0, 0) = 1.0 / radius;
  ortho(1, 1) = 1.0 / radius;
  ortho(2, 2) = -2.0 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  return ortho * view;
}

Mat4 clip_to_texture() {
  Mat4 m = Mat4::Identity() * 0.5;
  m(3, 3) = 1.0;
  m(0, 3) = m(1, 3) = m(2, 3) = 0.5;
  return m;
}

}  // namespace clothsim
