#pragma once
// ClothState: what one step changes. Positions are stored as three flat
// arrays (x, y, z) so the step's sweeps run over contiguous memory.
#include <array>
#include <cstdint>
#include <vector>

#include "clothsim/vec3.h"

namespace clothsim {

using Coords = std::array<std::vector<double>, 3>;  // [axis][particle], m

struct ClothState {
  Coords position;           // now
  Coords last_position;      // one step ago
  double time = 0.0;         // s, simulated
  std::uint64_t step_count = 0;

  int particle_count() const { return static_cast<int>(position[0].size()); }
  Vec3 get(int i) const { return {position[0][i], position[1][i], position[2][i]}; }
  Vec3 get_last(int i) const { return {last_position[0][i], last_position[1][i], last_position[2][i]}; }
  void set(int i, const Vec3& p);
  bool operator==(const ClothState&) const = default;
};

// FNV-1a over the bytes of every position: equal states hash equal (determinism tests).
std::uint64_t state_hash(const ClothState& state);

}  // namespace clothsim
