#pragma once
// CPU-side vertex and index arrays for the renderer: the cloth surface, its
// springs grouped by type for the wireframe, and meshes of the colliders.
// No GL here, so the mesh and normal computation is tested without a window.
#include <array>
#include <cstdint>
#include <vector>

#include "clothsim/bvh.h"
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/colliders.h"
#include "clothsim/sim_params.h"

namespace clothsim {

// Interleaved vertex layout shared by every mesh: position xyz, normal xyz.
inline constexpr int floats_per_vertex = 6;

struct IndexRange {
  std::uint32_t first = 0;  // index of the first element in the index array
  std::uint32_t count = 0;  // number of indices
  bool operator==(const IndexRange&) const = default;
};

// The intact springs (tearing.h) as GL_LINES indices, sorted by type so each
// type is one contiguous range: the index buffer changes only when springs
// tear, toggling a type only changes which ranges are drawn.
struct WireframeIndices {
  std::vector<std::uint32_t> indices;
  std::array<IndexRange, spring_type_count> by_type;
};
WireframeIndices build_wireframe_indices(const ClothModel& model, const ClothState& state);
// The ranges of the spring types `params` enables, in type order.
std::vector<IndexRange> enabled_ranges(const WireframeIndices& wireframe, const SimParams& params);

// The cloth's texture coordinates, u v per mass (ClothModel::uv as floats): a
// separate, static buffer, as only the cloth is textured.
std::vector<float> build_cloth_uvs(const ClothModel& model);

// GL_TRIANGLES indices of the cloth surface: its intact triangles.
std::vector<std::uint32_t> build_triangle_indices(const ClothModel& model, const ClothState& state);

// Fills `vertices` (particle_count * floats_per_vertex floats) with the current
// positions and per-vertex normals (compute_vertex_normals). `normals` is scratch;
// both keep their capacity between calls, so a frame allocates nothing.
void fill_cloth_vertices(const ClothModel& model, const ClothState& state, std::vector<Vec3>& normals,
                         std::vector<float>& vertices);

// A static mesh in the interleaved layout, with both triangle and line indices.
struct MeshData {
  std::vector<float> vertices;
  std::vector<std::uint32_t> triangles;  // GL_TRIANGLES
  std::vector<std::uint32_t> lines;      // GL_LINES, for the wireframe mode
};
// Unit sphere at the origin, `stacks` latitude bands and `slices` longitude segments.
MeshData make_sphere_mesh(int stacks, int slices);
// A square of side 2 * half_size on the plane, centred on the projection of
// `centre` onto it, split into grid x grid cells (lines along the cell edges).
MeshData make_plane_mesh(const Plane& plane, const Vec3& centre, double half_size, int grid);

// Shapes are drawn `inset` (m) inside their surface: the renderer passes half
// the cloth's thickness, so the cloth, which rests on the real surface, is
// not cut by the shape between its masses (the sphere's 0.92 r, for shapes).
// The oriented box in world space: 4 vertices per face with the face's normal,
// 12 triangles, its 12 edges as lines.
MeshData make_box_mesh(const Box& box, double inset = 0.0);
// The capsule in world space: a cylinder of `slices` segments around a-b and two
// hemispheres of `stacks` bands each, normals pointing away from the axis.
MeshData make_capsule_mesh(const Capsule& capsule, int slices, int stacks, double inset = 0.0);
// The collider's triangles in world space, flat-shaded (3 vertices per
// triangle, its face normal), each triangle's edges as lines.
MeshData make_collider_mesh(const MeshCollider& mesh, double inset = 0.0);

// Model matrix (column-major 4x4 floats) placing the unit sphere mesh on `sphere`,
// moved by `pose` (its motion's pose now; identity for a static sphere).
std::array<float, 16> sphere_model_matrix(const Sphere& sphere, const RigidPose& pose = {});
// The model matrix of a rigid pose (column-major 4x4 floats): where a moving
// collider's world-space mesh, made at its base pose, is drawn now.
std::array<float, 16> pose_model_matrix(const RigidPose& pose);

// The cloth's extent for camera framing: max(width, height) (m), or 1 when that is not positive.
double cloth_size(const ClothModel& model);
// What the camera frames when a scene opens: the cloth's masses, the bounded
// colliders (spheres, boxes, capsules, meshes at their start poses; planes
// are unbounded) and, under them, the ground at y = 0 that the cloth falls
// towards (as the original assumes).
Aabb framing_box(const ClothState& state, const Colliders& colliders);

}  // namespace clothsim
