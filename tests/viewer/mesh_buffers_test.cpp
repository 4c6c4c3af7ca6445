// The renderer's CPU-side meshes without a window: cloth vertices and normals,
// the wireframe's per-type ranges, collider meshes.
#include "clothsim_viewer/mesh_buffers.h"

#include <gtest/gtest.h>

#include <set>

#include "clothsim/tearing.h"

using namespace clothsim;

namespace {
ClothModel small_cloth(Orientation o = Orientation::horizontal) {
  ClothSpec spec;
  spec.num_width_points = 5;
  spec.num_height_points = 4;
  spec.width = 2.0;
  spec.height = 1.5;
  spec.orientation = o;
  return build_cloth_model(spec);
}
}  // namespace

TEST(MeshBuffers, ClothVerticesHoldPositionsAndUnitNormals) {
  const ClothModel m = small_cloth();
  ClothState s = m.initial_state();
  s.set(7, s.get(7) + Vec3(0, 0.2, 0));  // a bump
  std::vector<Vec3> normals;
  std::vector<float> v;
  fill_cloth_vertices(m, s, normals, v);
  ASSERT_EQ(v.size(), std::size_t(m.particle_count) * floats_per_vertex);
  for (int i = 0; i < m.particle_count; ++i) {
    const float* p = &v[i * floats_per_vertex];
    EXPECT_FLOAT_EQ(p[0], float(s.position[0][i]));
    EXPECT_FLOAT_EQ(p[1], float(s.position[1][i]));
    EXPECT_FLOAT_EQ(p[2], float(s.position[2][i]));
    EXPECT_NEAR(Eigen::Vector3f(p[3], p[4], p[5]).norm(), 1.0f, 1e-5f);
  }
  // a corner far from the bump sees a flat horizontal cloth: normal along +-y
  EXPECT_NEAR(std::abs(v[3 + 1]), 1.0f, 1e-6f);
  // the bump tilts its neighbours' normals
  EXPECT_LT(std::abs(v[6 * floats_per_vertex + 4]), 0.999f);
}

TEST(MeshBuffers, ClothUvsSpanTheUnitSquareInGridOrder) {
  const ClothModel m = small_cloth();
  const std::vector<float> uv = build_cloth_uvs(m);
  ASSERT_EQ(uv.size(), 2u * m.particle_count);
  // mass (x, y) of the 5 x 4 grid has uv (x / 4, y / 3), as the OBJ export's vt
  EXPECT_FLOAT_EQ(uv[0], 0.0f);
  EXPECT_FLOAT_EQ(uv[1], 0.0f);
  EXPECT_FLOAT_EQ(uv[2 * 4], 1.0f);
  EXPECT_FLOAT_EQ(uv[2 * m.index(2, 3)], 0.5f);
  EXPECT_FLOAT_EQ(uv[2 * m.index(2, 3) + 1], 1.0f);
}

TEST(MeshBuffers, FillingAgainReusesTheBuffers) {
  const ClothModel m = small_cloth();
  const ClothState s = m.initial_state();
  std::vector<Vec3> normals;
  std::vector<float> v;
  fill_cloth_vertices(m, s, normals, v);
  const float* data = v.data();
  const Vec3* ndata = normals.data();
  fill_cloth_vertices(m, s, normals, v);
  EXPECT_EQ(v.data(), data);
  EXPECT_EQ(normals.data(), ndata);
}

TEST(MeshBuffers, WireframeGroupsSpringsByType) {
  const ClothModel m = small_cloth();
  const WireframeIndices w = build_wireframe_indices(m, m.initial_state());
  ASSERT_EQ(w.indices.size(), 2 * m.spring_count());
  std::uint32_t next = 0;
  for (int type = 0; type < spring_type_count; ++type) {
    EXPECT_EQ(w.by_type[type].first, next);
    EXPECT_EQ(w.by_type[type].count, 2 * m.spring_count(static_cast<SpringType>(type)));
    next += w.by_type[type].count;
  }
  // every line of a type's range is a spring of that type
  std::set<std::pair<int, int>> structural;
  for (std::size_t s = 0; s < m.spring_count(); ++s)
    if (m.spring_type[s] == SpringType::structural) structural.insert({m.spring_a[s], m.spring_b[s]});
  const IndexRange r = w.by_type[0];
  for (std::uint32_t k = r.first; k < r.first + r.count; k += 2)
    EXPECT_TRUE(structural.count({int(w.indices[k]), int(w.indices[k + 1])}));
}

