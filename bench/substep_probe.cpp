// clothsim-substep-probe: the wall time of single steps (substeps, under
// xpbd) of a scene after a warm-up, their minimum and median: figures a
// noisy shared host blurs less than a run's mean, for comparing two builds.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench_scenes.h"
#include "clothsim/step.h"

int main(int argc, char** argv) {
  using namespace clothsim;
  CLI::App app{"clothsim-substep-probe: the minimum and median time of single steps"};
  std::string seed = "pinned2", solver = "xpbd";
  int size = 0, threads = 1, steps = 3000;
  double warm_up = 0.25;
  app.add_option("--scene", seed, "Seed scene (scene/NAME.json) when --size is not given (default pinned2)");
  app.add_option("--size", size, "Scaled selfCollision N x N instead of a seed scene")
      ->check(CLI::Range(2, 2000));
  app.add_option("--solver", solver, "verlet or xpbd (default xpbd)")
      ->check(CLI::IsMember({"verlet", "xpbd"}));
  app.add_option("--threads", threads, "Stepper threads (default 1)")->check(CLI::Range(1, 256));
  app.add_option("--warm-up", warm_up, "Simulated seconds before the timed steps (default 0.25)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--steps", steps, "Single steps timed (default 3000)")->check(CLI::Range(1, 1000000));
  CLI11_PARSE(app, argc, argv);

  Scene scene = size > 0 ? bench::scaled_self_collision(size) : bench::seed_scene(seed);
  use_solver(scene, *solver_from_name(solver));
  const SimParams& p = scene.params;
  const ClothModel model = build_cloth_model(scene.cloth);
  ClothState state = model.initial_state();
  StepWorkspace ws(model, p.solver);
  const StepOptions options{.threads = threads};
  simulate_steps(model, scene.colliders, p, state, ws,
                 static_cast<int>(warm_up * p.frames_per_sec * p.simulation_steps + 0.5), options);
  std::vector<double> us(steps);
  for (double& t : us) {
    const auto start = std::chrono::steady_clock::now();
    simulate_steps(model, scene.colliders, p, state, ws, 1, options);
    t = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  }
  std::sort(us.begin(), us.end());
  std::printf(
      "%s %s, %d steps/frame, %d thread(s): a step takes %.1f us at least, %.1f us the median (%d steps)\n",
      size > 0 ? (std::to_string(size) + "x" + std::to_string(size)).c_str() : seed.c_str(), solver.c_str(),
      p.simulation_steps, threads, us.front(), us[us.size() / 2], steps);
  return 0;
}
