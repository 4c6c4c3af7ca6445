#pragma once
// Summary numbers of a cloth state, for the headless summary, tests and the viewer.
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"

namespace clothsim {

Vec3 centroid(const ClothState& state);
Vec3 lowest_point(const ClothState& state);  // the mass with the smallest y
// Largest spring length over rest length, over every intact spring (torn ones: tearing.h).
double max_stretch(const ClothModel& model, const ClothState& state);
bool all_finite(const ClothState& state);
// Sum of 1/2 m v^2 with v = (x - last) / dt (J).
double kinetic_energy(const ClothModel& model, const SimParams& params, const ClothState& state);

}  // namespace clothsim
