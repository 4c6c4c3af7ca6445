#pragma once
// The xpbd solver's entry point; simulate_steps() calls it when
// params.solver is Solver::xpbd.
#include "clothsim/step.h"

namespace clothsim {

// `steps` substeps of params.dt() each, on step_team_size() threads.
void xpbd_simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                         ClothState& state, StepWorkspace& ws, int steps, const StepOptions& options);

}  // namespace clothsim
