#pragma once
// The robust self-collision stage (SelfCollisionMode::robust,
// docs/self-collision.md): no vertex passes through a triangle of its own
// cloth, and each stays a thickness gap away from the triangles it lies over.
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"
#include "clothsim/spatial_hash.h"

namespace clothsim {

// Scratch memory of the stage, allocated once per model (a member of StepWorkspace).
struct RobustSelfCollisionWorkspace {
  RobustSelfCollisionWorkspace() = default;  // empty: for no model yet
  explicit RobustSelfCollisionWorkspace(const ClothModel& model);
  SpatialHash vertex_hash;  // masses by the box of their position when the stage starts
  double box = 0.0;         // m, edge of a hash box: twice the longest rest edge of a triangle
};

// For every triangle and every mass not one of its corners that came near it
// during the step (state.last_position -> state.position), applies
// vertex_triangle_contact with gap = model.thickness and ease =
// 1 / simulation_steps, moving the four masses by resolve_contact at once
// (Gauss-Seidel, triangles in order: each contact sees the ones before it).
// One thread; allocates nothing.
void robust_self_collide(const ClothModel& model, const SimParams& params, ClothState& state,
                         RobustSelfCollisionWorkspace& ws);

}  // namespace clothsim
