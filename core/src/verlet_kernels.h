#pragma once
// The verlet solver's stage kernels: each runs over a range (of masses or
// triangles) with the step's context and knows nothing of threads; step.cpp
// schedules them. Internal to the stepper.
#include "clothsim/stage_team.h"
#include "clothsim/step.h"
#include "simd_target.h"

// In their own namespace: the names (StepContext, verlet, collide_range) are
// the verlet solver's, and another solver's may be alike.
CLOTHSIM_SIMD_BEGIN
namespace verlet_solver {

// The step's inputs and scratch memory, as every kernel reads them.
struct StepContext {
  const ClothModel& model;
  const Colliders& colliders;
  const SimParams& params;
  ClothState& state;
  StepWorkspace& ws;
};

// How far past a mass the slots reach whose springs end on it (b = a - offset), enabled families only.
int enabled_max_offset(const ClothModel& model, const SimParams& params);

// Each enabled family's forces at slots r, stored per slot (the force on end a).
void spring_forces(const StepContext& c, Range r);

// A third of the aerodynamic force of each triangle in `triangles` (wind.h),
// stored per triangle; then each mass in r sums the thirds of its triangles.
void wind_triangle_forces(const StepContext& c, Range triangles);
void gather_wind_forces(const StepContext& c, Range r);

// Damped Verlet over r from the stored forces, written into last_position
// (swap_positions() makes it the position).
void verlet(const StepContext& c, Range r);
void swap_positions(ClothState& state);

// Spring forces and Verlet over r in blocks whose forces are still in cache:
// slots [r.begin, computed_end) are computed already, and a mass gathers
// slots up to `lead` past it. Returns the seconds spent on forces when `timed`.
double forces_then_verlet(const StepContext& c, Range r, int computed_end, int lead, bool timed);

// Spring forces and Verlet in one pass over r, all six families on, with no
// force stored for the masses more than `lead` from either end of the cloth.
// Reads no slot that another range computes.
void forces_and_verlet_fused(const StepContext& c, Range r, int lead);

// Each collider pushes the free masses of r out, at its poses over the step
// [t0, t1], with its friction as the verlet solver applies it or, where
// `per_step` is given, as the xpbd solver does at those parameters' step
// (collision_response.h's Friction).
void collide_range(const ClothModel& model, const Colliders& colliders, ClothState& state, double t0,
                   double t1, Range r, const SimParams* per_step = nullptr);

}  // namespace verlet_solver
CLOTHSIM_SIMD_END
