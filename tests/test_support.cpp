#include "test_support.h"

#include <cmath>
#include <cstdlib>

namespace clothsim::test {

std::filesystem::path scene_dir() {
  const char* env = std::getenv("CLOTHSIM_SCENE_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(CLOTHSIM_SOURCE_DIR) / "scene";
}

Scene shipped_scene(const std::string& name) { return load_scene(scene_dir() / name); }

Run::Run(Scene s)
    : scene(std::move(s)), model(build_cloth_model(scene.cloth)), state(model.initial_state()), ws(model) {}

void Run::frames(int count) {
  for (int f = 0; f < count; ++f)
    for (int k = 0; k < scene.params.simulation_steps; ++k)
      step(model, scene.colliders, scene.params, state, ws, options);
}

void Run::seconds(double simulated) {
  frames(static_cast<int>(std::ceil(simulated * scene.params.frames_per_sec - 1e-9)));
}

int close_far_pairs(const ClothModel& model, const ClothState& state, double distance) {
  // Brute force on purpose: an independent check of the spatial hash.
  const int n = model.num_width_points;
  int count = 0;
  for (int i = 0; i < model.particle_count; ++i) {
    for (int j = i + 1; j < model.particle_count; ++j) {
      if (std::abs(i % n - j % n) <= 2 && std::abs(i / n - j / n) <= 2) continue;
      if ((state.get(i) - state.get(j)).squaredNorm() < distance * distance) ++count;
    }
  }
  return count;
}

}  // namespace clothsim::test
