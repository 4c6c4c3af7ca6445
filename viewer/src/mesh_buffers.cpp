#include "clothsim_viewer/mesh_buffers.h"

#include <algorithm>
#include <cmath>

#include "clothsim/cloth_mesh.h"

namespace clothsim {
namespace {

constexpr double pi = 3.14159265358979323846;

void push_vertex(std::vector<float>& v, const Vec3& p, const Vec3& n) {
  v.insert(v.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
}

}  // namespace

WireframeIndices build_wireframe_indices(const ClothModel& model) {
  WireframeIndices w;
  w.indices.reserve(2 * model.spring_count());
  for (int type = 0; type < spring_type_count; ++type) {
    w.by_type[type].first = static_cast<std::uint32_t>(w.indices.size());
    for (std::size_t s = 0; s < model.spring_count(); ++s) {
      if (static_cast<int>(model.spring_type[s]) != type) continue;
      w.indices.push_back(static_cast<std::uint32_t>(model.spring_a[s]));
      w.indices.push_back(static_cast<std::uint32_t>(model.spring_b[s]));
    }
    w.by_type[type].count = static_cast<std::uint32_t>(w.indices.size()) - w.by_type[type].first;
  }
  return w;
}

std::vector<IndexRange> enabled_ranges(const WireframeIndices& wireframe, const SimParams& params) {
  std::vector<IndexRange> out;
  for (int type = 0; type < spring_type_count; ++type)
    if (params.spring_type_enabled(type) && wireframe.by_type[type].count > 0) out.push_back(wireframe.by_type[type]);
  return out;
}

std::vector<std::uint32_t> build_triangle_indices(const ClothModel& model) {
  std::vector<std::uint32_t> out;
  out.reserve(3 * model.triangles.size());
  for (const auto& tri : model.triangles)
    for (int corner : tri) out.push_back(static_cast<std::uint32_t>(corner));
  return out;
}

void fill_cloth_vertices(const ClothModel& model, const ClothState& state, std::vector<Vec3>& normals,
                         std::vector<float>& vertices) {
  compute_vertex_normals(model, state, normals);
  vertices.resize(static_cast<std::size_t>(model.particle_count) * floats_per_vertex);
  float* out = vertices.data();
  for (int i = 0; i < model.particle_count; ++i, out += floats_per_vertex) {
    for (int axis = 0; axis < 3; ++axis) {
      out[axis] = static_cast<float>(state.position[axis][i]);
      out[3 + axis] = static_cast<float>(normals[i][axis]);
    }
  }
}

MeshData make_sphere_mesh(int stacks, int slices) {
  stacks = std::max(stacks, 2);
  slices = std::max(slices, 3);
  MeshData m;
  // (stacks + 1) rings of (slices + 1) vertices, the seam duplicated
  for (int i = 0; i <= stacks; ++i) {
    const double theta = pi * i / stacks;  // from the north pole
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * pi * j / slices;
      const Vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      push_vertex(m.vertices, p, p);
    }
  }
  auto at = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      m.lines.insert(m.lines.end(), {at(i, j), at(i + 1, j)});  // meridian segment
      if (i > 0) m.lines.insert(m.lines.end(), {at(i, j), at(i, j + 1)});  // parallel segment
    }
  }
  return m;
}

MeshData make_plane_mesh(const Plane& plane, const Vec3& centre, double half_size, int grid) {
  grid = std::max(grid, 1);
  const Vec3 n = plane.normal.normalized();
  const Vec3 origin = centre - n * n.dot(centre - plane.point);  // projection of the centre
  // any unit vector not parallel to n gives the in-plane axes
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = n.cross(helper).normalized();
  const Vec3 v = n.cross(u);
  MeshData m;
  for (int i = 0; i <= grid; ++i) {
    for (int j = 0; j <= grid; ++j) {
      const double a = -half_size + 2 * half_size * i / grid, b = -half_size + 2 * half_size * j / grid;
      push_vertex(m.vertices, origin + a * u + b * v, n);
    }
  }
  auto at = [grid](int i, int j) { return static_cast<std::uint32_t>(i * (grid + 1) + j); };
  for (int i = 0; i <= grid; ++i) {
    for (int j = 0; j <= grid; ++j) {
      if (i < grid && j < grid) {
        m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
      if (i < grid) m.lines.insert(m.lines.end(), {at(i, j), at(i + 1, j)});
      if (j < grid) m.lines.insert(m.lines.end(), {at(i, j), at(i, j + 1)});
    }
  }
  return m;
}

std::array<float, 16> sphere_model_matrix(const Sphere& sphere) {
  // the original draws the sphere slightly smaller (0.92 r) so the cloth resting on it is
  // not hidden inside it; column-major scale then translate
  const float r = static_cast<float>(sphere.radius * 0.92);
  return {r, 0, 0, 0, 0, r, 0, 0, 0, 0, r, 0,
          float(sphere.origin.x()), float(sphere.origin.y()), float(sphere.origin.z()), 1};
}

double cloth_size(const ClothModel& model) {
  const double size = std::max(model.width, model.height);
  return size > 0 && std::isfinite(size) ? size : 1.0;
}

}  // namespace clothsim
