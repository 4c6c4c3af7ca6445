// clothsim-stage-probe: two figures the noisy 2-core host cannot blur.
//   per stage, the minimum over single steps (after the bench's warm-up of
//   0.25 simulated seconds): what each stage costs when nothing interferes;
//   and how many springs are past 1.1 rest length just before Provot, the
//   sign of a cloth its springs cannot hold (docs/performance.md, 400x400).
// With --frozen-at N: the self-collision stage alone, repeated on one state
// (after N steps from the start), so two builds compare at the same moment of a fold.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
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

// The seed scene, or selfCollision scaled to size x size; with load > 0, ks
// scaled so the fastest mode uses that fraction of the stability limit.
struct Probed {
  Scene scene;
  ClothModel model;
};

Probed probed_scene(const std::string& seed, int size, double load) {
  Probed probed{size > 0 ? bench::scaled_self_collision(size) : bench::seed_scene(seed), {}};
  probed.model = build_cloth_model(probed.scene.cloth);
  SimParams& p = probed.scene.params;
  if (load > 0) p.ks = ks_for_load(estimate_stability(probed.model, p), p, load);
  return probed;
}

void probe(const std::string& seed, int size, double load, int threads, int steps) {
  const auto [scene, model] = probed_scene(seed, size, load);
  const SimParams& p = scene.params;
  std::printf("ks %.1f N/m: the fastest mode at %.1f%% of the explicit step's limit (docs/stability.md)\n", p.ks,
              100.0 * estimate_stability(model, p).load());
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  simulate_steps(model, scene.colliders, p, state, ws, p.frames_per_sec * p.simulation_steps / 4,
                 {.threads = threads});

  StepProfile least;
  least.forces = least.integrate = least.self_collision = least.colliders = least.provot = 1e30;
  double least_total = 1e30;
  for (int k = 0; k < steps; ++k) {
    ws.profile.reset();
    simulate_steps(model, scene.colliders, p, state, ws, 1, {.threads = threads});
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

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The self-collision stage (hash build and kernel) on copies of the state
// after `at` steps, `reps` times, one thread: the minimum, and the minimum of
// the hash build alone on that state (the same boxes each time: only the
// sorted positions are refreshed), so their difference is the kernel's.
void probe_frozen(const std::string& seed, int size, double load, int at, int reps) {
  const auto [scene, model] = probed_scene(seed, size, load);
  const SimParams& p = scene.params;
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  simulate_steps(model, scene.colliders, p, state, ws, at, {.threads = 1});
  ClothState copy = state;
  double least_stage = 1e30, least_hash = 1e30;
  for (int r = 0; r < reps; ++r) {
    copy = state;
    least_hash = std::min(least_hash, seconds_of([&] { ws.hash.build(copy.position, model.hash_box_size()); }));
    copy = state;
    least_stage = std::min(least_stage, seconds_of([&] { self_collide(model, p, copy, ws); }));
  }
  std::printf("frozen at step %d, minimum of %d, us: self-collision %.1f  its hash build %.1f  kernel %.1f\n", at,
              reps, 1e6 * least_stage, 1e6 * least_hash, 1e6 * (least_stage - least_hash));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("clothsim-stage-probe: per-stage minimum over single steps, and springs past 1.1 before Provot");
  std::string seed = "pinned2";
  int size = 0, threads = 1, steps = 1000, frozen_at = 0;
  double load = 0;
  app.add_option("--scene", seed, "Seed scene (scene/NAME.json) when --size is not given")->capture_default_str();
  app.add_option("--size", size, "Scaled selfCollision N x N instead of a seed scene")->check(CLI::Range(2, 2000));
  app.add_option("--load", load, "Scale ks so the fastest mode uses this fraction of the stability limit (0: keep ks)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--threads", threads, "Threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--steps", steps, "Single steps timed after the warm-up (with --frozen-at: repeats)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  app.add_option("--frozen-at", frozen_at, "Instead: time self-collision alone, repeated on the state after this many steps")
      ->check(CLI::Range(0, 10000000));
  CLI11_PARSE(app, argc, argv);
  try {
    if (frozen_at > 0)
      probe_frozen(seed, size, load, frozen_at, steps);
    else
      probe(seed, size, load, threads, steps);
  } catch (const std::exception& e) {  // a scene that does not load: its file, key and what was wrong
    std::fprintf(stderr, "clothsim-stage-probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
