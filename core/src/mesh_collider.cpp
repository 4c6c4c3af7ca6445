// Mesh colliders: building (weld, closedness, orientation, pseudonormals, BVH)
// and the per-mass queries (closest point, inside test, collision response).
#include "clothsim/mesh_collider.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

// The closest point of triangle abc to p, and which feature holds it
// (Ericson, Real-Time Collision Detection, 5.1.5): 0 the face, 1..3 vertex
// a, b, c, 4..6 edge ab, bc, ca.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return feature = 1, a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return feature = 2, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return feature = 4, a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return feature = 3, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return feature = 6, a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return feature = 5, b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  feature = 0;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Segment p + t (q - p), t in [0, 1], against triangle abc (Moller-Trumbore);
// returns t or a negative number for no hit.
double segment_hits_triangle(const Vec3& p, const Vec3& q, const MeshTriangle& tri) {
  const Vec3 dir = q - p, e1 = tri.b - tri.a, e2 = tri.c - tri.a;
  const Vec3 h = dir.cross(e2);
  const double det = e1.dot(h);
  if (det == 0.0) return -1.0;  // parallel
  const double inv = 1.0 / det;
  const Vec3 s = p - tri.a;
  const double u = inv * s.dot(h);
  if (u < 0.0 || u > 1.0) return -1.0;
  const Vec3 qv = s.cross(e1);
  const double v = inv * dir.dot(qv);
  if (v < 0.0 || u + v > 1.0) return -1.0;
  const double t = inv * e2.dot(qv);
  return t >= 0.0 && t <= 1.0 ? t : -1.0;
}

double angle_between(const Vec3& u, const Vec3& v) { return std::atan2(u.cross(v).norm(), u.dot(v)); }

}  // namespace

MeshCollider build_mesh_collider(const TriangleMesh& mesh, const Vec3& offset, double scale, double friction,
                                 const std::string& source) {
  auto fail = [&](int triangle, const std::string& message) -> void {
    throw SceneError(source, triangle >= 0 ? "line " + std::to_string(mesh.triangle_line[triangle]) : "", message);
  };
  // weld vertices at the same position (files often repeat them along seams)
  std::map<std::array<double, 3>, int> unique;
  std::vector<int> weld(mesh.vertices.size());
  std::vector<Vec3> vertices;
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const Vec3 v = scale * mesh.vertices[k] + offset;
    const auto [it, inserted] = unique.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(v);
    weld[k] = it->second;
  }
  std::vector<std::array<int, 3>> tris(mesh.triangles.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) tris[t][k] = weld[mesh.triangles[t][k]];
    const Vec3 &a = vertices[tris[t][0]], &b = vertices[tris[t][1]], &c = vertices[tris[t][2]];
    if (!((b - a).cross(c - a).norm() > 0.0))
      fail(static_cast<int>(t), "degenerate face (its corners are on one line or repeated)");
  }
  // closed and consistently oriented: each directed edge once, with its reverse once
  std::map<std::pair<int, int>, int> directed;  // edge -> triangle
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> e{tris[t][k], tris[t][(k + 1) % 3]};
      if (!directed.emplace(e, static_cast<int>(t)).second)
        fail(static_cast<int>(t), "the mesh is not a consistently oriented closed surface: this face and the face "
                                  "on line " + std::to_string(mesh.triangle_line[directed[e]]) +
                                  " use an edge in the same direction (or a third face shares it)");
    }
  for (const auto& [e, t] : directed)
    if (!directed.count({e.second, e.first}))
      fail(t, "the mesh is not closed: an edge of this face belongs to no other face");
  // outward: a positive enclosed volume (divergence theorem: V = sum a.(b x c) / 6)
  double volume = 0.0;
  Aabb all;
  for (const auto& tri : tris) volume += vertices[tri[0]].dot(vertices[tri[1]].cross(vertices[tri[2]])) / 6.0;
  for (const Vec3& v : vertices) all.grow(v);
  const double extent = (all.hi - all.lo).maxCoeff();
  if (!(std::abs(volume) > 1e-9 * extent * extent * extent)) fail(-1, "the mesh encloses no volume");
  if (volume < 0)
    for (auto& tri : tris) std::swap(tri[1], tri[2]);

  MeshCollider out;
  out.source = source;
  out.friction = friction;
  std::vector<MeshTriangle> unordered(tris.size());
  out.vertex_normal.assign(vertices.size(), Vec3::Zero());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    MeshTriangle& m = unordered[t];
    m.vertex = tris[t];
    m.a = vertices[tris[t][0]];
    m.b = vertices[tris[t][1]];
    m.c = vertices[tris[t][2]];
    m.normal = (m.b - m.a).cross(m.c - m.a).normalized();
    const Vec3* corner[3] = {&m.a, &m.b, &m.c};
    for (int k = 0; k < 3; ++k) {  // angle-weighted vertex pseudonormals
      const Vec3& p = *corner[k];
      out.vertex_normal[m.vertex[k]] += angle_between(*corner[(k + 1) % 3] - p, *corner[(k + 2) % 3] - p) * m.normal;
    }
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {  // edge pseudonormal: this face's normal plus its neighbour's
      const int neighbour = directed.at({tris[t][(k + 1) % 3], tris[t][k]});
      unordered[t].edge_normal[k] = unordered[t].normal + unordered[neighbour].normal;
    }
  std::vector<Aabb> boxes(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    boxes[t].grow(unordered[t].a);
    boxes[t].grow(unordered[t].b);
    boxes[t].grow(unordered[t].c);
  }
  out.bvh.build(boxes);
  // store the triangles in the BVH's leaf order, so a leaf's triangles sit together
  std::vector<Aabb> ordered_boxes(tris.size());
  out.triangles.resize(tris.size());
  for (std::size_t k = 0; k < tris.size(); ++k) {
    out.triangles[k] = unordered[out.bvh.order()[k]];
    ordered_boxes[k] = boxes[out.bvh.order()[k]];
  }
  out.bvh.build(ordered_boxes);  // same tree, now with primitive k = triangles[k]
  return out;
}

