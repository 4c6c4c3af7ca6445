#include "clothsim/self_collision_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clothsim {

PointSelfCollisionReach point_self_collision_reach(const ClothModel& model, const SimParams& params) {
  PointSelfCollisionReach r;
  const double dx = model.num_width_points > 1 ? model.width / (model.num_width_points - 1) : 0.0;
  const double dy = model.num_height_points > 1 ? model.height / (model.num_height_points - 1) : 0.0;
  r.cell_reach = 0.5 * std::hypot(dx, dy);
  r.guard = 2.0 * model.thickness;
  r.stopped_speed = r.guard * params.frames_per_sec * std::sqrt(static_cast<double>(params.simulation_steps));
  r.fold_speed = std::sqrt(2.0 * params.gravity.norm() * std::max(model.width, model.height));
  return r;
}

std::string point_self_collision_warning(const ClothModel& model, const SimParams& params) {
  // the point test is the verlet solver's; the xpbd solver keeps its own contacts (docs/solvers.md)
  if (params.self_collision != SelfCollisionMode::point || params.solver != Solver::verlet) return "";
  const PointSelfCollisionReach r = point_self_collision_reach(model, params);
  if (r.holds()) return "";
  char why[256];
  if (!r.cells_covered())
    std::snprintf(why, sizeof why,
                  "2 x thickness (%.3g mm) is below the %.3g mm from a grid cell's middle to its corners, so "
                  "masses of another layer pass through the cells untouched",
                  1e3 * r.guard, 1e3 * r.cell_reach);
  else
    std::snprintf(
        why, sizeof why,
        "2 x thickness (%.3g mm) stops masses coming in at up to %.2g m/s, and a fold of this cloth "
        "under gravity reaches %.2g m/s",
        1e3 * r.guard, r.stopped_speed, r.fold_speed);
  return std::string("the point self-collision cannot keep this cloth from passing through itself: ") + why +
         "; use \"self_collision\": \"robust\" or \"solver\": \"xpbd\"";
}

}  // namespace clothsim