TEST(MeshBuffers, EnabledRangesFollowTheToggles) {
  const ClothModel m = small_cloth();
  const WireframeIndices w = build_wireframe_indices(m, m.initial_state());
  SimParams p;
  EXPECT_EQ(enabled_ranges(w, p).size(), 3u);
  p.enable_shearing = false;
  const auto r = enabled_ranges(w, p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], w.by_type[0]);
  EXPECT_EQ(r[1], w.by_type[2]);
  p.enable_structural = p.enable_bending = false;
  EXPECT_TRUE(enabled_ranges(w, p).empty());
}

TEST(MeshBuffers, TriangleIndicesCoverTheGrid) {
  const ClothModel m = small_cloth();
  const auto t = build_triangle_indices(m, m.initial_state());
  EXPECT_EQ(t.size(), 3u * 2 * (5 - 1) * (4 - 1));
  for (auto i : t) EXPECT_LT(i, std::uint32_t(m.particle_count));
}

// One torn structural spring inside the grid: its line leaves the wireframe,
// and the two triangles it bounds (one each side) leave the surface.
TEST(MeshBuffers, TornSpringLeavesTheWireframeAndItsTwoTrianglesTheSurface) {
  const ClothModel m = small_cloth();
  ClothState s = m.initial_state();
  const int a = m.index(2, 1), b = m.index(1, 1);  // structural left, slot a
  const SpringSlot slot = spring_slot(m, a, b);
  ASSERT_TRUE(slot.valid());
  s.spring_alive[slot.family][slot.slot] = 0.0;
  s.torn_springs = 1;
  const WireframeIndices w = build_wireframe_indices(m, s);
  EXPECT_EQ(w.indices.size(), 2 * m.spring_count() - 2);
  EXPECT_EQ(w.by_type[0].count, 2 * m.spring_count(SpringType::structural) - 2);
  for (std::size_t k = 0; k < w.indices.size(); k += 2)
    EXPECT_FALSE(w.indices[k] == std::uint32_t(a) && w.indices[k + 1] == std::uint32_t(b));
  const auto t = build_triangle_indices(m, s);
  EXPECT_EQ(t.size(), 3u * (2 * (5 - 1) * (4 - 1) - 2));
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const std::set<std::uint32_t> corners{t[k], t[k + 1], t[k + 2]};
    EXPECT_FALSE(corners.count(a) && corners.count(b));
  }
}

TEST(MeshBuffers, SphereMeshIsOnTheUnitSphere) {
  const MeshData s = make_sphere_mesh(8, 12);
  ASSERT_EQ(s.vertices.size() % floats_per_vertex, 0u);
  const std::size_t n = s.vertices.size() / floats_per_vertex;
  EXPECT_EQ(n, 9u * 13u);
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &s.vertices[i * floats_per_vertex];
    EXPECT_NEAR(Eigen::Vector3f(p[0], p[1], p[2]).norm(), 1.0f, 1e-5f);
  }
  EXPECT_EQ(s.triangles.size(), 8u * 12u * 6u);
  for (auto i : s.triangles) EXPECT_LT(i, n);
  for (auto i : s.lines) EXPECT_LT(i, n);
  EXPECT_FALSE(s.lines.empty());
}

