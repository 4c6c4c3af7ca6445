#pragma once
// Everything the settings panel edits live, without rebuilding the cloth.
#include <cstdint>

#include "clothsim/vec3.h"

namespace clothsim {

enum class SelfCollisionMode : std::uint8_t {
  off = 0,
  point = 1,  // the assignment's same-box point test (Part 4)
};

struct SimParams {
  bool enable_structural = true;
  bool enable_shearing = true;
  bool enable_bending = true;
  double ks = 5000.0;              // N/m, spring constant of every spring
  double density = 150.0;          // kg/m^2 (the GUI shows g/cm^2 = this / 10)
  double damping = 0.2;            // percent of the velocity removed per step
  int frames_per_sec = 90;         // displayed frames per simulated second
  int simulation_steps = 30;       // time steps per frame
  Vec3 gravity{0.0, -9.8, 0.0};    // m/s^2
  SelfCollisionMode self_collision = SelfCollisionMode::point;

  // dt = 1 / frames_per_sec / simulation_steps (seconds).
  double dt() const { return 1.0 / frames_per_sec / simulation_steps; }
  bool spring_type_enabled(int type) const;

  // Throws ParamError naming the first field out of range.
  void validate() const;
};

}  // namespace clothsim
