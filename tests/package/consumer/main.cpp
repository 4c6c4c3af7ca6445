// Loads a scene, builds its model and steps one frame on one thread through
// the installed headers; prints what the package test compares with the
// headless runner's summary.
#include <clothsim/cloth_model.h>
#include <clothsim/errors.h>
#include <clothsim/scene.h>
#include <clothsim/step.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE.json\n");
    return 2;
  }
  try {
    const clothsim::Scene scene = clothsim::load_scene(argv[1]);
    const clothsim::ClothModel model = clothsim::build_cloth_model(scene.cloth);
    clothsim::ClothState state = model.initial_state();
    clothsim::StepWorkspace workspace(model);
    clothsim::StepOptions options;
    options.threads = 1;
    for (int s = 0; s < scene.params.simulation_steps; ++s)
      clothsim::step(model, scene.colliders, scene.params, state, workspace, options);
    std::printf("particles=%d steps=%llu state_hash=%llu\n", model.particle_count,
                static_cast<unsigned long long>(state.step_count),
                static_cast<unsigned long long>(clothsim::state_hash(state)));
  } catch (const clothsim::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
  return 0;
}
