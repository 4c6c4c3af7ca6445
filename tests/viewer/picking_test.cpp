// Mouse picking without a window: the cursor ray against the camera's
// matrices, the vertex and collider under it, the drag plane.
#include "clothsim_viewer/picking.h"

#include <gtest/gtest.h>

#include "clothsim/cloth_model.h"
#include "clothsim/obj_loader.h"

using namespace clothsim;

namespace {

OrbitCamera framed() {
  OrbitCamera c;
  c.frame(Vec3(0, 0, 0), Vec3(1, 1, 1), 1.0);
  c.rotate(0.4, 0.2);
  return c;
}

// Where the camera draws world point p in a width x height window (pixels, y down).
Eigen::Vector2d project(const OrbitCamera& c, const Vec3& p, int width, int height) {
  const Eigen::Vector4d clip = c.projection_matrix(double(width) / height) * c.view_matrix() * p.homogeneous();
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return {(ndc_x + 1) / 2 * width, (1 - ndc_y) / 2 * height};
}

double distance_to_ray(const Ray& r, const Vec3& p) {
  const Vec3 v = p - r.origin;
  return (v - v.dot(r.direction) * r.direction).norm();
}

// An n x n cloth at y = 1 over x, z in [0, 1], and its triangles.
struct Cloth {
  ClothModel model;
  ClothState state;
  explicit Cloth(int n) {
    ClothSpec spec;
    spec.num_width_points = spec.num_height_points = n;
    model = build_cloth_model(spec);
    state = model.initial_state();
  }
};

}  // namespace

TEST(Picking, CentrePixelLooksAtTheTarget) {
  const OrbitCamera c = framed();
  const Ray r = camera_ray(c, 512, 400, 1024, 800);
  EXPECT_TRUE(r.origin.isApprox(c.position(), 1e-12));
  EXPECT_NEAR((r.direction - c.forward()).norm(), 0, 1e-12);
}

TEST(Picking, RaysFollowTheViewAreaTheSceneIsDrawnIn) {
  // the panel over the left 310 pixels: the view axis is drawn at x = 667,
  // and the ray through any pixel passes through the point drawn there
  OrbitCamera c;
  c.frame(Vec3(0, 0, 0), Vec3(1, 1, 1), 1.0, ViewArea{1024, 800, 310});
  EXPECT_NEAR((camera_ray(c, 667, 400).direction - c.forward()).norm(), 0, 1e-12);
  const Mat4 to_clip = c.projection_matrix() * c.view_matrix();
  for (const Vec3& p : {Vec3(0.1, 0.9, 0.3), Vec3(0.8, 1.2, -0.2)}) {
    const Eigen::Vector4d clip = to_clip * p.homogeneous();
    const double x = (clip.x() / clip.w() + 1) / 2 * 1024, y = (1 - clip.y() / clip.w()) / 2 * 800;
    EXPECT_NEAR(distance_to_ray(camera_ray(c, x, y), p), 0, 1e-9) << p.transpose();
  }
}

TEST(Picking, RayThroughAProjectedPointPassesThroughIt) {
  const OrbitCamera c = framed();
  for (const Vec3& p : {Vec3(0.1, 0.9, 0.3), Vec3(0.8, 1.2, -0.2), Vec3(0.5, 0.2, 0.9)}) {
    const Eigen::Vector2d px = project(c, p, 1024, 800);
    const Ray r = camera_ray(c, px.x(), px.y(), 1024, 800);
    EXPECT_NEAR(distance_to_ray(r, p), 0, 1e-9) << p.transpose();
    EXPECT_NEAR(r.direction.norm(), 1, 1e-12);
  }
}