TEST(MeshBuffers, PlaneMeshLiesOnThePlaneAroundTheCentre) {
  Plane plane;
  plane.point = Vec3(0, -0.5, 0);
  plane.normal = Vec3(0, 1, 1).normalized();
  const Vec3 centre(0.5, 1.0, 0.5);
  const MeshData m = make_plane_mesh(plane, centre, 2.0, 4);
  const std::size_t n = m.vertices.size() / floats_per_vertex;
  ASSERT_EQ(n, 25u);
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &m.vertices[i * floats_per_vertex];
    const Vec3 q(p[0], p[1], p[2]);
    EXPECT_NEAR((q - plane.point).dot(plane.normal), 0.0, 1e-5);
    EXPECT_NEAR(Vec3(p[3], p[4], p[5]).dot(plane.normal), 1.0, 1e-6);
    mean += q / double(n);
  }
  const Vec3 projected = centre - plane.normal * plane.normal.dot(centre - plane.point);
  EXPECT_TRUE(mean.isApprox(projected, 1e-5));
  EXPECT_EQ(m.triangles.size(), 4u * 4u * 6u);
}

TEST(MeshBuffers, SphereMatrixPlacesTheUnitSphere) {
  Sphere s;
  s.origin = Vec3(0.5, 0.2, 0.5);
  s.radius = 0.2;
  const auto m = sphere_model_matrix(s);
  EXPECT_FLOAT_EQ(m[12], 0.5f);
  EXPECT_FLOAT_EQ(m[13], 0.2f);
  EXPECT_FLOAT_EQ(m[14], 0.5f);
  EXPECT_GT(m[0], 0.15f);
  EXPECT_LE(m[0], 0.2f);  // never larger than the real sphere
  EXPECT_EQ(m[0], m[5]);
  EXPECT_EQ(m[5], m[10]);
}

// The column-major matrix applied to p, in floats.
Vec3 transform_point(const std::array<float, 16>& m, const Vec3& p) {
  Vec3 out;
  for (int r = 0; r < 3; ++r) out[r] = m[r] * p.x() + m[4 + r] * p.y() + m[8 + r] * p.z() + m[12 + r];
  return out;
}

TEST(MeshBuffers, PoseMatricesPlaceMovingCollidersWhereTheirPoseIs) {
  Motion motion;
  motion.velocity = {0.2, 0, 0};
  motion.spin_axis = {0, 0, 1};
  motion.spin_rate = 1.0;
  const RigidPose pose = motion.pose({0.5, 0.2, 0.5}, 0.7);
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.3, -0.2, 1.5)})
    EXPECT_NEAR((transform_point(pose_model_matrix(pose), p) - pose.apply(p)).norm(), 0, 1e-6);
  // the sphere's unit mesh: a point on it lands on the posed sphere, 0.92 r from the posed origin
  Sphere s;
  s.origin = {0.5, 0.2, 0.5};
  s.radius = 0.2;
  const auto m = sphere_model_matrix(s, pose);
  const Vec3 centre = pose.apply(s.origin);
  EXPECT_NEAR((transform_point(m, Vec3::Zero()) - centre).norm(), 0, 1e-6);
  EXPECT_NEAR((transform_point(m, Vec3(0, 1, 0)) - centre).norm(), 0.92 * 0.2, 1e-6);
  EXPECT_NEAR((transform_point(m, Vec3(1, 0, 0)) - (centre + 0.92 * 0.2 * pose.rotation.col(0))).norm(), 0, 1e-6);
}

TEST(MeshBuffers, ClothSizeIsTheLargerSide) {
  EXPECT_DOUBLE_EQ(cloth_size(small_cloth()), 2.0);
}

TEST(MeshBuffers, FramingBoxHoldsTheClothAndTheGroundUnderIt) {
  // a horizontal cloth at y = 1 (the loader's default): from the ground up to it
  const ClothModel m = small_cloth();
  ClothState s = m.initial_state();
  Colliders none;
  Aabb box = framing_box(s, none);
  EXPECT_TRUE(box.lo.isApprox(Vec3(0, 0, 0))) << box.lo.transpose();
  EXPECT_TRUE(box.hi.isApprox(Vec3(2.0, 1.0, 1.5))) << box.hi.transpose();
  // a cloth below the ground still reaches up to it
  for (double& y : s.position[1]) y = -3.0;
  box = framing_box(s, none);
  EXPECT_DOUBLE_EQ(box.lo.y(), -3.0);
  EXPECT_DOUBLE_EQ(box.hi.y(), 0.0);
}

