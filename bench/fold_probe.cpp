// clothsim-fold-probe: the scaled selfCollision fold frame by frame under a
// solver: the mesh edges through a triangle of the same cloth in each frame
// (the worst frame and the frames with any), the largest stretch, and the
// realtime factor of the stepping alone.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "bench_scenes.h"
#include "clothsim/cloth_metrics.h"
#include "clothsim/crossings.h"
#include "clothsim/step.h"

int main(int argc, char** argv) {
  using namespace clothsim;
  CLI::App app{"clothsim-fold-probe: does the N x N fold pass through itself?"};
  int size = 200, threads = 0, substeps = 0;
  double seconds = 2.0;
  std::string solver = "xpbd";
  app.add_option("--size", size, "N of the N x N fold (default 200)");
  app.add_option("--seconds", seconds, "Simulated seconds (default 2)");
  app.add_option("--steps", substeps, "Steps per frame (default: the solver's)");
  app.add_option("--threads", threads, "Stepper threads (default: the stepper's choice)");
  app.add_option("--solver", solver, "verlet or xpbd (default xpbd)")
      ->check(CLI::IsMember({"verlet", "xpbd"}));
  CLI11_PARSE(app, argc, argv);

  Scene scene = bench::scaled_self_collision(size);
  use_solver(scene, *solver_from_name(solver));
  if (substeps > 0) scene.params.simulation_steps = substeps;
  const ClothModel model = build_cloth_model(scene.cloth);
  ClothState state = model.initial_state();
  StepWorkspace ws(model, scene.params.solver);
  const StepOptions options{.threads = threads};
  const int frames = static_cast<int>(seconds * scene.params.frames_per_sec + 0.5);
  const int edges = count_mesh_edges(model, state);
  int worst = 0, frames_through = 0;
  double stepping = 0.0, stretch = 0.0;
  for (int f = 0; f < frames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    simulate_steps(model, scene.colliders, scene.params, state, ws, scene.params.simulation_steps, options);
    stepping += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int through = count_edges_through_triangles(model, state);
    worst = std::max(worst, through);
    frames_through += through > 0;
    stretch = std::max(stretch, max_stretch(model, state));
  }
  std::printf(
      "%dx%d %s, %d substeps/frame: worst frame %d of %d edges through a triangle (%.3f%%), %d of %d frames "
      "with any; max stretch %.4f; RTF %.3f (stepping only)\n",
      size, size, solver.c_str(), scene.params.simulation_steps, worst, edges, 100.0 * worst / edges,
      frames_through, frames, stretch, state.time / stepping);
  return 0;
}
