// clothsim-crossings-probe: how often the scaled selfCollision fold passes
// through itself, for a grid, thickness and steps per frame, next to what
// point_self_collision_reach() predicts (docs/self-collision.md, "When the
// point test cannot hold"). The count is count_crossings() summed over every
// step: each time a mass goes through a triangle of its own cloth.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "bench_scenes.h"
#include "clothsim/crossings.h"
#include "clothsim/self_collision_check.h"
#include "clothsim/step.h"

int main(int argc, char** argv) {
  using namespace clothsim;
  CLI::App app{"Mass-triangle crossings of the scaled selfCollision fold"};
  int size = 50, steps = 30;
  double thickness = 0, seconds = 2.0;
  std::string mode = "point";
  app.add_option("--size", size, "masses per side")->check(CLI::Range(2, 1000));
  app.add_option("--thickness", thickness, "m (default 0.0095 x 50 / size)")->check(CLI::NonNegativeNumber);
  app.add_option("--steps", steps, "simulation_steps per frame")->check(CLI::Range(1, 10000));
  app.add_option("--seconds", seconds, "simulated seconds")->check(CLI::PositiveNumber);
  app.add_option("--mode", mode, "self-collision: point or robust")
      ->check(CLI::IsMember({"point", "robust"}));
  CLI11_PARSE(app, argc, argv);

  Scene s = bench::scaled_self_collision(size);
  if (thickness > 0) s.cloth.thickness = thickness;
  s.params.simulation_steps = steps;
  s.params.self_collision = mode == "robust" ? SelfCollisionMode::robust : SelfCollisionMode::point;
  const ClothModel model = build_cloth_model(s.cloth);
  const PointSelfCollisionReach r = point_self_collision_reach(model, s.params);
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  long crossings = 0;
  const long total = static_cast<long>(seconds * s.params.frames_per_sec * steps);
  for (long k = 0; k < total; ++k) {
    step(model, s.colliders, s.params, state, ws);
    crossings += count_crossings(model, state);
  }
  std::printf(
      "size %d, thickness %.5f m, %d steps/frame, %s: cell reach %.4f m, 2 thickness %.4f m, stops %.2f m/s, "
      "fold %.2f m/s, %s; %ld crossings in %.2f s\n",
      size, s.cloth.thickness, steps, mode.c_str(), r.cell_reach, r.guard, r.stopped_speed, r.fold_speed,
      r.holds() ? "the point test holds" : "the point test cannot hold", crossings, seconds);
}
