#pragma once
// Helpers shared by the tests: shipped scenes, inline scenes, running frames.
#include <filesystem>
#include <string>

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
  void frames(int count);          // simulation_steps steps each
  void seconds(double simulated);  // whole frames covering that time
};

// Pairs of masses more than two grid steps apart (in x or y) that are closer
// than `distance`: the measure of a cloth passing through itself.
int close_far_pairs(const ClothModel& model, const ClothState& state, double distance);

}  // namespace clothsim::test
