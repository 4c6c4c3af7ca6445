#include "clothsim_viewer/mesh_buffers.h"

#include <algorithm>
#include <cmath>

#include "clothsim/cloth_mesh.h"
#include "clothsim/tearing.h"

namespace clothsim {
namespace {

constexpr double pi = 3.14159265358979323846;

void push_vertex(std::vector<float>& v, const Vec3& p, const Vec3& n) {
  v.insert(v.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
}

}  // namespace

WireframeIndices build_wireframe_indices(const ClothModel& model, const ClothState& state) {
  WireframeIndices w;
  w.indices.reserve(2 * model.spring_count());
  for (int type = 0; type < spring_type_count; ++type) {
    w.by_type[type].first = static_cast<std::uint32_t>(w.indices.size());
    for (std::size_t s = 0; s < model.spring_count(); ++s) {
      if (static_cast<int>(model.spring_type[s]) != type || !is_spring_alive(model, state, s)) continue;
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

std::vector<float> build_cloth_uvs(const ClothModel& model) {
  std::vector<float> out;
  out.reserve(2 * model.uv.size());
  for (const Vec2& uv : model.uv) out.insert(out.end(), {float(uv.x()), float(uv.y())});
  return out;
}

std::vector<std::uint32_t> build_triangle_indices(const ClothModel& model, const ClothState& state) {
  std::vector<std::uint32_t> out;
  out.reserve(3 * model.triangles.size());
  for (std::size_t t = 0; t < model.triangles.size(); ++t)
    if (triangle_intact(model, state, t))
      for (int corner : model.triangles[t]) out.push_back(static_cast<std::uint32_t>(corner));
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

MeshData make_box_mesh(const Box& shape, double inset) {
  Box box = shape;
  for (int k = 0; k < 3; ++k) box.half_extents[k] = std::max(box.half_extents[k] - inset, 0.5 * box.half_extents[k]);
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      // the face's two in-plane axes, ordered so (u x v) points along the normal
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      const Vec3 n = sign * box.rotation.col(axis);
      const auto first = static_cast<std::uint32_t>(m.vertices.size() / floats_per_vertex);
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        Vec3 local = Vec3::Zero();
        local[axis] = sign * box.half_extents[axis];
        local[ua] = c[0] * box.half_extents[ua];
        local[va] = sign * c[1] * box.half_extents[va];
        push_vertex(m.vertices, box.center + box.rotation * local, n);
      }
      m.triangles.insert(m.triangles.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
      // the outline of each face (an edge shared by two faces is drawn twice)
      m.lines.insert(m.lines.end(), {first, first + 1, first + 1, first + 2, first + 2, first + 3, first + 3, first});
    }
  }
  return m;
}

MeshData make_capsule_mesh(const Capsule& shape, int slices, int stacks, double inset) {
  Capsule capsule = shape;
  capsule.radius = std::max(capsule.radius - inset, 0.5 * capsule.radius);
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 1);
  MeshData m;
  Vec3 axis = capsule.b - capsule.a;
  const double length = axis.norm();
  axis = length > 0 ? Vec3(axis / length) : Vec3(0, 1, 0);
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  // rings from the pole beyond a (theta = 0) to the pole beyond b (theta = pi):
  // stacks + 1 rings around a, then stacks + 1 around b (the cylinder joins them)
  const int rings = 2 * (stacks + 1);
  for (int r = 0; r < rings; ++r) {
    const bool at_b = r > stacks;
    const double theta = 0.5 * pi * (at_b ? 1.0 + double(r - stacks - 1) / stacks : double(r) / stacks);
    const Vec3 centre = at_b ? capsule.b : capsule.a;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * pi * j / slices;
      const Vec3 n = -std::cos(theta) * axis + std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v);
      push_vertex(m.vertices, centre + capsule.radius * n, n);
    }
  }
  auto at = [slices](int r, int j) { return static_cast<std::uint32_t>(r * (slices + 1) + j); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int j = 0; j < slices; ++j) {
      m.triangles.insert(m.triangles.end(), {at(r, j), at(r + 1, j), at(r + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {at(r, j), at(r + 1, j + 1), at(r, j + 1)});
      m.lines.insert(m.lines.end(), {at(r, j), at(r + 1, j)});
      if (r > 0) m.lines.insert(m.lines.end(), {at(r, j), at(r, j + 1)});
    }
  return m;
}

MeshData make_collider_mesh(const MeshCollider& mesh, double inset) {
  MeshData m;
  m.vertices.reserve(mesh.triangles.size() * 3 * floats_per_vertex);
  for (const MeshTriangle& t : mesh.triangles) {
    const auto first = static_cast<std::uint32_t>(m.vertices.size() / floats_per_vertex);
    const Vec3* corner[3] = {&t.a, &t.b, &t.c};
    for (int k = 0; k < 3; ++k)  // moved in along the vertex pseudonormal
      push_vertex(m.vertices, *corner[k] - inset * mesh.vertex_normal[t.vertex[k]].normalized(), t.normal);
    m.triangles.insert(m.triangles.end(), {first, first + 1, first + 2});
    m.lines.insert(m.lines.end(), {first, first + 1, first + 1, first + 2, first + 2, first});
  }
  return m;
}

std::array<float, 16> sphere_model_matrix(const Sphere& sphere, const RigidPose& pose) {
  // the original draws the sphere slightly smaller (0.92 r) so the cloth resting on it is
  // not hidden inside it; scale, then the pose's turn, then to the posed origin
  RigidPose placed;
  placed.rotation = pose.rotation * (sphere.radius * 0.92);
  placed.translation = pose.apply(sphere.origin);
  return pose_model_matrix(placed);
}

std::array<float, 16> pose_model_matrix(const RigidPose& pose) {
  std::array<float, 16> m{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c * 4 + r] = static_cast<float>(pose.rotation(r, c));  // column-major
  for (int r = 0; r < 3; ++r) m[12 + r] = static_cast<float>(pose.translation[r]);
  m[15] = 1;
  return m;
}

double cloth_size(const ClothModel& model) {
  const double size = std::max(model.width, model.height);
  return size > 0 && std::isfinite(size) ? size : 1.0;
}

Aabb framing_box(const ClothState& state, const Colliders& colliders) {
  Aabb box;
  for (int i = 0; i < state.particle_count(); ++i) box.grow(state.get(i));
  auto grow_around = [&](const Vec3& centre, const Vec3& half) { box.grow(centre - half), box.grow(centre + half); };
  for (const Sphere& s : colliders.spheres) grow_around(s.origin, Vec3::Constant(s.radius));
  // a rotated box reaches |R| h from its centre along each world axis
  for (const Box& b : colliders.boxes) grow_around(b.center, b.rotation.cwiseAbs() * b.half_extents);
  for (const Capsule& c : colliders.capsules)
    for (const Vec3& end : {c.a, c.b}) grow_around(end, Vec3::Constant(c.radius));
  for (const MeshCollider& m : colliders.meshes) box.grow(m.bvh.bounds());
  box.lo.y() = std::min(box.lo.y(), 0.0);
  box.hi.y() = std::max(box.hi.y(), 0.0);
  return box;
}

}  // namespace clothsim
