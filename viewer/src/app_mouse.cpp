// The mouse on the scene: picking the cloth vertex or collider under the
// cursor, and the camera-facing plane a drag follows (docs/motion.md).
#include "app.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clothsim {
namespace {
constexpr double pick_radius_pixels = 12.0;  // off the cloth, a vertex this close to the cursor is under it
}

Ray App::ray_at(double x, double y) const {
  return camera_ray(camera_, x,
                    y);  // the camera's view area follows the window and the panel (update_view_area)
}

std::optional<int> App::vertex_at(const Ray& ray) const {
  int width = 0, height = 0;
  glfwGetWindowSize(window_.handle(), &width, &height);
  // off the cloth, the pick radius as an angle from the eye
  const double angle_tan = pick_radius_pixels * 2.0 * std::tan(OrbitCamera::vertical_fov / 2) / std::max(height, 1);
  return pick_vertex(session_.state(), session_.model().triangles, ray, angle_tan);
}

Vec3 App::drag_plane_point(double x, double y) const {
  // a ray parallel to the plane (it cannot be, facing the camera) keeps the last point
  return ray_plane_point(ray_at(x, y), drag_point_, drag_normal_).value_or(drag_point_);
}

bool App::start_grab(double x, double y) {
  const Ray ray = ray_at(x, y);
  const std::optional<int> vertex = vertex_at(ray);
  const std::optional<ColliderHit> hit = pick_collider(session_.colliders(), ray, session_.state().time);
  const double vertex_depth = vertex ? (session_.state().get(*vertex) - ray.origin).dot(ray.direction) : 0.0;
  drag_normal_ = camera_.forward();
  if (vertex && (!hit || vertex_depth <= hit->distance)) {
    drag_point_ = session_.state().get(*vertex);
    session_.grab(*vertex, drag_point_);
    drag_ = Drag::vertex;
    std::printf("mouse: grab vertex=%d at=%.9f,%.9f,%.9f\n", *vertex, drag_point_.x(), drag_point_.y(),
                drag_point_.z());
  } else if (hit) {
    drag_point_ = ray.at(hit->distance);
    dragged_ = hit->ref;
    drag_ = Drag::collider;
    const Vec3 c = session_.collider_centre(dragged_);
    std::printf("mouse: grab collider=%s centre=%.9f,%.9f,%.9f\n", collider_name(dragged_).c_str(), c.x(), c.y(),
                c.z());
  } else {
    std::printf("mouse: nothing under the cursor at %.1f,%.1f\n", x, y);
  }
  std::fflush(stdout);
  return vertex || hit;
}

void App::toggle_pin(double x, double y) {
  const std::optional<int> vertex = vertex_at(ray_at(x, y));
  if (!vertex) {
    std::printf("mouse: no cloth vertex under the cursor at %.1f,%.1f\n", x, y);
  } else {
    const bool pin = session_.model().pinned[*vertex] == 0;
    session_.set_pinned(*vertex, pin);
    const Vec3 p = session_.state().get(*vertex);
    std::printf("mouse: pin vertex=%d pinned=%d position=%.9f,%.9f,%.9f\n", *vertex, pin ? 1 : 0, p.x(), p.y(),
                p.z());
  }
  std::fflush(stdout);
}

}  // namespace clothsim
