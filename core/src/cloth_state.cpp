#include "clothsim/cloth_state.h"

#include <cstring>

namespace clothsim {

void ClothState::set(int i, const Vec3& p) {
  for (int axis = 0; axis < 3; ++axis) position[axis][i] = p[axis];
}

std::uint64_t state_hash(const ClothState& state) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ull;
  };
  for (const Coords* coords : {&state.position, &state.last_position})
    for (const auto& axis : *coords) mix(axis.data(), axis.size() * sizeof(double));
  return h;
}

}  // namespace clothsim