TEST(Picking, RayPlanePointByHand) {
  const Ray r{{0, 2, 0}, Vec3(1, -1, 0).normalized()};
  const auto p = ray_plane_point(r, {0, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->isApprox(Vec3(2, 0, 0), 1e-12));
  EXPECT_FALSE(ray_plane_point(r, {0, 5, 0}, {0, 1, 0}));       // behind the eye
  EXPECT_FALSE(ray_plane_point({{0, 2, 0}, {1, 0, 0}}, {0, 0, 0}, {0, 1, 0}));  // parallel
}

TEST(Picking, PickVertexFindsTheVertexUnderTheCursor) {
  const Cloth c(11);  // spacing 0.1 m
  const OrbitCamera cam = framed();
  for (int i : {0, 37, 60, 120}) {
    const Eigen::Vector2d px = project(cam, c.state.get(i), 1024, 800);
    // a couple of pixels off: still that vertex (its neighbours are tens of pixels away)
    const Ray r = camera_ray(cam, px.x() + 2, px.y() - 1, 1024, 800);
    EXPECT_EQ(pick_vertex(c.state, c.model.triangles, r, 0.02), std::optional<int>(i));
  }
  // far from the cloth: nothing
  EXPECT_EQ(pick_vertex(c.state, c.model.triangles, camera_ray(cam, 5, 5, 1024, 800), 0.01), std::nullopt);
}

TEST(Picking, PickVertexAtAGrazingViewTakesTheVertexNotANearerRow) {
  // the viewer's opening view of a 50 x 50 cloth: rows 4 apart are 8 pixels apart on screen
  const Cloth c(50);
  OrbitCamera cam;
  cam.frame(Vec3(0, 0, 0), Vec3(1, 1, 1), 1.0);
  for (int i : {c.model.index(25, 30), c.model.index(40, 20), c.model.index(3, 45)}) {
    const Eigen::Vector2d px = project(cam, c.state.get(i), 1024, 800);
    EXPECT_EQ(pick_vertex(c.state, c.model.triangles, camera_ray(cam, px.x(), px.y(), 1024, 800), 0.01),
              std::optional<int>(i));
  }
}

TEST(Picking, PickVertexOnAFoldTakesTheNearLayer) {
  // fold an 11 x 11 cloth at z = 0.5: rows z < 0.5 lie mirrored 0.2 m above the others
  Cloth c(11);
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 11; ++col) c.state.set(c.model.index(col, row), {col / 10.0, 1.2, 1.0 - row / 10.0});
  const Ray down{{0.3, 3, 0.7}, {0, -1, 0}};  // straight through (0.3, 0.7) of both layers
  EXPECT_EQ(pick_vertex(c.state, c.model.triangles, down, 0.01), std::optional<int>(c.model.index(3, 3)));
  const Ray up{{0.3, -3, 0.7}, {0, 1, 0}};  // from below: the lower layer
  EXPECT_EQ(pick_vertex(c.state, c.model.triangles, up, 0.01), std::optional<int>(c.model.index(3, 7)));
}

TEST(Picking, PickVertexJustOffTheEdgeTakesTheNearestInAngle) {
  const Cloth c(3);
  const Ray beside{{-0.01, 3, 0.5}, {0, -1, 0}};  // 1 cm outside the x = 0 edge, 2 m above
  EXPECT_EQ(pick_vertex(c.state, c.model.triangles, beside, 0.01), std::optional<int>(c.model.index(0, 1)));
  EXPECT_EQ(pick_vertex(c.state, c.model.triangles, beside, 0.001), std::nullopt);  // 0.005 rad away
}

TEST(Picking, RayHitsEachShapeWhereItEntersIt) {
  const Ray r{{0, 0, 5}, {0, 0, -1}};
  Sphere sphere;  // unit, at the origin
  EXPECT_NEAR(*ray_hit(r, sphere), 4.0, 1e-12);
  Box box;
  box.half_extents = {0.5, 0.5, 0.25};
  EXPECT_NEAR(*ray_hit(r, box), 4.75, 1e-12);
  box.rotation = rotation_from_degrees({0, 90, 0});  // now 0.5 deep along z
  EXPECT_NEAR(*ray_hit(r, box), 4.5, 1e-12);
  Capsule capsule;
  capsule.a = {-1, 0, 0};
  capsule.b = {1, 0, 0};
  capsule.radius = 0.3;
  EXPECT_NEAR(*ray_hit(r, capsule), 4.7, 1e-6);
  const Ray miss{{0, 2, 5}, {0, 0, -1}};
  EXPECT_FALSE(ray_hit(miss, sphere));
  EXPECT_FALSE(ray_hit(miss, box));
  EXPECT_FALSE(ray_hit(miss, capsule));
  // a unit cube as a mesh collider (0..1), hit on its z = 1 face
  TriangleMesh cube = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n",
      "cube.obj");
  const MeshCollider mesh = build_mesh_collider(cube, {0, 0, 0}, 1.0, 0.0, "cube.obj");
  EXPECT_NEAR(*ray_hit(Ray{{0.5, 0.5, 5}, {0, 0, -1}}, mesh), 4.0, 1e-12);
  EXPECT_FALSE(ray_hit(Ray{{2, 0.5, 5}, {0, 0, -1}}, mesh));
}

TEST(Picking, PickColliderTakesTheNearestAtItsPoseNow) {
  Colliders c;
  Sphere near_one, far_one;
  near_one.origin = {0, 0, 2};
  near_one.radius = 0.5;
  far_one.radius = 0.5;
  far_one.motion.velocity = {1, 0, 0};  // at t = 2 it is at (2, 0, 0)
  c.spheres = {near_one, far_one};
  Plane floor;  // planes are not picked
  floor.point = {0, -0.1, 0};
  c.planes.push_back(floor);
  const Ray r{{0, 0, 5}, {0, 0, -1}};
  const auto hit = pick_collider(c, r, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->ref, (ColliderRef{ColliderKind::sphere, 0}));
  EXPECT_NEAR(hit->distance, 2.5, 1e-12);
  const Ray at_two{{2, 0, 5}, {0, 0, -1}};
  const auto moved = pick_collider(c, at_two, 2.0);
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->ref, (ColliderRef{ColliderKind::sphere, 1}));
  EXPECT_NEAR(moved->distance, 4.5, 1e-12);
  EXPECT_FALSE(pick_collider(c, at_two, 0.0));
  EXPECT_EQ(collider_name({ColliderKind::box, 2}), "box[2]");
}
