#pragma once
// How close the damped Verlet step is to its stability limit, before stepping
// (docs/stability.md). An explicit step is stable while dt times the cloth's
// fastest vibration stays under sqrt(2 (2 - d)), d the damping fraction; past
// it the fastest modes grow every step and only Provot holds the cloth.
#include <string>

#include "clothsim/cloth_model.h"
#include "clothsim/sim_params.h"

namespace clothsim {

// The share of the limit the advice aims for (the warning's ks and steps, the
// bench's stable rows, the panel's amber): 10% below it, where the measured
// cloth no longer strains past Provot's limit any more than at 200 x 200.
inline constexpr double advised_stability_load = 0.9;

struct StabilityEstimate {
  double spring_omega_dt = 0;  // dt sqrt(ks / m): one spring on one mass
  // dt sqrt(lambda_max): the cloth's fastest in-plane mode, linearised at rest.
  // An upper bound for any finite grid (its modes are the infinite lattice's
  // with springs taken away); 3 spring_omega_dt on a square grid with all three
  // spring types, 2 sqrt(2) without bending, 2 with structural springs only.
  double max_omega_dt = 0;
  double limit = 2;            // sqrt(2 (2 - d)): no mode grows below this
  bool stable() const { return max_omega_dt < limit; }
  // Fraction of the limit the fastest mode uses (>= 1: unstable).
  double load() const { return limit > 0 ? max_omega_dt / limit : 0.0; }
};

StabilityEstimate estimate_stability(const ClothModel& model, const SimParams& params);
// The same in two parts: the lattice's fastest mode per unit ks / m, which
// depends only on the grid and the enabled spring types (the costly part, a
// scan of plane waves: milliseconds), then the cheap scaling by ks, mass, dt
// and damping. The viewer keeps the first while the sliders move.
double fastest_mode_per_stiffness(const ClothModel& model, const SimParams& params);
StabilityEstimate estimate_stability(const ClothModel& model, const SimParams& params,
                                     double fastest_mode_per_stiffness);

// The ks whose fastest mode uses `load` of the limit (lambda grows with ks).
double ks_for_load(const StabilityEstimate& estimate, const SimParams& params, double load);
// The smallest steps per frame whose fastest mode uses at most `load` of the limit.
int simulation_steps_for_load(const StabilityEstimate& estimate, const SimParams& params, double load);

// Empty when stable or under the xpbd solver (no limit); otherwise one line saying what is unstable and the two
// ways out (a softer ks, more steps per frame), each for advised_stability_load.
std::string stability_warning(const StabilityEstimate& estimate, const SimParams& params);

}  // namespace clothsim
