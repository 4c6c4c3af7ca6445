#include "clothsim/triangle_collision.h"

#include <cmath>
#include <utility>

namespace clothsim {

TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson, Real-Time Collision Detection, 5.1.5: which Voronoi region of
  // the triangle (corner, edge or face) p lies in, from six dot products.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, {1, 0, 0}, false};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, {0, 1, 0}, false};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, {1 - v, v, 0}, false};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, {0, 0, 1}, false};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, {1 - w, 0, w}, false};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0, 1 - w, w}, false};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return {a, {1, 0, 0}, false};  // a degenerate triangle has no face region
  const double v = vb / sum, w = vc / sum;
  return {a + v * ab + w * ac, {1 - v - w, v, w}, true};
}

namespace {

VertexTriangle lerp(const VertexTriangle& s, const VertexTriangle& e, double t) {
  return {s.p + t * (e.p - s.p), s.a + t * (e.a - s.a), s.b + t * (e.b - s.b), s.c + t * (e.c - s.c)};
}

// f(t) = k[0] + k[1] t + k[2] t^2 + k[3] t^3: the vertex's height over the
// moving triangle's plane, times twice its area (zero when coplanar).
struct Cubic {
  double k[4];
  double operator()(double t) const { return k[0] + t * (k[1] + t * (k[2] + t * k[3])); }
};

Cubic coplanarity_cubic(const VertexTriangle& s, const VertexTriangle& e) {
  const Vec3 x0 = s.p - s.a, e10 = s.b - s.a, e20 = s.c - s.a;
  const Vec3 dx = (e.p - e.a) - x0, de1 = (e.b - e.a) - e10, de2 = (e.c - e.a) - e20;
  const Vec3 n0 = e10.cross(e20), n1 = e10.cross(de2) + de1.cross(e20), n2 = de1.cross(de2);
  return {{x0.dot(n0), x0.dot(n1) + dx.dot(n0), x0.dot(n2) + dx.dot(n1), dx.dot(n2)}};
}

// The roots of f in [0, 1], increasing; returns how many (at most 3).
int roots_in_unit_interval(const Cubic& f, double root[3]) {
  // cut [0, 1] where f' = 3 k3 t^2 + 2 k2 t + k1 vanishes: f is monotone on each piece
  double cut[4] = {0.0};
  int cuts = 1;
  const double qa = 3.0 * f.k[3], qb = 2.0 * f.k[2], qc = f.k[1];
  auto add_cut = [&](double t) {
    if (t > 0.0 && t < 1.0) cut[cuts++] = t;
  };
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      add_cut((-qb - s) / (2.0 * qa));
      add_cut((-qb + s) / (2.0 * qa));
    }
  } else if (qb != 0.0) {
    add_cut(-qc / qb);
  }
  if (cuts == 3 && cut[2] < cut[1]) std::swap(cut[1], cut[2]);  // at most two inner cuts
  cut[cuts++] = 1.0;
  int found = 0;
  for (int k = 0; k + 1 < cuts; ++k) {
    double lo = cut[k], hi = cut[k + 1];
    double flo = f(lo);
    const double fhi = f(hi);
    if (flo == 0.0) {
      if (found == 0 || root[found - 1] != lo) root[found++] = lo;
      continue;
    }
    if ((flo < 0.0) == (fhi < 0.0) && fhi != 0.0) continue;
    for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {  // bisection: f changes sign on [lo, hi]
      const double mid = 0.5 * (lo + hi), fmid = f(mid);
      if ((fmid < 0.0) == (flo < 0.0) && fmid != 0.0) {
        lo = mid;
        flo = fmid;
      } else {
        hi = mid;
      }
    }
    root[found++] = hi;
  }
  return found;
}

}  // namespace

std::optional<SweptHit> vertex_triangle_sweep(const VertexTriangle& start, const VertexTriangle& end) {
  const Cubic f = coplanarity_cubic(start, end);
  if (f.k[0] == 0.0 && f.k[1] == 0.0 && f.k[2] == 0.0 && f.k[3] == 0.0) return std::nullopt;  // coplanar all along
  double root[3];
  const int count = roots_in_unit_interval(f, root);
  for (int r = 0; r < count; ++r) {
    const VertexTriangle at = lerp(start, end, root[r]);
    const TrianglePoint q = closest_point_on_triangle(at.p, at.a, at.b, at.c);
    if (q.interior) return SweptHit{root[r], q.weights};
  }
  return std::nullopt;
}

std::optional<TriangleContact> vertex_triangle_contact(const VertexTriangle& start, const VertexTriangle& end,
                                                       double gap, double ease) {
  const Vec3 n0 = (start.b - start.a).cross(start.c - start.a), n1 = (end.b - end.a).cross(end.c - end.a);
  if (n0.squaredNorm() == 0.0 || n1.squaredNorm() == 0.0) return std::nullopt;  // no plane, no side
  const Vec3 u0 = n0.normalized(), u1 = n1.normalized();
  const double h0 = (start.p - start.a).dot(u0), h1 = (end.p - end.a).dot(u1);
  const double side = h0 > 0.0 ? 1.0 : h0 < 0.0 ? -1.0 : (h1 >= 0.0 ? 1.0 : -1.0);
  const TrianglePoint q = closest_point_on_triangle(end.p, end.a, end.b, end.c);
  Vec3 weights = q.weights;
  if (side * h1 < 0.0) {
    // changed side: a crossing only if the path went through the interior, not round an edge
    const std::optional<SweptHit> hit = vertex_triangle_sweep(start, end);
    if (!hit) return std::nullopt;
    if (!q.interior) weights = hit->weights;  // push back where it went through
  } else if (!q.interior) {
    return std::nullopt;  // beside the triangle: its neighbours (or the point test) answer
  }
  const Vec3 met = weights[0] * end.a + weights[1] * end.b + weights[2] * end.c;
  const double d1 = side * (end.p - met).dot(u1);
  const double d0 = std::abs(h0);
  const double target = d0 >= gap ? gap : d0 + (gap - d0) * ease;
  if (d1 >= target) return std::nullopt;
  return TriangleContact{side * u1, weights, target - d1};
}

ContactMoves resolve_contact(const TriangleContact& contact, double vertex_inverse_mass,
                             const std::array<double, 3>& corner_inverse_mass) {
  ContactMoves moves;
  const Vec3& w = contact.weights;
  double denominator = vertex_inverse_mass;
  for (int i = 0; i < 3; ++i) denominator += corner_inverse_mass[i] * w[i] * w[i];
  if (denominator <= 0.0) return moves;
  const Vec3 step = contact.normal * (contact.depth / denominator);
  moves.vertex = vertex_inverse_mass * step;
  for (int i = 0; i < 3; ++i) moves.corner[i] = -corner_inverse_mass[i] * w[i] * step;
  return moves;
}

}  // namespace clothsim
