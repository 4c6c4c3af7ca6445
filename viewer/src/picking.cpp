#include "clothsim_viewer/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace clothsim {
namespace {

// The ray in a shape's base frame, when the shape is at its pose at `time`.
template <class Shape>
Ray ray_in_base_frame(const Ray& ray, const Shape& shape, double time) {
  if (!shape.motion.moves()) return ray;
  const RigidPose pose = shape.motion.pose(motion_centre(shape), time);
  return {pose.apply_inverse(ray.origin), pose.rotation.transpose() * ray.direction};
}

// Möller-Trumbore: the distance at which the ray crosses triangle abc.
std::optional<double> ray_triangle(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = ray.direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Vec3 s = ray.origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = ray.direction.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = e2.dot(q) / det;
  if (t < 0) return std::nullopt;
  return t;
}

}  // namespace

Ray camera_ray(const OrbitCamera& camera, double x, double y, int width, int height, double centre_ndc_x) {
  const double w = std::max(width, 1), h = std::max(height, 1);
  // normalised device coordinates from the view axis, then the view's half extents at unit depth
  const double ndc_x = 2.0 * x / w - 1.0 - centre_ndc_x, ndc_y = 1.0 - 2.0 * y / h;
  const double half_h = std::tan(OrbitCamera::vertical_fov / 2), half_w = half_h * w / h;
  const Vec3 d = camera.forward() + ndc_x * half_w * camera.right() + ndc_y * half_h * camera.up();
  return {camera.position(), d.normalized()};
}

Ray camera_ray(const OrbitCamera& camera, double x, double y) {
  const ViewArea& a = camera.view_area();
  return camera_ray(camera, x, y, static_cast<int>(a.width), static_cast<int>(a.height), a.centre_ndc_x());
}

std::optional<Vec3> ray_plane_point(const Ray& ray, const Vec3& point, const Vec3& normal) {
  const double along = ray.direction.dot(normal);
  if (std::abs(along) < 1e-12) return std::nullopt;
  const double t = (point - ray.origin).dot(normal) / along;
  if (t < 0) return std::nullopt;
  return ray.at(t);
}

std::optional<int> pick_vertex(const ClothState& state, const std::vector<std::array<int, 3>>& triangles,
                               const Ray& ray, double angle_tan) {
  // the first triangle along the ray (brute force: once per click)
  double nearest = std::numeric_limits<double>::infinity();
  int hit = -1;
  for (int k = 0; k < static_cast<int>(triangles.size()); ++k) {
    const auto& tri = triangles[k];
    const auto t = ray_triangle(ray, state.get(tri[0]), state.get(tri[1]), state.get(tri[2]));
    if (t && *t < nearest) {
      nearest = *t;
      hit = k;
    }
  }
  std::optional<int> best;
  if (hit >= 0) {
    const Vec3 point = ray.at(nearest);
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int v : triangles[hit])
      if (const double d2 = (state.get(v) - point).squaredNorm(); d2 < best_d2) {
        best = v;
        best_d2 = d2;
      }
    return best;
  }
  double best_angle = angle_tan;
  for (int i = 0; i < state.particle_count(); ++i) {
    const Vec3 v = state.get(i) - ray.origin;
    const double t = v.dot(ray.direction);
    if (!(t > 0)) continue;
    const double angle = (v - t * ray.direction).norm() / t;
    if (angle <= best_angle) {
      best = i;
      best_angle = angle;
    }
  }
  return best;
}

std::string collider_name(const ColliderRef& ref) {
  static const char* const names[] = {"sphere", "plane", "box", "capsule", "mesh"};
  return std::string(names[static_cast<int>(ref.kind)]) + "[" + std::to_string(ref.index) + "]";
}

std::optional<double> ray_hit(const Ray& ray, const Sphere& sphere) {
  const Vec3 oc = ray.origin - sphere.origin;
  const double b = oc.dot(ray.direction), c = oc.squaredNorm() - sphere.radius * sphere.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double root = std::sqrt(disc);
  if (-b + root < 0) return std::nullopt;  // behind the eye
  return std::max(-b - root, 0.0);         // 0 from inside
}

std::optional<double> ray_hit(const Ray& ray, const Box& box) {
  // slabs in box coordinates
  const Vec3 o = box.rotation.transpose() * (ray.origin - box.center);
  const Vec3 d = box.rotation.transpose() * ray.direction;
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double h = box.half_extents[k];
    if (d[k] == 0.0) {
      if (std::abs(o[k]) > h) return std::nullopt;
      continue;
    }
    const double a = (-h - o[k]) / d[k], b = (h - o[k]) / d[k];
    t_near = std::max(t_near, std::min(a, b));
    t_far = std::min(t_far, std::max(a, b));
  }
  if (t_near > t_far || t_far < 0) return std::nullopt;
  return std::max(t_near, 0.0);
}

std::optional<double> ray_hit(const Ray& ray, const Capsule& capsule) {
  // sphere tracing: the capsule's distance function is exact, so each step is safe
  double t = 0.0;
  for (int k = 0; k < 200 && t < 1e3; ++k) {
    const Vec3 p = ray.at(t);
    const double d = (p - closest_on_segment(capsule.a, capsule.b, p)).norm() - capsule.radius;
    if (d < 1e-7) return t;
    t += d;
  }
  return std::nullopt;
}

std::optional<double> ray_hit(const Ray& ray, const MeshCollider& mesh) {
  std::optional<double> best;
  for (const MeshTriangle& tri : mesh.triangles)
    if (const auto t = ray_triangle(ray, tri.a, tri.b, tri.c); t && (!best || *t < *best)) best = t;
  return best;
}

std::optional<ColliderHit> pick_collider(const Colliders& colliders, const Ray& ray, double time) {
  std::optional<ColliderHit> best;
  auto consider = [&](const auto& shapes, ColliderKind kind) {
    for (int i = 0; i < static_cast<int>(shapes.size()); ++i) {
      const auto t = ray_hit(ray_in_base_frame(ray, shapes[i], time), shapes[i]);
      if (t && (!best || *t < best->distance)) best = ColliderHit{{kind, i}, *t};
    }
  };
  consider(colliders.spheres, ColliderKind::sphere);
  consider(colliders.boxes, ColliderKind::box);
  consider(colliders.capsules, ColliderKind::capsule);
  consider(colliders.meshes, ColliderKind::mesh);
  return best;
}

}  // namespace clothsim
