#pragma once
// An orbit camera: it looks at `target` from `distance` away, at an azimuth
// around the world y axis and an elevation above the xz plane. Pure maths, no GL.
#include <Eigen/Core>

#include "clothsim/vec3.h"

namespace clothsim {

using Mat4 = Eigen::Matrix4d;

// The usual look-at view matrix: rows right, up, -forward (an orthonormal
// frame), then the eye moved to the origin.
Mat4 look_at_matrix(const Vec3& eye, const Vec3& forward, const Vec3& right, const Vec3& up);

struct CameraLimits {
  double min_distance = 0.1;   // m
  double max_distance = 20.0;  // m
  // Elevation stays this far from straight up or down, so "up" stays defined.
  static constexpr double pole_margin = 0.01;  // rad
};

class OrbitCamera {
 public:
  static constexpr double vertical_fov = 35.0 * 3.14159265358979323846 / 180.0;  // rad, as the original
  static constexpr double start_azimuth = 0.3;     // rad, a little to the side
  static constexpr double start_elevation = 0.35;  // rad, a little from above

  // Frames the box [low, high] (framing_box(): the cloth and the ground it
  // falls towards): target at its centre, from the start direction far enough
  // that every corner lies within 90% of the view's half height (and half
  // width, for a window at least as wide as high), and no nearer than the
  // original's start (1.8 cloth sizes; its centroid at half height cropped a
  // cloth draped over a sphere); zoom limits 0.09 .. 18 cloth sizes, as the
  // original's.
  void frame(const Vec3& low, const Vec3& high, double cloth_size);
  // Back to the framing of the last frame() call (SPACE).
  void reset();

  // Radians; the elevation is clamped short of the poles, the azimuth wrapped to (-pi, pi].
  void rotate(double d_azimuth, double d_elevation);
  // Moves the target within the view plane by (right, up) metres.
  void pan(double right, double up);
  // Multiplies the distance by 0.9^steps (positive steps zoom in), within the limits.
  void zoom(double steps);

  // Mouse helpers: a drag across the whole window turns by pi; a pan drag
  // moves the target as far as the point under the cursor moves on screen.
  void rotate_by_pixels(double dx, double dy, int window_width, int window_height);
  void pan_by_pixels(double dx, double dy, int window_height);

  Vec3 target() const { return target_; }
  double distance() const { return distance_; }
  double azimuth() const { return azimuth_; }
  double elevation() const { return elevation_; }
  const CameraLimits& limits() const { return limits_; }
  void set_limits(const CameraLimits& limits);

  Vec3 position() const;
  Vec3 forward() const;  // unit, from the eye to the target
  Vec3 right() const;    // unit, screen right
  Vec3 up() const;       // unit, screen up
  Mat4 view_matrix() const;
  Mat4 projection_matrix(double aspect) const;  // OpenGL clip space, near/far from the distance

 private:
  Vec3 target_{0, 0, 0};
  double distance_ = 2.0;
  double azimuth_ = start_azimuth;
  double elevation_ = start_elevation;
  CameraLimits limits_;
  // The framing reset() returns to.
  Vec3 home_target_{0, 0, 0};
  double home_distance_ = 2.0;
};

}  // namespace clothsim
