// clothsim-stage-probe: two figures the noisy 2-core host cannot blur.
//   per stage, the minimum over single steps (after the bench's warm-up of
//   0.25 simulated seconds): what each stage costs when nothing interferes;
//   and how many springs are past 1.1 rest length just before Provot, the
//   sign of a cloth its springs cannot hold (docs/performance.md, 400x400).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "bench_scenes.h"
#include "clothsim/stability.h"
#include "clothsim/step.h"
#include "clothsim/tearing.h"

namespace {

using namespace clothsim;

// Springs of the flat list longer than 1.1 rest length, by more than
// rounding (Provot leaves the springs it corrects at the limit, give or take
// an ulp).
long springs_past_limit(const ClothModel& model, const ClothState& state) {
  long past = 0;
  for (std::size_t k = 0; k < model.spring_count(); ++k) {
    const double len = (state.get(model.spring_a[k]) - state.get(model.spring_b[k])).norm();
    past += len > 1.1 * (1.0 + 1e-9) * model.spring_rest_length[k];
  }
  return past;
}

void probe(const std::string& seed, int size, double load, int threads, int steps) {
  Scene scene = size > 0 ? bench::scaled_self_collision(size) : bench::seed_scene(seed);
  const ClothModel model = build_cloth_model(scene.cloth);
  if (load > 0) scene.params.ks = ks_for_load(estimate_stability(model, scene.params), scene.params, load);
  const SimParams& p = scene.params;
  std::printf("ks %.1f N/m: the fastest mode at %.1f%% of the explicit step's limit (docs/stability.md)\n", p.ks,
              100.0 * estimate_stability(model, p).load());
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  ws.threads = threads;
  simulate_steps(model, scene.colliders, p, state, ws, p.frames_per_sec * p.simulation_steps / 4);

  StepProfile least;
  least.forces = least.integrate = least.self_collision = least.colliders = least.provot = 1e30;
  double least_total = 1e30;
  for (int k = 0; k < steps; ++k) {
    ws.profile.reset();
    simulate_steps(model, scene.colliders, p, state, ws, 1);
    const StepProfile& s = ws.profile;
    least.forces = std::min(least.forces, s.forces + s.integrate);
    least.self_collision = std::min(least.self_collision, s.self_collision);
    least.colliders = std::min(least.colliders, s.colliders);
    least.provot = std::min(least.provot, s.provot);
    least_total = std::min(least_total, s.total());
  }
  std::printf("%s, %d masses, %d thread(s), minimum of %d steps, us: forces+integrate %.1f  self-collision %.1f  "
              "colliders %.1f  Provot %.1f  whole step %.1f\n",
              size > 0 ? ("selfCollision " + std::to_string(size) + "x" + std::to_string(size)).c_str() : seed.c_str(),
              model.particle_count, threads, steps, 1e6 * least.forces, 1e6 * least.self_collision,
              1e6 * least.colliders, 1e6 * least.provot, 1e6 * least_total);

  // one more step stage by stage, counting before Provot
  accumulate_wind_forces(model, p, state, ws);
  accumulate_spring_forces(model, p, state, ws);
  integrate_verlet(model, p, state, ws);
  self_collide(model, p, state, ws);
  collide_objects(model, scene.colliders, state, ws, p.dt());
  tear_springs(model, p, state);
  const long before = springs_past_limit(model, state);
  enforce_provot(model, state);
  std::printf("springs past 1.1 rest length (+1e-9) before Provot: %ld of %zu (%.2f%%), after it: %ld\n", before,
              model.spring_count(), 100.0 * before / model.spring_count(), springs_past_limit(model, state));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("clothsim-stage-probe: per-stage minimum over single steps, and springs past 1.1 before Provot");
  std::string seed = "pinned2";
  int size = 0, threads = 1, steps = 1000;
  double load = 0;
  app.add_option("--scene", seed, "Seed scene (scene/NAME.json) when --size is not given")->capture_default_str();
  app.add_option("--size", size, "Scaled selfCollision N x N instead of a seed scene")->check(CLI::Range(2, 2000));
  app.add_option("--load", load, "Scale ks so the fastest mode uses this fraction of the stability limit (0: keep ks)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--threads", threads, "Threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--steps", steps, "Single steps timed after the warm-up")->capture_default_str()->check(CLI::Range(1, 1000000));
  CLI11_PARSE(app, argc, argv);
  try {
    probe(seed, size, load, threads, steps);
  } catch (const std::exception& e) {  // a scene that does not load: its file, key and what was wrong
    std::fprintf(stderr, "clothsim-stage-probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
