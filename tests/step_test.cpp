#include "clothsim/step.h"

#include <gtest/gtest.h>

#include "clothsim/cloth_metrics.h"

namespace clothsim {
namespace {

// Two masses 1 m apart on x, one structural spring, mass 0.5 kg each.
struct TwoMasses {
  TwoMasses() {
    spec.num_width_points = 2;
    spec.num_height_points = 1;
    params.density = 1.0;  // 1 * 1 * 1 / 2 / 1 = 0.5 kg
    params.ks = 100;
    params.damping = 0;
    params.self_collision = SelfCollisionMode::off;
    model = build_cloth_model(spec);
    state = model.initial_state();
  }
  ClothSpec spec;
  SimParams params;
  ClothModel model;
  ClothState state;
};

TEST(Step, OneVerletStepMatchesHandComputation) {
  TwoMasses t;
  // stretch the spring to 1.05 m, at rest: F = 100 * 0.05 = 5 N along x
  t.state.position[0][1] = t.state.last_position[0][1] = 1.05;
  StepWorkspace ws(t.model);
  step(t.model, {}, t.params, t.state, ws);
  const double dt = 1.0 / 90 / 30, dt2 = dt * dt;
  // a = F / m = (5 / 0.5, -9.8, 0) on mass 0, (-10, -9.8, 0) on mass 1
  EXPECT_NEAR(t.state.position[0][0], 10 * dt2, 1e-18);
  EXPECT_NEAR(t.state.position[0][1], 1.05 - 10 * dt2, 1e-15);
  EXPECT_NEAR(t.state.position[1][0], 1.0 - 9.8 * dt2, 1e-15);
  EXPECT_EQ(t.state.last_position[0][1], 1.05);
  EXPECT_NEAR(t.state.time, dt, 1e-18);
  EXPECT_EQ(t.state.step_count, 1u);
}

TEST(Step, SpringForceIsEqualAndOppositeAndOnlyForEnabledTypes) {
  TwoMasses t;
  t.state.position[0][1] = t.state.last_position[0][1] = 1.02;  // stretched by 0.02: 2 N, at rest
  t.params.gravity = Vec3::Zero();
  StepWorkspace ws(t.model);
  accumulate_spring_forces(t.model, t.params, t.state, ws);
  // family 0 (structural left) holds the force on a = mass 1, toward b = mass 0
  EXPECT_NEAR(ws.family_force[0][0][1], -2.0, 1e-12);
  t.params.enable_structural = false;
  ClothState s = t.state;
  integrate_verlet(t.model, t.params, s, ws);
  EXPECT_EQ(s.get(0), t.state.get(0));  // no force at all: nothing moves
  EXPECT_EQ(s.position[0][1], 1.02);
}

// A workspace made for xpbd holds none of the verlet solver's parts; a
// verlet step on it sizes them and gives the bits of one made for verlet.
TEST(Step, AnXpbdWorkspaceTakesTheVerletPartsOnlyWhenAVerletStepNeedsThem) {
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = 12;
  const ClothModel model = build_cloth_model(spec);
  SimParams params;
  StepWorkspace for_xpbd(model, Solver::xpbd), for_verlet(model);
  EXPECT_TRUE(for_xpbd.family_force[0][0].empty());
  EXPECT_TRUE(for_xpbd.push_count.empty());
  EXPECT_EQ(for_verlet.push_count.size(), 144u);
  ClothState a = model.initial_state(), b = a;
  for (int s = 0; s < 40; ++s) {
    step(model, {}, params, a, for_xpbd);
    step(model, {}, params, b, for_verlet);
  }
  EXPECT_EQ(for_xpbd.push_count.size(), 144u);
  for (int i = 0; i < model.particle_count; ++i) ASSERT_EQ(a.get(i), b.get(i)) << "mass " << i;
}

TEST(Step, DampingRemovesThatPercentOfTheVelocity) {
  TwoMasses t;
  t.params.ks = 0;
  t.params.gravity = Vec3::Zero();
  t.params.damping = 50;
  t.state.last_position[0][0] = -0.01;  // moving +x by 0.01 per step
  StepWorkspace ws(t.model);
  step(t.model, {}, t.params, t.state, ws);
  EXPECT_NEAR(t.state.position[0][0], 0.005, 1e-15);
}

TEST(Step, FreeFallMatchesVerletClosedForm) {
  // With zero initial velocity Verlet gives y_k = y_0 + g dt^2 k (k + 1) / 2,
  // which tends to 1/2 g t^2.
  TwoMasses t;
  t.params.ks = 0;
  StepWorkspace ws(t.model);
  const int k = 2700;
  for (int i = 0; i < k; ++i) step(t.model, {}, t.params, t.state, ws);
  const double dt = t.params.dt();
  EXPECT_NEAR(t.state.position[1][0], 1.0 - 9.8 * dt * dt * k * (k + 1) / 2, 1e-9);
  EXPECT_NEAR(t.state.position[1][0], 1.0 - 0.5 * 9.8 * 1.0 * 1.0, 9.8 * dt);
}

TEST(Step, PinnedMassesNeverMove) {
  ClothSpec spec;
  spec.num_width_points = 6;
  spec.num_height_points = 6;
  spec.pinned = {{0, 0}, {5, 0}};
  const ClothModel model = build_cloth_model(spec);
  ClothState state = model.initial_state();
  StepWorkspace ws(model);
  Colliders c;
  c.spheres.push_back({{0, 1, 0}, 0.3, 0.2});  // around a pinned mass: still no move
  SimParams params;
  for (int i = 0; i < 900; ++i) step(model, c, params, state, ws);
  EXPECT_EQ(state.get(model.index(0, 0)), model.rest_position[model.index(0, 0)]);
  EXPECT_EQ(state.get(model.index(5, 0)), model.rest_position[model.index(5, 0)]);
  EXPECT_LT(state.position[1][model.index(3, 5)], 0.8);  // the rest fell
  EXPECT_TRUE(all_finite(state));
}

TEST(Step, SameInputsGiveTheSameStateOnOneOrTwoThreads) {
  ClothSpec spec;
  spec.num_width_points = 40;  // 1600 masses: above the threading threshold
  spec.num_height_points = 40;
  spec.orientation = Orientation::vertical;
  spec.thickness = 0.0095 * 50 / 40;
  const ClothModel model = build_cloth_model(spec);
  Colliders c;
  c.planes.push_back({{0, 0, 0}, {0, 1, 0}, 0.5});
  SimParams params;
  std::uint64_t hashes[2];
  for (int threads : {1, 2}) {
    ClothState s = model.initial_state();
    StepWorkspace ws(model);
    for (int i = 0; i < 1500; ++i) step(model, c, params, s, ws, {.threads = threads});
    hashes[threads - 1] = state_hash(s);
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(Stability, FlagsNonFiniteAndRunawayMasses) {
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = 3;
  const ClothModel model = build_cloth_model(spec);
  ClothState s = model.initial_state();
  EXPECT_FALSE(check_stability(model, s).unstable);
  s.position[0][4] = 5.0;  // 4 m in one step, cloth is 1 m
  Instability bad = check_stability(model, s);
  EXPECT_TRUE(bad.unstable);
  EXPECT_EQ(bad.particle, 4);
  s.position[0][4] = std::nan("");
  bad = check_stability(model, s);
  EXPECT_NE(bad.reason.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace clothsim
