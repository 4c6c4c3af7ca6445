#include "clothsim/crossings.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "clothsim/bvh.h"
#include "clothsim/tearing.h"

namespace clothsim {

bool projects_inside(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // barycentric weights of the projection: signed areas of the sub-triangles over the whole
  const Vec3 n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (area2 == 0.0) return false;
  const double u = (c - b).cross(p - b).dot(n) / area2;
  const double v = (a - c).cross(p - c).dot(n) / area2;
  return u >= 0.0 && v >= 0.0 && 1.0 - u - v >= 0.0;
}

int count_crossings(const ClothModel& model, const ClothState& state) {
  const int n = model.particle_count;
  // masses sorted by the low x of their path, so each triangle scans only its x slab
  std::vector<Aabb> path(n);
  std::vector<int> order(n);
  double longest = 0.0;
  for (int i = 0; i < n; ++i) {
    path[i].grow(state.get(i));
    path[i].grow(state.get_last(i));
    longest = std::max(longest, path[i].hi.x() - path[i].lo.x());
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](int i, int j) { return path[i].lo.x() < path[j].lo.x(); });
  int crossings = 0;
  for (const auto& tri : model.triangles) {
    Aabb swept;
    for (int v : tri) {
      swept.grow(state.get(v));
      swept.grow(state.get_last(v));
    }
    const Vec3 a0 = state.get_last(tri[0]), b0 = state.get_last(tri[1]), c0 = state.get_last(tri[2]);
    const Vec3 a1 = state.get(tri[0]), b1 = state.get(tri[1]), c1 = state.get(tri[2]);
    const Vec3 n0 = (b0 - a0).cross(c0 - a0), n1 = (b1 - a1).cross(c1 - a1);
    auto first = std::lower_bound(order.begin(), order.end(), swept.lo.x() - longest,
                                  [&](int i, double x) { return path[i].lo.x() < x; });
    for (auto it = first; it != order.end() && path[*it].lo.x() <= swept.hi.x(); ++it) {
      const int v = *it;
      if (v == tri[0] || v == tri[1] || v == tri[2] || !path[v].overlaps(swept.lo, swept.hi)) continue;
      const double h0 = (state.get_last(v) - a0).dot(n0), h1 = (state.get(v) - a1).dot(n1);
      if (!((h0 < 0.0 && h1 > 0.0) || (h0 > 0.0 && h1 < 0.0))) continue;
      if (projects_inside(state.get_last(v), a0, b0, c0) && projects_inside(state.get(v), a1, b1, c1)) ++crossings;
    }
  }
  return crossings;
}

namespace {

// Six times the signed volume of the tetrahedron (a, b, c, d).
double volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) { return (b - a).cross(c - a).dot(d - a); }

std::vector<std::array<int, 2>> mesh_edges(const ClothModel& model, const ClothState& state) {
  std::vector<std::array<int, 2>> edges;
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    if (!triangle_intact(model, state, t)) continue;
    const auto& tri = model.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v)});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

bool segment_through_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double vp = volume6(a, b, c, p), vq = volume6(a, b, c, q);
  if (!((vp < 0.0 && vq > 0.0) || (vp > 0.0 && vq < 0.0))) return false;
  const double e0 = volume6(p, q, a, b), e1 = volume6(p, q, b, c), e2 = volume6(p, q, c, a);
  return (e0 > 0.0 && e1 > 0.0 && e2 > 0.0) || (e0 < 0.0 && e1 < 0.0 && e2 < 0.0);
}

int count_mesh_edges(const ClothModel& model, const ClothState& state) {
  return static_cast<int>(mesh_edges(model, state).size());
}

int count_edges_through_triangles(const ClothModel& model, const ClothState& state) {
  std::vector<int> intact;
  std::vector<Aabb> boxes;
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    if (!triangle_intact(model, state, t)) continue;
    Aabb box;
    for (int v : model.triangles[t]) box.grow(state.get(v));
    intact.push_back(static_cast<int>(t));
    boxes.push_back(box);
  }
  if (intact.empty()) return 0;
  Bvh bvh;
  bvh.build(boxes);
  int through = 0;
  for (const auto& edge : mesh_edges(model, state)) {
    const int u = edge[0], v = edge[1];  // not a structured binding: clang 14 cannot capture one below
    const Vec3 p = state.get(u), q = state.get(v);
    bool found = false;
    bvh.for_each_overlapping(p.cwiseMin(q), p.cwiseMax(q), [&](int k) {
      if (found) return;
      const auto& tri = model.triangles[intact[k]];
      if (tri[0] == u || tri[1] == u || tri[2] == u || tri[0] == v || tri[1] == v || tri[2] == v) return;
      found = segment_through_triangle(p, q, state.get(tri[0]), state.get(tri[1]), state.get(tri[2]));
    });
    through += found;
  }
  return through;
}

}  // namespace clothsim
