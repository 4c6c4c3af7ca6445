// Boxes, capsules and triangle meshes: hand-computed responses, the BVH
// against brute force, and cloths dropped on each shape (no mass ends inside,
// friction slows sliding).
#include <gtest/gtest.h>

#include "expect_vec3.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "clothsim/cloth_metrics.h"
#include "clothsim/colliders.h"
#include "clothsim/errors.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

constexpr double pi = 3.14159265358979323846;

using test::expect_near;

// ---- box ----

TEST(BoxShape, OutsideIsUntouched) {
  const Box b{{0, 0, 0}, {1, 0.5, 2}, Eigen::Matrix3d::Identity(), 0.3};
  EXPECT_EQ(collide_box(b, {1.1, 0, 0}, {1.2, 0, 0}), Vec3(1.1, 0, 0));
  EXPECT_EQ(collide_box(b, {0.9, 0.6, 1.9}, {0.9, 0.7, 1.9}), Vec3(0.9, 0.6, 1.9));
}

TEST(BoxShape, InsideGoesToTheNearestFacePlusTheOffset) {
  const Box b{{0, 0, 0}, {1, 0.5, 2}, Eigen::Matrix3d::Identity(), 0.0};
  // gaps: x 0.8, y 0.1, z 1.9 -> the +y face; tangent point (0.2, 0.5, 0.1)
  expect_near(collide_box(b, {0.2, 0.4, 0.1}, {0.2, 0.6, 0.1}), {0.2, 0.5 + surface_offset, 0.1});
  // the -z face: gap 0.05
  expect_near(collide_box(b, {0.2, 0.1, -1.95}, {0.2, 0.1, -2.1}), {0.2, 0.1, -2 - surface_offset});
}

TEST(BoxShape, FrictionScalesTheCorrectionFromTheLastPosition) {
  const Box b{{0, 0, 0}, {1, 0.5, 2}, Eigen::Matrix3d::Identity(), 0.25};
  const Vec3 last(0.1, 0.55, 0), pos(0.3, 0.45, 0);
  const Vec3 target(0.3, 0.5 + surface_offset, 0);
  expect_near(collide_box(b, pos, last), last + 0.75 * (target - last));
  const Box sticky{{0, 0, 0}, {1, 0.5, 2}, Eigen::Matrix3d::Identity(), 1.0};
  expect_near(collide_box(sticky, pos, last), last);
}

TEST(BoxShape, RotationFromDegreesTurnsAboutXThenYThenZ) {
  expect_near(rotation_from_degrees({0, 0, 90}) * Vec3(1, 0, 0), {0, 1, 0}, 1e-15);
  // Rz(90) Rx(90): y -> z (about x) -> z (about z); x -> x -> y
  expect_near(rotation_from_degrees({90, 0, 90}) * Vec3(0, 1, 0), {0, 0, 1}, 1e-15);
  expect_near(rotation_from_degrees({90, 0, 90}) * Vec3(1, 0, 0), {0, 1, 0}, 1e-15);
}

TEST(BoxShape, RotatedBoxUsesItsOwnAxes) {
  // turned 90 degrees about z: its local x (half extent 1) points along world y
  const Box b{{0, 0, 0}, {1, 0.5, 2}, rotation_from_degrees({0, 0, 90}), 0.0};
  // world (0.3, 0.9, 0) is local (0.9, -0.3, 0): gaps x 0.1, y 0.2 -> local +x face
  // tangent local (1, -0.3, 0) = world (0.3, 1, 0), outward world +y
  expect_near(collide_box(b, {0.3, 0.9, 0}, {0.3, 1.2, 0}), {0.3, 1 + surface_offset, 0});
  // world (0.45, 0, 0) is local (0, -0.45, 0): 0.05 inside the local -y face, which faces world +x
  expect_near(collide_box(b, {0.45, 0, 0}, {0.6, 0, 0}), {0.5 + surface_offset, 0, 0});
  EXPECT_EQ(collide_box(b, {0.6, 0, 0}, {0.7, 0, 0}), Vec3(0.6, 0, 0));
}

// ---- capsule ----

TEST(CapsuleShape, OutsideIsUntouched) {
  const Capsule c{{0, 0, 0}, {2, 0, 0}, 0.5, 0.2};
  EXPECT_EQ(collide_capsule(c, {1, 0.6, 0}, {1, 0.7, 0}), Vec3(1, 0.6, 0));
  EXPECT_EQ(collide_capsule(c, {2.4, 0.35, 0}, {2.5, 0.35, 0}), Vec3(2.4, 0.35, 0));  // |(0.4,0.35)| = 0.53
}

