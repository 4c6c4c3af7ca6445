#pragma once
// Helpers shared by the tests: shipped scenes, inline scenes, running frames.
#include <filesystem>
#include <algorithm>
#include <string>
#include <utility>

#include "clothsim/cloth_model.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"

namespace clothsim::test {

std::filesystem::path scene_dir();                        // the source tree's scene/
Scene shipped_scene(const std::string& name);             // e.g. "sphere.json"

// A scene, its model and a state, stepped frame by frame with the library's step.
struct Run {
  explicit Run(Scene s);
  Scene scene;
  ClothModel model;
  ClothState state;
  StepWorkspace ws;
  StepOptions options;
  void frames(int count);          // simulation_steps steps each
  void seconds(double simulated);  // whole frames covering that time
};

// Pairs of masses more than two grid steps apart (in x or y) that are closer
// than `distance`: the measure of a cloth passing through itself.
int close_far_pairs(const ClothModel& model, const ClothState& state, double distance);

// Steps `run` stage by stage for `seconds`, recording the deepest penetration
// right after the collision stage and after Provot (depth(p) > 0 inside).
template <class Depth>
std::pair<double, double> deepest_while_running(Run& run, double seconds, Depth&& depth) {
  double after_collisions = 0.0, after_step = 0.0;
  auto deepest = [&] {
    double d = 0.0;
    for (int i = 0; i < run.model.particle_count; ++i) d = std::max(d, depth(run.state.get(i)));
    return d;
  };
  const int steps = static_cast<int>(seconds * run.scene.params.frames_per_sec * run.scene.params.simulation_steps);
  for (int k = 0; k < steps; ++k) {
    accumulate_spring_forces(run.model, run.scene.params, run.state, run.ws);
    integrate_verlet(run.model, run.scene.params, run.state, run.ws);
    self_collide(run.model, run.scene.params, run.state, run.ws);
    collide_objects(run.model, run.scene.colliders, run.state, run.ws);
    after_collisions = std::max(after_collisions, deepest());
    enforce_provot(run.model, run.state);
    after_step = std::max(after_step, deepest());
  }
  return {after_collisions, after_step};
}

}  // namespace clothsim::test
