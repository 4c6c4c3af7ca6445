#pragma once
// One time step: step(model, colliders, params, state, workspace).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/colliders.h"
#include "clothsim/robust_self_collision.h"
#include "clothsim/sim_params.h"
#include "clothsim/spatial_hash.h"
#include "clothsim/xpbd.h"

namespace clothsim {

// Seconds spent in each stage of the verlet step, one field per stage (the
// step's StageTeam books into them: stage_team.h), accumulated until reset().
// With all six spring families on, spring forces and Verlet are one pass,
// booked under forces (integrate stays 0).
struct StepProfile {
  double forces = 0, integrate = 0, self_collision = 0, colliders = 0, provot = 0;
  std::uint64_t steps = 0;
  double total() const { return forces + integrate + self_collision + colliders + provot; }
  void reset() { *this = StepProfile{}; }
};

// What one step leaves for the next: hints that steer the schedule and the
// kernels, never the result (a state stepped with them reset gets the same bits).
struct StepCarry {
  int provot_corrections = 0;  // springs Provot corrected in the last step (whether threads share it)
  // per mass: 1 when the bucket it came first in had a contact last step
  // (such a bucket skips the quick "any contact?" scan)
  std::vector<std::uint8_t> bucket_touched_last_step;
};

// Scratch memory for one model, allocated once: step() allocates nothing
// but on a solver's first step (the verlet parts, when made for xpbd; the
// xpbd parts). Besides it, what steps carry to the next, and the profile
// they add to.
struct StepWorkspace {
  // With the verlet solver's parts (family forces, pushes, the hashes) for
  // `solver` verlet; without them for xpbd, which needs about half the memory.
  explicit StepWorkspace(const ClothModel& model, Solver solver = Solver::verlet);
  // The verlet solver's parts, sized for the model unless they are.
  void size_for_verlet(const ClothModel& model);
  std::array<Coords, spring_family_count> family_force;  // N, force on slot a of each family
  Coords triangle_wind_force;      // N, a third of each triangle's aerodynamic force
  Coords wind_force;               // N, on each mass: the thirds of the triangles around it
  // The triangles around each mass, in increasing order: mass i's are
  // vertex_triangles[vertex_triangle_start[i] .. vertex_triangle_start[i + 1]).
  std::vector<int> vertex_triangle_start, vertex_triangles;
  Coords push_sum;                 // m, self-collision pushes summed per hash entry slot
  std::vector<double> push_count;  // pushes per hash entry slot (a double: added in vectors like the sums, exactly)
  SpatialHash hash;
  RobustSelfCollisionWorkspace robust;  // SelfCollisionMode::robust's hash
  XpbdWorkspace xpbd;                   // the xpbd solver's (empty until it steps)
  StepCarry carried;
  StepProfile profile;
};

// How to run a step (not what it computes: every choice gives the same bits).
struct StepOptions {
  // 0: the stepper's choice (one thread below 20,000 masses, else OpenMP's
  // default); k > 0: k threads, more than the cores if asked (one below 1,024 masses)
  int threads = 0;
};

// The stepper stopped because the cloth became unusable.
struct Instability {
  bool unstable = false;
  std::uint64_t step = 0;  // state.step_count at which it was found
  int particle = -1;
  std::string reason;
};

// Advances `state` by params.dt(). The stages, in the order they run, are
// simulate_steps() in step.cpp, one line each.
void step(const ClothModel& model, const Colliders& colliders, const SimParams& params, ClothState& state,
          StepWorkspace& workspace, const StepOptions& options = {});

// The threads a step runs on: one below 1,024 masses; options.threads
// when given; else one below 20,000 masses and OpenMP's default above.
int step_team_size(const ClothModel& model, const StepOptions& options);

// `steps` consecutive steps in one parallel region (threads start once, not
// once per stage): what the viewer and the headless runner call per frame.
void simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ClothState& state, StepWorkspace& workspace, int steps, const StepOptions& options = {});

// The stages, each over the whole cloth on the calling thread, for
// tests and benchmarks.
void accumulate_spring_forces(const ClothModel& model, const SimParams& params,
                              const ClothState& state, StepWorkspace& ws);
// Fills ws.wind_force (docs/wind.md); integrate_verlet adds it to the external
// force when params.wind.enabled(). Call it before integrate_verlet then.
void accumulate_wind_forces(const ClothModel& model, const SimParams& params, const ClothState& state,
                            StepWorkspace& ws);
void integrate_verlet(const ClothModel& model, const SimParams& params, ClothState& state,
                      StepWorkspace& ws);
void self_collide(const ClothModel& model, const SimParams& params, ClothState& state,
                  StepWorkspace& ws);
// dt: the step's length, for moving colliders (their poses at state.time and state.time + dt).
void collide_objects(const ClothModel& model, const Colliders& colliders, ClothState& state,
                     const StepWorkspace& ws, double dt = 0.0);
// Returns the springs it corrected.
int enforce_provot(const ClothModel& model, ClothState& state);

// Provot 1995, section 5, for one spring: if |pb - pa| > 1.1 rest, moves the
// ends back along their line, half each, or all to the free end.
void provot_correct(Vec3& pa, bool a_pinned, Vec3& pb, bool b_pinned, double rest_length);

// Non-finite positions, or a mass that moved farther than the cloth's size
// in the last step. Returns unstable = false when all is well.
Instability check_stability(const ClothModel& model, const ClothState& state);

// Self-collision push on mass i from mass j (Part 4): the displacement that
// puts i at 2 * thickness from j along their line, or zero when they are
// already that far apart (or exactly coincide: no direction to push).
Vec3 self_collision_push(const Vec3& pi, const Vec3& pj, double thickness);

}  // namespace clothsim
