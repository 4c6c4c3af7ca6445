// Builds the box tree: each node splits its primitives at the median centroid
// along the longest axis of the centroids' extent, down to leaf_size per leaf.
#include "clothsim/bvh.h"

#include <numeric>

namespace clothsim {

void Bvh::build(const std::vector<Aabb>& boxes) {
  nodes_.clear();
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (boxes.empty()) return;
  std::vector<Vec3> centres(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) centres[k] = 0.5 * (boxes[k].lo + boxes[k].hi);
  nodes_.reserve(2 * boxes.size() / leaf_size + 2);
  build_node(boxes, centres, 0, static_cast<int>(boxes.size()), 0);
}

int Bvh::build_node(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centres, int begin, int end,
                    int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, centre_box;
  for (int k = begin; k < end; ++k) {
    box.grow(boxes[order_[k]]);
    centre_box.grow(centres[order_[k]]);
  }
  nodes_[index].box = box;
  // halving the count each level keeps depth <= log2(n), far below max_depth
  if (end - begin <= leaf_size || depth + 2 >= max_depth) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  const Vec3 extent = centre_box.hi - centre_box.lo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int p, int q) { return centres[p][axis] < centres[q][axis]; });
  build_node(boxes, centres, begin, mid, depth + 1);  // left child is index + 1
  const int right = build_node(boxes, centres, mid, end, depth + 1);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

}  // namespace clothsim