TEST(CapsuleShape, InsideTheCylinderGoesOutPerpendicularToTheAxis) {
  const Capsule c{{0, 0, 0}, {2, 0, 0}, 0.5, 0.0};
  // closest axis point (1, 0, 0), tangent (1, 0.5, 0)
  expect_near(collide_capsule(c, {1, 0.3, 0}, {1, 0.6, 0}), {1, 0.5 + surface_offset, 0});
}

TEST(CapsuleShape, InsideAnEndCapGoesOutRadially) {
  const Capsule c{{0, 0, 0}, {2, 0, 0}, 0.5, 0.0};
  // beyond b: closest axis point b = (2, 0, 0); direction (0.3, 0, 0.4)/0.5
  const Vec3 dir(0.6, 0, 0.8);
  expect_near(collide_capsule(c, {2.3, 0, 0.4}, {2.4, 0, 0.6}), Vec3(2, 0, 0) + (0.5 + surface_offset) * dir);
}

TEST(CapsuleShape, FrictionScalesTheCorrection) {
  const Capsule c{{0, 0, 0}, {2, 0, 0}, 0.5, 0.6};
  const Vec3 last(0.8, 0.55, 0), pos(1.0, 0.45, 0);
  expect_near(collide_capsule(c, pos, last), last + 0.4 * (Vec3(1.0, 0.5 + surface_offset, 0) - last));
}

TEST(CapsuleShape, EqualEndsIsASphere) {
  const Capsule c{{1, 1, 1}, {1, 1, 1}, 0.5, 0.0};
  expect_near(collide_capsule(c, {1, 1.3, 1}, {1, 1.6, 1}), {1, 1.5 + surface_offset, 1});
}

TEST(CapsuleShape, MassOnTheAxisLeavesAcrossTheAxisTheWayItCame) {
  const Capsule c{{0, 0, 0}, {2, 0, 0}, 0.5, 0.0};
  // came from (1.5, 0, 1): across the axis that is +z
  expect_near(collide_capsule(c, {1, 0, 0}, {1.5, 0, 1}), {1, 0, 0.5 + surface_offset});
  const Vec3 got = collide_capsule(c, {1, 0, 0}, {1, 0, 0});  // no way back: any perpendicular
  EXPECT_NEAR(got.x(), 1.0, 1e-15);
  EXPECT_NEAR(std::hypot(got.y(), got.z()), 0.5 + surface_offset, 1e-15);
}

// ---- mesh ----

// The unit cube [0, 1]^3 as an OBJ text.
const char* cube_obj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

MeshCollider cube(double friction = 0.0) {
  return build_mesh_collider(parse_obj(cube_obj, "cube.obj"), Vec3::Zero(), 1.0, friction, "cube.obj");
}

TEST(MeshShape, CubeIsClosedAndOrientedOutward) {
  const MeshCollider m = cube();
  ASSERT_EQ(m.triangles.size(), 12u);
  for (const MeshTriangle& t : m.triangles) {
    const Vec3 centre = (t.a + t.b + t.c) / 3.0;
    EXPECT_GT((centre - Vec3(0.5, 0.5, 0.5)).dot(t.normal), 0.0);
  }
  EXPECT_TRUE(mesh_contains(m, {0.5, 0.5, 0.5}));
  EXPECT_TRUE(mesh_contains(m, {0.99, 0.01, 0.5}));
  EXPECT_FALSE(mesh_contains(m, {1.01, 0.5, 0.5}));
  EXPECT_FALSE(mesh_contains(m, {1.01, 1.01, 1.01}));  // nearest a corner: the vertex pseudonormal
  EXPECT_FALSE(mesh_contains(m, {1.01, 1.01, 0.5}));   // nearest an edge: the edge pseudonormal
}

TEST(MeshShape, InsideGoesToTheClosestSurfacePoint) {
  const MeshCollider m = cube();
  // both ends inside (no face crossed): nearest face is y = 1
  expect_near(collide_mesh(m, {0.5, 0.9, 0.4}, {0.5, 0.95, 0.4}), {0.5, 1 + surface_offset, 0.4});
  EXPECT_EQ(collide_mesh(m, {0.5, 1.2, 0.4}, {0.5, 1.3, 0.4}), Vec3(0.5, 1.2, 0.4));  // outside
}

