#pragma once
// The xpbd solver's entry point; simulate_steps() calls it when
// params.solver is Solver::xpbd.
#include "clothsim/step.h"
#include "../simd_target.h"

CLOTHSIM_SIMD_BEGIN

// `steps` substeps of params.dt() each, on step_team_size() threads.
void xpbd_simulate_steps(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                         ClothState& state, StepWorkspace& ws, int steps, const StepOptions& options);

CLOTHSIM_SIMD_END
