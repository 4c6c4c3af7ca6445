#pragma once
// ClothState: what one step changes. Positions are stored as three flat
// arrays (x, y, z) so the step's sweeps run over contiguous memory.
#include <array>
#include <cstdint>
#include <vector>

#include "clothsim/vec3.h"

namespace clothsim {

using Coords = std::array<std::vector<double>, 3>;  // [axis][particle], m

// The six spring families of the grid (ClothModel::spring_families).
inline constexpr int spring_family_count = 6;
// Per family and slot, 1 where the spring is there and intact, 0 where it never
// existed or has torn (docs/tearing.md); a factor in the step's sweeps. A
// float: 0 and 1 convert to double exactly, in half the bytes the force pass
// streams through.
using SpringMasks = std::array<std::vector<float>, spring_family_count>;

struct ClothState {
  Coords position;           // now
  Coords last_position;      // one step ago
  SpringMasks spring_alive;  // starts as the model's `exists`; the tear stage clears slots
  int torn_springs = 0;      // springs torn since the initial state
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
