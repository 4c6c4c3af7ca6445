#pragma once
// Mouse picking without GL: the ray under the cursor, the cloth vertex or the
// collider it points at, and the point on a plane facing the camera that a
// drag follows. Colliders are picked at their pose at the given time.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "clothsim/cloth_state.h"
#include "clothsim/colliders.h"
#include "clothsim_viewer/camera.h"

namespace clothsim {

struct Ray {
  Vec3 origin{0, 0, 0};
  Vec3 direction{0, 0, -1};  // unit
  Vec3 at(double t) const { return origin + t * direction; }
};

// The ray from the eye through window pixel (x, y) (origin top left, y down)
// of a width x height window, for the camera's view and projection (its axis
// at normalised device x `centre_ndc_x`, as projection_matrix draws it).
Ray camera_ray(const OrbitCamera& camera, double x, double y, int width, int height,
               double centre_ndc_x = 0.0);
// The same for the camera's own view area (ViewArea: the window and where its free part is).
Ray camera_ray(const OrbitCamera& camera, double x, double y);

// Where the ray meets the plane through `point` with normal `normal`
// (nullopt when parallel to it or behind the eye).
std::optional<Vec3> ray_plane_point(const Ray& ray, const Vec3& point, const Vec3& normal);

// The cloth vertex the ray points at: where the ray first meets the cloth's
// triangles, the hit triangle's corner nearest the hit (a folded cloth gives
// its near layer); when it meets none (the cursor just off an edge), the
// vertex closest to the ray in angle within `angle_tan` (tangent of the angle
// seen from the eye). nullopt when none is that close.
std::optional<int> pick_vertex(const ClothState& state, const std::vector<std::array<int, 3>>& triangles,
                               const Ray& ray, double angle_tan);

enum class ColliderKind { sphere, plane, box, capsule, mesh };
struct ColliderRef {
  ColliderKind kind = ColliderKind::sphere;
  int index = 0;
  bool operator==(const ColliderRef&) const = default;
};
// "sphere[0]", "box[2]", ...: as the scene's JSON path names it.
std::string collider_name(const ColliderRef& ref);

struct ColliderHit {
  ColliderRef ref;
  double distance = 0;  // m along the ray
};
// The nearest sphere, box, capsule or mesh the ray enters at `time` (planes
// are unbounded and cannot be picked).
std::optional<ColliderHit> pick_collider(const Colliders& colliders, const Ray& ray, double time);

// Entry distances along the ray into each shape in its base pose, if any.
std::optional<double> ray_hit(const Ray& ray, const Sphere& sphere);
std::optional<double> ray_hit(const Ray& ray, const Box& box);
std::optional<double> ray_hit(const Ray& ray, const Capsule& capsule);
std::optional<double> ray_hit(const Ray& ray, const MeshCollider& mesh);

}  // namespace clothsim