TEST(MeshShape, CrossingAFaceComesBackWhereItEnteredFromAbove) {
  const MeshCollider m = cube();
  // from (0.3, 1.1, 0.5) to (0.5, 0.9, 0.5): enters through y = 1; like the plane, the
  // tangent point is the position projected onto that face, (0.5, 1, 0.5)
  expect_near(collide_mesh(m, {0.5, 0.9, 0.5}, {0.3, 1.1, 0.5}), {0.5, 1 + surface_offset, 0.5});
  // deeper, nearer the bottom face: still back on top, where it came from
  // (the closest point rule alone would give (0.5, -offset, 0.5))
  expect_near(collide_mesh(m, {0.5, 0.2, 0.5}, {0.3, 1.1, 0.5}), {0.5, 1 + surface_offset, 0.5});
  // a mass that went straight through comes back on top
  expect_near(collide_mesh(m, {0.5, -0.1, 0.5}, {0.5, 1.1, 0.5}), {0.5, 1 + surface_offset, 0.5});
}

TEST(MeshShape, CrossingFromBelowComesBackBelow) {
  const MeshCollider m = cube();
  expect_near(collide_mesh(m, {0.5, 0.05, 0.5}, {0.5, -0.05, 0.5}), {0.5, -surface_offset, 0.5});
  expect_near(collide_mesh(m, {0.5, 1.1, 0.5}, {0.5, -0.1, 0.5}), {0.5, -surface_offset, 0.5});
}

TEST(MeshShape, FrictionScalesTheCorrection) {
  const MeshCollider m = cube(0.8);
  const Vec3 last(0.3, 1.1, 0.5), pos(0.5, 0.9, 0.5);
  expect_near(collide_mesh(m, pos, last), last + 0.2 * (Vec3(0.5, 1 + surface_offset, 0.5) - last));
}

TEST(MeshShape, InwardWindingIsFlippedAndOffsetAndScaleApply) {
  // the same cube with every face reversed, scaled by 2 and moved by (1, 0, 0)
  TriangleMesh t = parse_obj(cube_obj, "cube.obj");
  for (auto& tri : t.triangles) std::swap(tri[1], tri[2]);
  const MeshCollider m = build_mesh_collider(t, {1, 0, 0}, 2.0, 0.0, "cube.obj");
  EXPECT_TRUE(mesh_contains(m, {2.9, 1.9, 1}));
  EXPECT_FALSE(mesh_contains(m, {0.9, 1, 1}));
  expect_near(collide_mesh(m, {2.9, 1.0, 1.0}, {2.95, 1.0, 1.0}), {3 + surface_offset, 1.0, 1.0});
}

TriangleMesh torus(double R, double r, int nu, int nv) {
  TriangleMesh t;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * pi * i / nu, b = 2 * pi * j / nv;
      t.vertices.emplace_back((R + r * std::cos(b)) * std::cos(a), r * std::sin(b), (R + r * std::cos(b)) * std::sin(a));
    }
  auto at = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      t.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      t.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
      t.triangle_line.push_back(0);
      t.triangle_line.push_back(0);
    }
  return t;
}

// Generalised winding number (sum of signed solid angles, Van Oosterom &
// Strackee 1983): about 1 inside a closed outward mesh, 0 outside.
double winding_number(const MeshCollider& m, const Vec3& p) {
  double sum = 0.0;
  for (const MeshTriangle& t : m.triangles) {
    const Vec3 a = t.a - p, b = t.b - p, c = t.c - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    sum += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return sum / (4 * pi);
}

TEST(MeshShape, InsideTestMatchesTheWindingNumber) {
  const MeshCollider m = build_mesh_collider(torus(0.3, 0.1, 24, 12), {0.5, 0.3, 0.5}, 1.0, 0.0, "torus");
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec3 p(u(rng), 0.15 + 0.3 * u(rng), u(rng));
    const bool in = winding_number(m, p) > 0.5;
    inside += in;
    EXPECT_EQ(mesh_contains(m, p), in) << "point " << p.transpose();
  }
  EXPECT_GT(inside, 200);  // the sample covers both
}

