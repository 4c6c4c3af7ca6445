#include "clothsim_viewer/camera.h"

#include <algorithm>
#include <cmath>

namespace clothsim {
namespace {
constexpr double pi = 3.14159265358979323846;
}

void OrbitCamera::frame(const Vec3& low, const Vec3& high, double cloth_size, const ViewArea& area) {
  framed_low_ = low;
  framed_high_ = high;
  framed_size_ = cloth_size;
  area_ = area;
  compute_home();
  reset();
}

void OrbitCamera::set_view_area(const ViewArea& area) {
  if (area == area_) return;
  const bool home = at_home();
  area_ = area;
  compute_home();
  if (home) reset();
}

bool OrbitCamera::at_home() const {
  return target_ == home_target_ && distance_ == home_distance_ && azimuth_ == start_azimuth &&
         elevation_ == start_elevation;
}

void OrbitCamera::compute_home() {
  // the original: canonical distance 0.9 size, zoom 1/10 .. 20x canonical
  const Vec3 low = framed_low_, high = framed_high_;
  const double size = framed_size_ > 0 && std::isfinite(framed_size_) ? framed_size_ : 1.0;
  const double canonical = 0.9 * size;
  limits_.min_distance = canonical / 10.0;
  limits_.max_distance = canonical * 20.0;
  const bool finite = low.allFinite() && high.allFinite();
  home_target_ = finite ? Vec3(0.5 * (low + high)) : Vec3::Zero();
  home_distance_ = 2.0 * canonical;  // the original's start, the nearest we frame from
  if (finite) {
    // near enough that every corner of the box lies within 90% of the free
    // part's half height and half width, seen from the start direction: the
    // camera's axes are measured there, and the camera put back
    const OrbitCamera now = *this;
    reset();
    const double half_height = 0.9 * std::tan(vertical_fov / 2);
    const double half_width = half_height * std::max(area_.free_aspect(), 1e-3);
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
      const Vec3 rel = corner - home_target_;
      const double across =
          std::max(std::abs(rel.dot(right())) / half_width, std::abs(rel.dot(up())) / half_height);
      home_distance_ = std::max(home_distance_, across - rel.dot(forward()));
    }
    target_ = now.target_;
    distance_ = now.distance_;
    azimuth_ = now.azimuth_;
    elevation_ = now.elevation_;
    home_distance_ = std::clamp(home_distance_, limits_.min_distance, limits_.max_distance);
  }
}

void OrbitCamera::reset() {
  target_ = home_target_;
  distance_ = home_distance_;
  azimuth_ = start_azimuth;
  elevation_ = start_elevation;
}

void OrbitCamera::set_limits(const CameraLimits& limits) {
  limits_ = limits;
  distance_ = std::clamp(distance_, limits_.min_distance, limits_.max_distance);
}

void OrbitCamera::rotate(double d_azimuth, double d_elevation) {
  azimuth_ = std::remainder(azimuth_ + d_azimuth, 2 * pi);  // (-pi, pi]
  if (azimuth_ <= -pi) azimuth_ += 2 * pi;
  const double limit = pi / 2 - CameraLimits::pole_margin;
  elevation_ = std::clamp(elevation_ + d_elevation, -limit, limit);
}

void OrbitCamera::pan(double right_m, double up_m) { target_ += right() * right_m + up() * up_m; }

void OrbitCamera::zoom(double steps) {
  distance_ = std::clamp(distance_ * std::pow(0.9, steps), limits_.min_distance, limits_.max_distance);
}

void OrbitCamera::rotate_by_pixels(double dx, double dy, int window_width, int window_height) {
  // dragging right swings the eye to the left around the target (the scene turns with the mouse)
  rotate(-dx * pi / std::max(window_width, 1), dy * pi / std::max(window_height, 1));
}

void OrbitCamera::pan_by_pixels(double dx, double dy, int window_height) {
  // metres per pixel at the target's depth: the view height there is 2 d tan(fov / 2)
  const double metres_per_pixel = 2.0 * distance_ * std::tan(vertical_fov / 2) / std::max(window_height, 1);
  pan(-dx * metres_per_pixel, dy * metres_per_pixel);
}

Vec3 OrbitCamera::position() const {
  // spherical coordinates around the target; azimuth 0 looks along -z
  const double c = std::cos(elevation_);
  const Vec3 offset(c * std::sin(azimuth_), std::sin(elevation_), c * std::cos(azimuth_));
  return target_ + distance_ * offset;
}

Vec3 OrbitCamera::forward() const { return (target_ - position()).normalized(); }

Vec3 OrbitCamera::right() const {
  // horizontal, since the elevation never reaches the poles
  return Vec3(std::cos(azimuth_), 0.0, -std::sin(azimuth_));
}

Vec3 OrbitCamera::up() const { return right().cross(forward()).normalized(); }

Mat4 look_at_matrix(const Vec3& eye, const Vec3& forward, const Vec3& right, const Vec3& up) {
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(eye);
  m(1, 3) = -up.dot(eye);
  m(2, 3) = forward.dot(eye);
  return m;
}

Mat4 OrbitCamera::view_matrix() const { return look_at_matrix(position(), forward(), right(), up()); }

Mat4 OrbitCamera::projection_matrix(double aspect, double centre_ndc_x) const {
  // gluPerspective; near and far follow the distance so depth precision stays useful
  const double near_plane = std::max(distance_ * 0.01, 1e-4);
  const double far_plane = distance_ * 100.0 + 100.0;
  const double f = 1.0 / std::tan(vertical_fov / 2);
  const double a = aspect > 0 ? aspect : 1.0;
  Mat4 m = Mat4::Zero();
  m(0, 0) = f / a;
  m(1, 1) = f;
  m(0, 2) = -centre_ndc_x;  // x_ndc = f x / (a (-z)) + centre: the axis (x = 0) lands at the centre
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1;
  return m;
}

}  // namespace clothsim
