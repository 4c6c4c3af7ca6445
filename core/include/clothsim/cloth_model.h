#pragma once
// ClothModel: everything about a cloth that does not change while stepping.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"
#include "clothsim/vec3.h"

namespace clothsim {

enum class Orientation : std::uint8_t { horizontal = 0, vertical = 1 };
enum class SpringType : std::uint8_t { structural = 0, shearing = 1, bending = 2 };
inline constexpr int spring_type_count = 3;

// What a scene says about the cloth's geometry (the physical constants live in SimParams).
struct ClothSpec {
  double width = 1.0;              // m
  double height = 1.0;             // m
  int num_width_points = 50;
  int num_height_points = 50;
  double thickness = 0.0095;       // m, self-collision keeps masses 2 * thickness apart
  Orientation orientation = Orientation::horizontal;
  std::vector<std::array<int, 2>> pinned;  // [x, y] grid indices
  std::uint64_t seed = 1;          // drives the vertical cloth's z offsets
};

// All springs joining grid point (x, y) to (x + dx, y + dy), for every (x, y)
// where that neighbour exists. Stored per particle slot a = index(x, y), so a
// family is a shifted copy of the particle array: b = a - offset.
struct SpringFamily {
  SpringType type = SpringType::structural;
  int dx = 0, dy = 0;              // grid step from a to b
  std::ptrdiff_t offset = 0;       // index(a) - index(b), always > 0
  std::vector<double> rest_length; // m, per slot a; 0 where there is no spring
  std::vector<double> exists;      // 1 where slot a has a spring, else 0 (never changes: tearing
                                   // clears ClothState::spring_alive instead)
  // m^2, per slot a: (1.1 rest_length)^2 rounded down to a float where a
  // spring was built, infinity where none: Provot's first, vectorised test
  // reads this one array (a float: half the bytes; rounded down, so it lets
  // through every spring the exact test would find)
  std::vector<float> provot_limit_squared;
};

// The six families, in the order the step and the spring list use:
// structural left, structural above, shearing upper-left, shearing upper-right,
// bending two left, bending two above (spring_family_count, cloth_state.h).

struct ClothModel {
  int num_width_points = 0;
  int num_height_points = 0;
  int particle_count = 0;
  double width = 0, height = 0;    // m
  double thickness = 0;            // m
  Orientation orientation = Orientation::horizontal;

  std::vector<Vec3> rest_position;   // initial positions, row-major (x fastest)
  std::vector<std::uint8_t> pinned;  // 1 = never moves
  std::vector<double> free_weight;   // 0 for pinned masses, 1 otherwise (branch-free sweeps)
  std::array<SpringFamily, spring_family_count> spring_families;

  // The same springs as one flat list (family order, then by slot a).
  std::vector<int> spring_a, spring_b;
  std::vector<double> spring_rest_length;  // m
  std::vector<SpringType> spring_type;

  // Two triangles per grid cell, and a uv per mass, for rendering and export.
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec2> uv;

  int index(int x, int y) const { return y * num_width_points + x; }
  std::size_t spring_count() const { return spring_a.size(); }
  std::size_t spring_count(SpringType type) const;
  // width * height * density / n / m (kg).
  double point_mass(const SimParams& params) const;
  // Edge lengths of a self-collision box: w = 3 width / n, h = 3 height / m, t = max(w, h).
  Vec3 hash_box_size() const;
  ClothState initial_state() const;
  // Pins or frees mass i between steps (the viewer's click): keeps pinned and
  // free_weight in agreement. A pinned mass stays where the state has it.
  void set_pinned(int i, bool pin);
};

// Builds the grid of Part 1. Throws ParamError on a spec that makes no grid.
ClothModel build_cloth_model(const ClothSpec& spec);

}  // namespace clothsim