TEST(MeshShape, BvhClosestPointEqualsBruteForce) {
  // the BVH search against trying every triangle (each a one-triangle collider)
  const MeshCollider m = build_mesh_collider(torus(0.3, 0.1, 24, 12), Vec3::Zero(), 1.0, 0.0, "torus");
  std::vector<MeshCollider> single(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    single[t].triangles = {m.triangles[t]};
    single[t].vertex_normal = m.vertex_normal;
    Aabb box;
    box.grow(m.triangles[t].a);
    box.grow(m.triangles[t].b);
    box.grow(m.triangles[t].c);
    single[t].bvh.build({box});
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int k = 0; k < 3000; ++k) {
    const Vec3 p(u(rng), 0.4 * u(rng), u(rng));
    double brute = std::numeric_limits<double>::infinity();
    Vec3 brute_point = Vec3::Zero();
    for (const MeshCollider& one : single) {
      const MeshPoint c = mesh_closest_point(one, p);
      if (c.distance2 < brute) brute = c.distance2, brute_point = c.point;
    }
    const MeshPoint c = mesh_closest_point(m, p);
    ASSERT_EQ(c.distance2, brute) << k;
    EXPECT_NEAR((c.point - p).norm(), (brute_point - p).norm(), 1e-15);
  }
}

