// Google Benchmark of each stage of the step, on selfCollision at 50x50,
// 200x200 and 400x400 after 0.25 simulated seconds (the cloth is folding), one
// thread. 400x400 has ks lowered to 0.9 of the explicit step's limit: with the
// seed's ks it is past it and jitters (docs/stability.md).
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "clothsim/stability.h"
#include "clothsim/step.h"

namespace {

using namespace clothsim;

const StepOptions one_thread{.threads = 1};

struct Fixture {
  explicit Fixture(int n)
      : scene(n == 50 ? bench::seed_scene("selfCollision")
                      : bench::within_stability_limit(bench::scaled_self_collision(n), advised_stability_load)),
        model(build_cloth_model(scene.cloth)),
        state(model.initial_state()),
        ws(model) {
    simulate_steps(model, scene.colliders, scene.params, state, ws, 675, one_thread);
    next = state;
    simulate_steps(model, scene.colliders, scene.params, next, ws, 1, one_thread);
  }
  Scene scene;
  ClothModel model;
  ClothState state;
  ClothState next;  // one step later: some masses in other hash boxes, as from step to step
  StepWorkspace ws;
};

Fixture& fixture(int n) {
  // each built on first use: the 400x400 warm-up alone takes seconds
  if (n == 50) {
    static Fixture small(50);
    return small;
  }
  if (n == 200) {
    static Fixture medium(200);
    return medium;
  }
  static Fixture large(400);
  return large;
}

void BM_SpringForces(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  for (auto _ : st) accumulate_spring_forces(f.model, f.scene.params, f.state, f.ws);
  st.SetItemsProcessed(st.iterations() * static_cast<long>(f.model.spring_count()));
}

void BM_Verlet(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  ClothState s = f.state;
  for (auto _ : st) integrate_verlet(f.model, f.scene.params, s, f.ws);
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

void BM_SelfCollision(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  ClothState s = f.state;
  bool odd = false;
  for (auto _ : st) {
    // this step's configuration and the next one's in turn: masses change box,
    // as they do from step to step (the same positions twice would skip the sort)
    s.position = (odd = !odd) ? f.next.position : f.state.position;
    self_collide(f.model, f.scene.params, s, f.ws);
  }
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

void BM_HashBuild(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  bool odd = false;
  for (auto _ : st) f.ws.hash.build(((odd = !odd) ? f.next : f.state).position, f.model.hash_box_size());
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

// A rebuild with every mass in the box it had (a resting cloth): the buckets stay.
void BM_HashRebuildUnchanged(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  for (auto _ : st) f.ws.hash.build(f.state.position, f.model.hash_box_size());
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

void BM_Colliders(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  ClothState s = f.state;
  for (auto _ : st) collide_objects(f.model, f.scene.colliders, s, f.ws);
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

void BM_Provot(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  ClothState s = f.state;
  for (auto _ : st) enforce_provot(f.model, s);
  st.SetItemsProcessed(st.iterations() * static_cast<long>(f.model.spring_count()));
}

void BM_WholeStep(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  for (auto _ : st) step(f.model, f.scene.colliders, f.scene.params, f.state, f.ws, one_thread);
  st.SetItemsProcessed(st.iterations() * f.model.particle_count);
}

BENCHMARK(BM_SpringForces)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_Verlet)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_HashBuild)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_HashRebuildUnchanged)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_SelfCollision)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_Colliders)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_Provot)->Arg(50)->Arg(200)->Arg(400);
BENCHMARK(BM_WholeStep)->Arg(50)->Arg(200)->Arg(400);

}  // namespace

BENCHMARK_MAIN();
