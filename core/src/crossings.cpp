#include "clothsim/crossings.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "clothsim/bvh.h"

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

}  // namespace clothsim
