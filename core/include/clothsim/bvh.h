#pragma once
// A bounding-volume hierarchy: an axis-aligned box tree over primitives, built
// once (median split on the longest axis of the centroids), queried without
// allocation (a fixed stack; the median split keeps the depth at log2(n)).
#include <algorithm>
#include <limits>
#include <vector>

#include "clothsim/vec3.h"

namespace clothsim {

struct Aabb {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo;
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool overlaps(const Vec3& qlo, const Vec3& qhi) const {
    return (lo.array() <= qhi.array()).all() && (qlo.array() <= hi.array()).all();
  }
  // squared distance from p to the box (0 inside)
  double squared_distance(const Vec3& p) const {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
  }
};

struct BvhNode {
  Aabb box;
  int first = 0;  // leaf: first entry of Bvh::order; inner: index of the right child (left is this + 1)
  int count = 0;  // leaf: number of primitives (> 0); inner: 0
};

class Bvh {
 public:
  static constexpr int leaf_size = 4;
  static constexpr int max_depth = 64;

  // Builds over one box per primitive; primitive k is boxes[k].
  void build(const std::vector<Aabb>& boxes);
  bool empty() const { return nodes_.empty(); }
  const Aabb& bounds() const { return nodes_.front().box; }
  const std::vector<BvhNode>& nodes() const { return nodes_; }
  // Primitive ids in leaf order.
  const std::vector<int>& order() const { return order_; }

  // Calls visit(primitive) for each primitive whose leaf box overlaps [lo, hi].
  template <class Visit>
  void for_each_overlapping(const Vec3& lo, const Vec3& hi, Visit&& visit) const {
    if (nodes_.empty()) return;
    int stack[max_depth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const BvhNode& n = nodes_[stack[--top]];
      if (!n.box.overlaps(lo, hi)) continue;
      if (n.count > 0) {
        for (int k = 0; k < n.count; ++k) visit(order_[n.first + k]);
        continue;
      }
      const int self = static_cast<int>(&n - nodes_.data());
      stack[top++] = n.first;
      stack[top++] = self + 1;
    }
  }

  // Nearest-primitive search: distance2(primitive) gives the squared distance
  // from the query point to that primitive (recording what the caller needs);
  // nodes farther than the best so far are skipped, the nearer child first.
  // Returns the best squared distance (infinity for an empty tree).
  template <class Distance2>
  double nearest(const Vec3& p, Distance2&& distance2) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    int stack[max_depth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const int index = stack[--top];
      const BvhNode& n = nodes_[index];
      if (n.box.squared_distance(p) >= best) continue;
      if (n.count > 0) {
        for (int k = 0; k < n.count; ++k) best = std::min(best, distance2(order_[n.first + k], best));
        continue;
      }
      const int left = index + 1, right = n.first;
      const double dl = nodes_[left].box.squared_distance(p), dr = nodes_[right].box.squared_distance(p);
      // push the farther first so the nearer is searched first
      if (dl <= dr) {
        stack[top++] = right;
        stack[top++] = left;
      } else {
        stack[top++] = left;
        stack[top++] = right;
      }
    }
    return best;
  }

 private:
  int build_node(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centres, int begin, int end, int depth);
  std::vector<BvhNode> nodes_;
  std::vector<int> order_;
};

}  // namespace clothsim
