#pragma once
// The scalar, obviously-correct reference of one time step, written straight
// from the assignment over the flat spring list with one Vec3 per mass. The
// library's vectorised, threaded step is checked against it.
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/colliders.h"
#include "clothsim/sim_params.h"

namespace clothsim::test {

struct ReferenceState {
  std::vector<Vec3> position, last_position;
  double time = 0.0;  // s, advanced by dt per step like ClothState::time (the wind field reads it)
  std::vector<bool> spring_alive;  // per spring of the flat list; false once torn
};

ReferenceState reference_initial_state(const ClothModel& model);

enum class SelfCollisionOrder {
  jacobi,        // every correction from the positions before any is applied (the library's choice)
  gauss_seidel,  // the original's in-place loop: mass i sees masses < i already moved
};

// Tearing, when params.tearing(): after the colliders and before Provot, every
// intact spring past the limit tears; torn springs exert no force and Provot skips them.
void reference_step(const ClothModel& model, const Colliders& colliders, const SimParams& params,
                    ReferenceState& state, SelfCollisionOrder order = SelfCollisionOrder::jacobi);

}  // namespace clothsim::test