TEST(MeshShape, OpenOrInconsistentMeshesAreRefusedNamingTheLine) {
  // the cube without its top face
  const char* open = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 1 5 8 4\nf 2 3 7 6\n";
  try {
    build_mesh_collider(parse_obj(open, "open.obj"), Vec3::Zero(), 1.0, 0.0, "open.obj");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "open.obj");
    EXPECT_EQ(e.json_path().rfind("line ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
  // one face reversed
  const char* flipped = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                        "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 8 4\nf 2 3 7 6\n";
  EXPECT_THROW(build_mesh_collider(parse_obj(flipped, "f.obj"), Vec3::Zero(), 1.0, 0.0, "f.obj"), SceneError);
  const char* flat = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n";
  EXPECT_THROW(build_mesh_collider(parse_obj(flat, "flat.obj"), Vec3::Zero(), 1.0, 0.0, "flat.obj"), SceneError);
}

// ---- cloths dropped on each shape ----

Scene small(Scene s) {
  s.cloth.num_width_points = 20;
  s.cloth.num_height_points = 20;
  return s;
}

double box_depth(const Box& b, const Vec3& p) {
  const Vec3 local = b.rotation.transpose() * (p - b.center);
  return (b.half_extents - local.cwiseAbs()).minCoeff();
}

double capsule_depth(const Capsule& c, const Vec3& p) {
  return c.radius - (p - closest_on_segment(c.a, c.b, p)).norm();
}

double mesh_depth(const MeshCollider& m, const Vec3& p) {
  if (!mesh_contains(m, p)) return 0.0;
  return std::sqrt(mesh_closest_point(m, p).distance2);
}

TEST(ShapeScenes, BoxNoMassEndsInside) {
  test::Run run(small(test::shipped_scene("box.json")));
  const Box b = run.scene.colliders.boxes.at(0);
  const auto [collisions, provot] = test::deepest_while_running(run, 1.5, [&](const Vec3& p) { return box_depth(b, p); });
  std::printf("box: deepest %.3g m after collisions, %.3g m after Provot\n", collisions, provot);
  EXPECT_LT(collisions, 1e-4);
  EXPECT_LT(provot, 0.02 * run.model.thickness);
  EXPECT_TRUE(all_finite(run.state));
  // it rests on the top face: the middle mass is just above it
  EXPECT_NEAR(box_depth(b, run.state.get(run.model.index(10, 10))), -surface_offset, 2e-3);
}

TEST(ShapeScenes, CapsuleNoMassEndsInside) {
  test::Run run(small(test::shipped_scene("capsule.json")));
  const Capsule c = run.scene.colliders.capsules.at(0);
  const auto [collisions, provot] =
      test::deepest_while_running(run, 1.5, [&](const Vec3& p) { return capsule_depth(c, p); });
  std::printf("capsule: deepest %.3g m after collisions, %.3g m after Provot\n", collisions, provot);
  EXPECT_LT(collisions, 1e-4);
  EXPECT_LT(provot, 0.02 * run.model.thickness);
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_NEAR(capsule_depth(c, run.state.get(run.model.index(10, 10))), 0.0, 3e-3);
  EXPECT_LT(run.state.position[1][0], c.a.y());  // the corners hang below the axis
}

TEST(ShapeScenes, MeshNoMassEndsInside) {
  test::Run run(small(test::shipped_scene("mesh.json")));
  const MeshCollider& m = run.scene.colliders.meshes.at(0);
  const auto [collisions, provot] = test::deepest_while_running(run, 1.5, [&](const Vec3& p) { return mesh_depth(m, p); });
  std::printf("mesh: deepest %.3g m after collisions, %.3g m after Provot\n", collisions, provot);
  EXPECT_LT(collisions, 1e-4);
  EXPECT_LT(provot, 0.02 * run.model.thickness);
  EXPECT_TRUE(all_finite(run.state));
  int resting = 0;  // masses on the torus's top
  for (int i = 0; i < run.model.particle_count; ++i)
    resting += std::sqrt(mesh_closest_point(m, run.state.get(i)).distance2) < 3e-3;
  EXPECT_GT(resting, 10);
}

// A cloth dropped on a box tipped 25 degrees about z slides down its top;
// friction 0.8 slows it against friction 0.
double sliding_distance(double friction) {
  Scene s = small(test::shipped_scene("box.json"));
  s.colliders.planes.clear();
  Box& b = s.colliders.boxes.at(0);
  b.rotation = rotation_from_degrees({0, 0, 25});
  b.half_extents = {0.6, 0.1, 0.6};
  b.center = {0.5, 0.6, 0.5};
  b.friction = friction;
  test::Run run(s);
  run.seconds(0.3);  // lands
  const Vec3 start = centroid(run.state);
  run.seconds(1.2);
  const Vec3 end = centroid(run.state);
  return -(end - start).x();  // down the slope is -x
}

TEST(ShapeScenes, BoxFrictionSlowsSliding) {
  const double slippery = sliding_distance(0.0), rough = sliding_distance(0.8);
  std::printf("tilted box: slid %.3f m with friction 0, %.3f m with friction 0.8\n", slippery, rough);
  EXPECT_GT(slippery, 0.05);
  EXPECT_LT(rough, 0.5 * slippery);
}

double capsule_sliding(double friction) {
  // a capsule tilted 25 degrees in the xy plane; a narrow strip of cloth lands across it
  Scene s = small(test::shipped_scene("capsule.json"));
  s.colliders.planes.clear();
  Capsule& c = s.colliders.capsules.at(0);
  c.a = {0.5 - 0.6 * std::cos(25 * pi / 180), 0.7 + 0.6 * std::sin(25 * pi / 180), 0.5};
  c.b = {0.5 + 0.6 * std::cos(25 * pi / 180), 0.7 - 0.6 * std::sin(25 * pi / 180), 0.5};
  c.friction = friction;
  test::Run run(s);
  run.seconds(0.3);
  const Vec3 start = centroid(run.state);
  run.seconds(1.2);
  return (centroid(run.state) - start).x();  // down the axis is +x
}

TEST(ShapeScenes, CapsuleFrictionSlowsSliding) {
  const double slippery = capsule_sliding(0.0), rough = capsule_sliding(0.8);
  std::printf("tilted capsule: slid %.3f m with friction 0, %.3f m with friction 0.8\n", slippery, rough);
  EXPECT_GT(slippery, 0.05);
  EXPECT_LT(rough, 0.5 * slippery);
}

double mesh_sliding(double friction) {
  // a tilted slab as an OBJ mesh (the cube scaled and turned 25 degrees about z)
  TriangleMesh t = parse_obj(cube_obj, "cube.obj");
  const Eigen::Matrix3d rot = rotation_from_degrees({0, 0, 25});
  for (Vec3& v : t.vertices) v = rot * (Vec3(1.2 * v.x() - 0.6, 0.2 * v.y() - 0.1, 1.2 * v.z() - 0.6));
  Scene s = small(test::shipped_scene("mesh.json"));
  s.colliders.planes.clear();
  s.colliders.meshes = {build_mesh_collider(t, {0.5, 0.6, 0.5}, 1.0, friction, "slab")};
  test::Run run(s);
  run.seconds(0.3);
  const Vec3 start = centroid(run.state);
  run.seconds(1.2);
  return -(centroid(run.state) - start).x();
}

TEST(ShapeScenes, MeshFrictionSlowsSliding) {
  const double slippery = mesh_sliding(0.0), rough = mesh_sliding(0.8);
  std::printf("tilted mesh slab: slid %.3f m with friction 0, %.3f m with friction 0.8\n", slippery, rough);
  EXPECT_GT(slippery, 0.05);
  EXPECT_LT(rough, 0.5 * slippery);
}

}  // namespace
}  // namespace clothsim