TEST(MeshBuffers, FramingBoxHoldsTheBoundedCollidersButNoPlane) {
  const ClothModel m = small_cloth();  // x 0 .. 2, y 1, z 0 .. 1.5
  const ClothState s = m.initial_state();
  Colliders c;
  c.spheres.push_back({Vec3(5, 0.5, 0.5), 0.5});
  Box turned;
  turned.center = Vec3(0, 0.5, -2);
  turned.half_extents = Vec3(1, 0.1, 0.1);
  turned.rotation = rotation_from_degrees(Vec3(0, 90, 0));  // its long axis along z
  c.boxes.push_back(turned);
  c.capsules.push_back({Vec3(0, 3, 0), Vec3(1, 3, 0), 0.25});
  c.planes.push_back({Vec3(0, -100, 0), Vec3(0, 1, 0)});
  const Aabb box = framing_box(s, c);
  EXPECT_NEAR(box.hi.x(), 5.5, 1e-12);   // the sphere
  EXPECT_NEAR(box.lo.z(), -3.0, 1e-12);  // the turned box's long axis
  EXPECT_NEAR(box.lo.x(), -0.25, 1e-12); // the capsule's end, not the box's short side (-0.1)
  EXPECT_NEAR(box.hi.y(), 3.25, 1e-12);  // the capsule
  EXPECT_NEAR(box.lo.y(), 0.0, 1e-12);   // the ground, not the plane far below
}

namespace {
// Positions and normals of a MeshData, vertex by vertex.
std::vector<std::pair<Vec3, Vec3>> vertices_of(const MeshData& m) {
  std::vector<std::pair<Vec3, Vec3>> out;
  for (std::size_t k = 0; k + floats_per_vertex <= m.vertices.size(); k += floats_per_vertex)
    out.push_back({Vec3(m.vertices[k], m.vertices[k + 1], m.vertices[k + 2]),
                   Vec3(m.vertices[k + 3], m.vertices[k + 4], m.vertices[k + 5])});
  return out;
}
}  // namespace

TEST(MeshBuffers, BoxMeshLiesOnTheOrientedBox) {
  const Box box{{1, 2, 3}, {0.5, 0.25, 1.0}, rotation_from_degrees({10, 30, 0}), 0.0};
  const MeshData m = make_box_mesh(box);
  EXPECT_EQ(m.triangles.size(), 36u);
  const auto v = vertices_of(m);
  ASSERT_EQ(v.size(), 24u);
  for (const auto& [p, n] : v) {
    const Vec3 local = box.rotation.transpose() * (p - box.center);
    EXPECT_NEAR((box.half_extents - local.cwiseAbs()).minCoeff(), 0.0, 1e-6);  // on a face
    EXPECT_LE((local.cwiseAbs() - box.half_extents).maxCoeff(), 1e-6);         // within the others
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    EXPECT_GT((p - box.center).dot(n), 0.0);  // outward
  }
}

TEST(MeshBuffers, CapsuleMeshIsRadiusFromTheAxis) {
  const Capsule c{{0, 0, 0}, {1, 1, 0}, 0.2, 0.0};
  const MeshData m = make_capsule_mesh(c, 16, 6);
  for (const auto& [p, n] : vertices_of(m)) {
    const Vec3 q = closest_on_segment(c.a, c.b, p);
    EXPECT_NEAR((p - q).norm(), 0.2, 1e-6);
    EXPECT_NEAR((p - q).normalized().dot(n), 1.0, 1e-5);
  }
  for (std::uint32_t i : m.triangles) EXPECT_LT(i, m.vertices.size() / floats_per_vertex);
}

TEST(MeshBuffers, ColliderMeshHasOneFlatTrianglePerFace) {
  const char* cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";
  const MeshCollider mesh = build_mesh_collider(parse_obj(cube, "cube.obj"), Vec3::Zero(), 1.0, 0.0, "cube.obj");
  const MeshData m = make_collider_mesh(mesh);
  EXPECT_EQ(m.triangles.size(), 36u);
  EXPECT_EQ(m.lines.size(), 72u);
  for (const auto& [p, n] : vertices_of(m)) EXPECT_GT((p - Vec3(0.5, 0.5, 0.5)).dot(n), 0.0);
}