MeshPoint mesh_closest_point(const MeshCollider& mesh, const Vec3& p) {
  MeshPoint best;
  int best_feature = 0;
  best.distance2 = mesh.bvh.nearest(p, [&](int t, double best_so_far) {
    const MeshTriangle& tri = mesh.triangles[t];
    int feature = 0;
    const Vec3 c = closest_on_triangle(p, tri.a, tri.b, tri.c, feature);
    const double d2 = (p - c).squaredNorm();
    if (d2 < best_so_far) {
      best.point = c;
      best.triangle = t;
      best_feature = feature;
    }
    return d2;
  });
  if (best.triangle < 0) return best;
  const MeshTriangle& tri = mesh.triangles[best.triangle];
  if (best_feature == 0) best.pseudonormal = tri.normal;
  else if (best_feature <= 3) best.pseudonormal = mesh.vertex_normal[tri.vertex[best_feature - 1]];
  else best.pseudonormal = tri.edge_normal[best_feature - 4];
  return best;
}

bool mesh_contains(const MeshCollider& mesh, const Vec3& p) {
  if (mesh.bvh.empty() || mesh.bvh.bounds().squared_distance(p) > 0.0) return false;
  const MeshPoint c = mesh_closest_point(mesh, p);
  return (p - c.point).dot(c.pseudonormal) <= 0.0;
}

Vec3 collide_mesh(const MeshCollider& mesh, const Vec3& position, const Vec3& last_position,
                  Friction friction) {
  if (mesh.bvh.empty()) return position;
  const Vec3 lo = position.cwiseMin(last_position), hi = position.cwiseMax(last_position);
  if (!mesh.bvh.bounds().overlaps(lo, hi)) return position;
  // entered through a face this step: back to the first such hit, on the side it came from
  const Vec3 motion = position - last_position;
  double first = 2.0;
  int hit = -1;
  mesh.bvh.for_each_overlapping(lo, hi, [&](int t) {
    const MeshTriangle& tri = mesh.triangles[t];
    if (motion.dot(tri.normal) >= 0.0) return;  // leaving or sliding along: not an entry
    const double s = segment_hits_triangle(last_position, position, tri);
    if (s >= 0.0 && s < first) {
      first = s;
      hit = t;
    }
  });
  if (hit >= 0) {
    // as for the plane: the tangent point is the mass projected onto the face's plane
    const MeshTriangle& tri = mesh.triangles[hit];
    const Vec3 surface = position - (position - tri.a).dot(tri.normal) * tri.normal;
    return collision_response(last_position, surface, tri.normal, friction);
  }
  // inside (or on): out to the closest surface point
  if (mesh.bvh.bounds().squared_distance(position) > 0.0) return position;
  const MeshPoint c = mesh_closest_point(mesh, position);
  const Vec3 out = c.point - position;
  if (out.dot(c.pseudonormal) < 0.0) return position;  // outside: (p - c) along the pseudonormal
  // distance 0 (on the surface): the pseudonormal gives the way out
  const Vec3 outward = c.distance2 > 0.0 ? out.normalized() : c.pseudonormal.normalized();
  return collision_response(last_position, c.point, outward, friction);
}

}  // namespace clothsim
