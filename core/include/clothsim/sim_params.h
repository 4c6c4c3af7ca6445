#pragma once
// Everything the settings panel edits live, without rebuilding the cloth.
#include <cstdint>
#include <optional>
#include <string_view>

#include "clothsim/vec3.h"

namespace clothsim {

enum class SelfCollisionMode : std::uint8_t {
  off = 0,
  point = 1,  // the assignment's same-box point test (Part 4)
  robust = 2, // the point test, then no vertex through a triangle (docs/self-collision.md)
};

// Which stepper advances the cloth (docs/solvers.md): the assignment's
// explicit springs with damped Verlet and Provot, or XPBD in small substeps.
enum class Solver : std::uint8_t { verlet = 0, xpbd = 1 };
const char* solver_name(Solver solver);
std::optional<Solver> solver_from_name(std::string_view name);
// Steps per frame where a scene sets no simulation_steps, for a cloth shown
// at frames_per_sec: 30 for the verlet solver, xpbd_default_substeps() for xpbd.
struct ClothSpec;
int default_simulation_steps(Solver solver, const ClothSpec& cloth, int frames_per_sec);

// The air the cloth moves through (docs/wind.md). A mean flow
// speed * direction plus turbulence: smooth gusts carried along by the mean
// flow. speed == 0 switches the wind stage off entirely.
struct Wind {
  Vec3 direction{1.0, 0.0, 0.0};   // unit vector, where the air goes
  double speed = 0.0;              // m/s, of the mean flow
  double turbulence = 0.0;         // 0..1, gust amplitude per axis as a fraction of speed
  double length_scale = 0.5;       // m, size of a gust
  double time_scale = 1.0;         // s, how long a gust keeps its shape
  double air_density = 1.2;        // kg/m^3, air at sea level and 20 C
  double drag_coefficient = 1.0;   // C_d, flat plate across the flow
  double lift_coefficient = 0.5;   // C_l
  bool enabled() const { return speed > 0.0; }
};

struct SimParams {
  Solver solver = Solver::verlet;
  bool enable_structural = true;
  bool enable_shearing = true;
  bool enable_bending = true;
  double ks = 5000.0;              // N/m, spring constant of every spring
  double density = 150.0;          // kg/m^2 (the GUI shows g/cm^2 = this / 10)
  double damping = 0.2;            // percent of the velocity removed per step
  int frames_per_sec = 90;         // displayed frames per simulated second
  int simulation_steps = 30;       // time steps per frame
  // the steps per frame `damping` is given for: the scene's simulation_steps,
  // else the verlet solver's 30 (the xpbd solver converts it to its substeps)
  int damping_steps = 30;
  Vec3 gravity{0.0, -9.8, 0.0};    // m/s^2
  SelfCollisionMode self_collision = SelfCollisionMode::point;
  // xpbd only: the share of two touching layers' relative sliding a contact
  // takes away in a substep, 0 (ice) .. 1 (they move together)
  double self_friction = 0.1;
  Wind wind;
  // A spring tears once longer than tear_stretch x its rest length (docs/tearing.md);
  // 0 = the cloth never tears and the tear stage is skipped.
  double tear_stretch = 0.0;

  // dt = 1 / frames_per_sec / simulation_steps (seconds).
  double dt() const { return 1.0 / frames_per_sec / simulation_steps; }
  bool spring_type_enabled(int type) const;
  bool tearing() const { return tear_stretch > 0.0; }
  // The share of the velocity a step keeps: 1 - damping / 100 per step of
  // 1 / frames_per_sec / damping_steps, so the same share per simulated second whatever the steps.
  double velocity_kept_per_step() const;
  // A collider's friction as the xpbd solver applies it in a step: a
  // colliding mass keeps 1 - friction of its step per step of
  // 1 / frames_per_sec / damping_steps, so the same share per simulated
  // second whatever the steps (as the damping).
  double friction_per_step(double friction) const;

  // Throws ParamError naming the first field out of range.
  void validate() const;
};

}  // namespace clothsim
