#pragma once
// Whether the point self-collision test can keep a cloth from passing through
// itself, judged before stepping, and the warning when it cannot
// (docs/self-collision.md, "When the point test cannot hold").
#include <string>

#include "clothsim/cloth_model.h"
#include "clothsim/sim_params.h"

namespace clothsim {

struct PointSelfCollisionReach {
  // The largest distance from a point of a grid cell to its nearest corner:
  // half the cell's diagonal (m). The test only pushes masses closer than
  // 2 thickness, so with a guard below this a mass of another layer passes
  // through the middle of a cell untouched.
  double cell_reach = 0;
  // The fastest approach the eased push stops within 2 thickness (m/s): it
  // moves a mass 1 / simulation_steps of its overlap per step, a spring of
  // angular frequency 1 / (dt sqrt(steps)), so a mass coming in at v goes
  // v dt sqrt(steps) deep: 2 thickness frames_per_sec sqrt(steps).
  double stopped_speed = 0;
  // sqrt(2 |g| L), L the cloth's longer side: how fast one part of the cloth
  // falls onto another in a fold (m/s).
  double fold_speed = 0;
  double guard = 0;  // 2 thickness (m)

  bool cells_covered() const { return guard >= cell_reach; }
  bool folds_stopped() const { return stopped_speed >= fold_speed; }
  bool holds() const { return cells_covered() && folds_stopped(); }
};

PointSelfCollisionReach point_self_collision_reach(const ClothModel& model, const SimParams& params);

// Empty when the point test holds or is not in use (another mode, or the
// xpbd solver); otherwise one
// line saying why it cannot hold and the remedies: "self_collision": "robust",
// or "solver": "xpbd".
std::string point_self_collision_warning(const ClothModel& model, const SimParams& params);

}  // namespace clothsim
