// clothsim-search-probe: the xpbd solver's neighbour search, step by step
// (self_contacts.h), on one thread at a scene's state after some seconds:
// the least time of each step over repeated searches of that one state.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "bench_scenes.h"
#include "clothsim/step.h"
#include "xpbd/self_contacts.h"

int main(int argc, char** argv) {
  using namespace clothsim;
  CLI::App app{"clothsim-search-probe: the time of each step of an xpbd neighbour search"};
  std::string seed = "sphere";
  int size = 0, repeats = 200;
  double at = 4.0;
  app.add_option("--scene", seed, "Seed scene (scene/NAME.json) when --size is not given (default sphere)");
  app.add_option("--size", size, "Scaled selfCollision N x N instead of a seed scene")
      ->check(CLI::Range(2, 2000));
  app.add_option("--at", at, "Simulated seconds before the search (default 4)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--repeats", repeats, "Searches timed (default 200)")->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);

  Scene scene = size > 0 ? bench::scaled_self_collision(size) : bench::seed_scene(seed);
  use_solver(scene, Solver::xpbd);
  const ClothModel model = build_cloth_model(scene.cloth);
  ClothState state = model.initial_state();
  StepWorkspace ws(model, scene.params.solver);
  simulate_steps(model, scene.colliders, scene.params, state, ws,
                 static_cast<int>(at * scene.params.frames_per_sec + 0.5) * scene.params.simulation_steps,
                 {.threads = 2});
  const XpbdContactRule rule = xpbd_contact_rule(model);
  XpbdWorkspace& x = ws.xpbd;
  const int n = model.particle_count;
  constexpr int steps = 6;
  const char* names[steps] = {"place", "cells", "sort", "pairs", "gather+order", "select"};
  double least[steps];
  std::fill(least, least + steps, 1e9);
  for (int r = 0; r < repeats; ++r) {
    auto mark = std::chrono::steady_clock::now();
    const auto lap = [&](int k) {
      const auto now = std::chrono::steady_clock::now();
      least[k] = std::min(least[k], std::chrono::duration<double, std::micro>(now - mark).count());
      mark = now;
    };
    xpbd::place_cells(model, state, rule, 0.0, x, 1);
    lap(0);
    xpbd::find_cells(state, x, 0, n);
    lap(1);
    xpbd::sort_by_cell(model, state, x);
    lap(2);
    xpbd::find_pairs(rule, x, 0, 0, n);
    lap(3);
    xpbd::gather_pairs(x, 1);
    xpbd::order_pairs(x, 0, n);
    xpbd::finish_search(x);
    lap(4);
    xpbd::select_share(model, state, rule, x, 0, xpbd::selection_share(x, 0, 1));
    xpbd::join_selections(state, x, 1);
    lap(5);
  }
  std::printf("%s at %.2f s, %d masses, grid %u x %u x %u, %zu candidates; least us:",
              size > 0 ? (std::to_string(size) + "x" + std::to_string(size)).c_str() : seed.c_str(), at, n,
              x.grid_cells[0], x.grid_cells[1], x.grid_cells[2], x.candidate_j.size());
  double total = 0.0;
  for (int k = 0; k < steps; ++k) std::printf(" %s %.1f,", names[k], least[k]), total += least[k];
  std::printf(" all %.1f\n", total);
  return 0;
}
