#include "clothsim/robust_self_collision.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "clothsim/bvh.h"
#include "clothsim/triangle_collision.h"

namespace clothsim {

RobustSelfCollisionWorkspace::RobustSelfCollisionWorkspace(const ClothModel& model) {
  vertex_hash.reserve(model.particle_count);
  for (const auto& tri : model.triangles)
    for (int k = 0; k < 3; ++k)
      box = std::max(box, (model.rest_position[tri[k]] - model.rest_position[tri[(k + 1) % 3]]).norm());
  box *= 2.0;  // about a query's extent (a triangle and its reach): few boxes per query, few masses per box
}

namespace {

double inverse_mass(const ClothModel& model, int i) { return model.pinned[i] ? 0.0 : 1.0; }

void add(ClothState& state, int i, const Vec3& move) {
  for (int axis = 0; axis < 3; ++axis) state.position[axis][i] += move[axis];
}

// One triangle's planes at the start and end of the step and its end edges,
// for a first look that rejects most masses with a few dot products (up to
// rounding, vertex_triangle_contact would find no contact for them):
// - a mass that stays on its side, further than the gap or not over the triangle;
// - a mass that changed side (or lies in the plane, as the cloth's own
//   neighbours do when it lies flat) so far outside an edge that it cannot
//   have been over the triangle during the step: it moved at most
//   |p1 - p0| and the edge at most the largest corner move.
struct TriangleFrame {
  TriangleFrame(const ClothState& state, const std::array<int, 3>& tri) {
    a0 = state.get_last(tri[0]);
    u0 = (state.get_last(tri[1]) - a0).cross(state.get_last(tri[2]) - a0).normalized();
    corner_move = 0.0;
    for (int k = 0; k < 3; ++k) {
      corner[k] = state.get(tri[k]);
      corner_move = std::max(corner_move, (corner[k] - state.get_last(tri[k])).norm());
    }
    u1 = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
    for (int k = 0; k < 3; ++k) inward[k] = u1.cross(corner[(k + 1) % 3] - corner[k]).normalized();
  }
  // How far p lies outside the triangle's end edges (<= 0: over the triangle).
  double outside(const Vec3& p) const {
    double d = 0.0;
    for (int k = 0; k < 3; ++k) d = std::max(d, -(p - corner[k]).dot(inward[k]));
    return d;
  }
  bool may_touch(const Vec3& p0, const Vec3& p1, double gap) const {
    const double h0 = (p0 - a0).dot(u0), h1 = (p1 - corner[0]).dot(u1);
    const bool same_side = (h0 > 0.0 && h1 > 0.0) || (h0 < 0.0 && h1 < 0.0);
    if (same_side) return std::abs(h1) < gap && !(outside(p1) > 0.0);
    return !(outside(p1) > (p1 - p0).norm() + corner_move);
  }
  Vec3 a0, u0, u1;
  Vec3 corner[3];
  Vec3 inward[3];  // unit, in the end plane, perpendicular to edge k, pointing into the triangle
  double corner_move;  // m, the largest move of a corner this step
};

// The contact of mass v with triangle tri, applied at once. Returns whether anything moved.
bool collide_pair(const ClothModel& model, ClothState& state, int v, const std::array<int, 3>& tri, double gap,
                  double ease) {
  const VertexTriangle start{state.get_last(v), state.get_last(tri[0]), state.get_last(tri[1]),
                             state.get_last(tri[2])};
  const VertexTriangle end{state.get(v), state.get(tri[0]), state.get(tri[1]), state.get(tri[2])};
  const std::optional<TriangleContact> contact = vertex_triangle_contact(start, end, gap, ease);
  if (!contact) return false;
  const ContactMoves moves = resolve_contact(
      *contact, inverse_mass(model, v),
      {inverse_mass(model, tri[0]), inverse_mass(model, tri[1]), inverse_mass(model, tri[2])});
  add(state, v, moves.vertex);
  for (int k = 0; k < 3; ++k) add(state, tri[k], moves.corner[k]);
  return true;
}

}  // namespace

void robust_self_collide(const ClothModel& model, const SimParams& params, ClothState& state,
                         RobustSelfCollisionWorkspace& ws) {
  const int n = model.particle_count;
  if (model.triangles.empty() || !(ws.box > 0.0)) return;
  const double gap = model.thickness;
  const double ease = 1.0 / params.simulation_steps;
  double max_move2 = 0.0;
  for (int i = 0; i < n; ++i) max_move2 = std::max(max_move2, (state.get(i) - state.get_last(i)).squaredNorm());
  if (!std::isfinite(max_move2)) return;  // an exploded cloth: check_stability reports it
  // A mass that can meet a triangle this step was hashed within `reach` of the
  // triangle's swept box: its path, the gap, and the pushes of earlier contacts.
  const double reach = 2.0 * gap + 2.0 * std::sqrt(max_move2);
  const Vec3 box3 = Vec3::Constant(ws.box);
  ws.vertex_hash.build(state.position, box3);
  const int* entries = ws.vertex_hash.entries().data();
  const double* hx = ws.vertex_hash.sorted_position()[0].data();
  const double* hy = ws.vertex_hash.sorted_position()[1].data();
  const double* hz = ws.vertex_hash.sorted_position()[2].data();
  // Triangles two at a time (a grid cell's pair): one hash query serves both.
  const int triangle_count = static_cast<int>(model.triangles.size());
  for (int first = 0; first < triangle_count; first += 2) {
    const int count = std::min(2, triangle_count - first);
    Aabb swept[2], query;
    std::optional<TriangleFrame> frame[2];
    for (int t = 0; t < count; ++t) {
      const auto& tri = model.triangles[first + t];
      for (int k = 0; k < 3; ++k) {
        swept[t].grow(state.get(tri[k]));
        swept[t].grow(state.get_last(tri[k]));
      }
      query.grow(swept[t]);
      frame[t].emplace(state, tri);
    }
    auto visit = [&](int v) {
      const Vec3 p0 = state.get_last(v);
      Vec3 p1 = state.get(v);
      Vec3 path_lo = p0.cwiseMin(p1), path_hi = p0.cwiseMax(p1);
      for (int t = 0; t < count; ++t) {
        const auto& tri = model.triangles[first + t];
        if (v == tri[0] || v == tri[1] || v == tri[2]) continue;
        if (!((path_lo.array() <= swept[t].hi.array() + 2.0 * gap).all() &&
              (swept[t].lo.array() - 2.0 * gap <= path_hi.array()).all()))
          continue;
        if (!frame[t]->may_touch(p0, p1, gap)) continue;
        if (collide_pair(model, state, v, tri, gap, ease)) {
          for (int u = 0; u < count; ++u) frame[u].emplace(state, model.triangles[first + u]);  // corners moved
          p1 = state.get(v);  // and so did v
          path_lo = p0.cwiseMin(p1), path_hi = p0.cwiseMax(p1);
        }
      }
    };
    // first by the position at build, read in bucket order: the mass's path
    // lies within the largest move (and its pushes so far) of it
    const Vec3 hashed_lo = query.lo.array() - reach, hashed_hi = query.hi.array() + reach;
    auto visit_entry = [&](int e) {
      if (hx[e] < hashed_lo.x() || hx[e] > hashed_hi.x() || hy[e] < hashed_lo.y() || hy[e] > hashed_hi.y() ||
          hz[e] < hashed_lo.z() || hz[e] > hashed_hi.z())
        return;
      visit(entries[e]);
    };
    const Vec3 lo = ((query.lo.array() - reach) / ws.box).floor(), hi = ((query.hi.array() + reach) / ws.box).floor();
    const Vec3 span = hi - lo + Vec3::Ones();
    if (span.prod() > n) {  // a huge query: every mass is cheaper than every box
      for (int v = 0; v < n; ++v) visit(v);
      continue;
    }
    for (double z = lo.z(); z <= hi.z(); ++z)
      for (double y = lo.y(); y <= hi.y(); ++y)
        for (double x = lo.x(); x <= hi.x(); ++x)
          ws.vertex_hash.for_each_entry_in_box(
              cell_key((x + 0.5) * ws.box, (y + 0.5) * ws.box, (z + 0.5) * ws.box, box3), visit_entry);
  }
}

}  // namespace clothsim
