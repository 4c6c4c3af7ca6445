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

// Where the scene is framed in the window: the part right of `left`, the
// whole height (the settings panel covers the rest). Window pixels.
struct ViewArea {
  double width = 1, height = 1;  // the whole window
  double left = 0;               // the free part's left edge, 0 <= left < width
  double free_width() const { return width - left; }
  double aspect() const { return height > 0 ? width / height : 1.0; }
  double free_aspect() const { return height > 0 ? free_width() / height : 1.0; }
  // The free part's centre in normalised device x (-1 .. 1): where the view axis is drawn.
  double centre_ndc_x() const { return width > 0 ? left / width : 0.0; }
  bool operator==(const ViewArea&) const = default;
};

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
  // falls towards) in `area`'s free part: target at its centre, from the start
  // direction far enough that every corner lies within 90% of the free part's
  // half height and half width, and no nearer than the original's start (1.8
  // cloth sizes; its centroid at half height cropped a cloth draped over a
  // sphere); zoom limits 0.09 .. 18 cloth sizes, as the original's. The view
  // axis is then drawn at the free part's centre (projection_matrix).
  void frame(const Vec3& low, const Vec3& high, double cloth_size, const ViewArea& area = {});
  // The free part changed (a resize, the panel shown or hidden): the framing
  // of the last frame() is redone for `area`, and the camera goes there if it
  // was still at the old framing (the user had not moved it).
  void set_view_area(const ViewArea& area);
  const ViewArea& view_area() const { return area_; }
  // Whether the camera is where the last framing put it.
  bool at_home() const;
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
  // OpenGL clip space, near/far from the distance; the view axis at normalised
  // device x `centre_ndc_x` (0: the window's centre).
  Mat4 projection_matrix(double aspect, double centre_ndc_x = 0.0) const;
  // For the whole window of the view area, the axis at its free part's centre.
  Mat4 projection_matrix() const { return projection_matrix(area_.aspect(), area_.centre_ndc_x()); }

 private:
  Vec3 target_{0, 0, 0};
  double distance_ = 2.0;
  double azimuth_ = start_azimuth;
  double elevation_ = start_elevation;
  CameraLimits limits_;
  void compute_home();
  // The framing reset() returns to, and what it was made from.
  Vec3 home_target_{0, 0, 0};
  double home_distance_ = 2.0;
  Vec3 framed_low_{0, 0, 0}, framed_high_{0, 0, 0};
  double framed_size_ = 1.0;
  ViewArea area_;
};

}  // namespace clothsim
