// The robust self-collision stage: by hand on two triangles, then on the
// shipped scenes against the point test, counted with count_crossings.
#include <gtest/gtest.h>

#include <cstdio>

#include "clothsim/cloth_metrics.h"
#include "clothsim/crossings.h"
#include "clothsim/robust_self_collision.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

void place(ClothState& state, int i, const Vec3& last, const Vec3& now) {
  state.set(i, now);
  for (int axis = 0; axis < 3; ++axis) state.last_position[axis][i] = last[axis];
}

TEST(RobustSelfCollide, PutsAVertexThatWentThroughBackAGapOnItsSide) {
  // 2 x 2 cloth, thickness 1 cm: triangle 0 = {p00, p01, p10} pinned flat in
  // z = 0; p11 (not one of its corners) went from 5 cm above to 1 cm below.
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = 2;
  spec.thickness = 0.01;
  spec.pinned = {{0, 0}, {1, 0}, {0, 1}};
  const ClothModel model = build_cloth_model(spec);
  ClothState state = model.initial_state();
  place(state, 0, {0, 0, 0}, {0, 0, 0});
  place(state, 1, {1, 0, 0}, {1, 0, 0});
  place(state, 2, {0, 1, 0}, {0, 1, 0});
  place(state, 3, {0.2, 0.2, 0.05}, {0.2, 0.2, -0.01});
  // p11 went through triangle 0 (p00 stays beside triangle 1, which ends nearly flat)
  ASSERT_EQ(count_crossings(model, state), 1);
  const ClothState before = state;
  RobustSelfCollisionWorkspace ws(model);
  robust_self_collide(model, SimParams{}, state, ws);
  // the pinned triangle takes none of it: p11 moves the whole 2 cm to the gap
  EXPECT_NEAR((state.get(3) - Vec3(0.2, 0.2, 0.01)).norm(), 0.0, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(state.get(i), before.get(i));
  EXPECT_EQ(count_crossings(model, state), 0);
  // a still cloth, far from itself, is left alone
  const ClothState settled = [&] {
    ClothState s = state;
    s.last_position = s.position;
    return s;
  }();
  ClothState again = settled;
  robust_self_collide(model, SimParams{}, again, ws);
  EXPECT_EQ(again, settled);
}

// Steps `run` for `frames` frames, summing count_crossings after every step.
long crossings_while_running(test::Run& run, int frames) {
  long total = 0;
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < run.scene.params.simulation_steps; ++k) {
      step(run.model, run.scene.colliders, run.scene.params, run.state, run.ws);
      total += count_crossings(run.model, run.state);
    }
  return total;
}

TEST(RobustSelfCollision, RobustFoldPassesThroughItselfWithPointsButNotWithRobust) {
  // robustFold.json: 16 x 16, 6.7 cm spacing against a 9.5 mm thickness
  Scene robust = test::shipped_scene("robustFold.json");
  ASSERT_EQ(robust.params.self_collision, SelfCollisionMode::robust);
  Scene point = robust;
  point.params.self_collision = SelfCollisionMode::point;
  test::Run with_point(point), with_robust(robust);
  const int frames = 180;  // 2 s: fallen, folded and settling
  const long point_crossings = crossings_while_running(with_point, frames);
  const long robust_crossings = crossings_while_running(with_robust, frames);
  std::printf("crossings in 2 s: point %ld, robust %ld\n", point_crossings, robust_crossings);
  EXPECT_GT(point_crossings, 500);
  EXPECT_EQ(robust_crossings, 0);
  EXPECT_TRUE(all_finite(with_robust.state));
  EXPECT_GE(lowest_point(with_robust.state).y(), 0.0);
}

TEST(RobustSelfCollision, SeedSelfCollisionSceneStaysSoundAndNeverCrosses) {
  Scene scene = test::shipped_scene("selfCollision.json");
  scene.params.self_collision = SelfCollisionMode::robust;
  test::Run run(scene);
  const long crossings = crossings_while_running(run, 45);  // 0.5 s: down on the floor and folding
  EXPECT_EQ(crossings, 0);
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_LT(max_stretch(run.model, run.state), 1.15);  // Provot: 1.1, plus what one pass leaves
  for (int i = 0; i < run.model.particle_count; ++i) ASSERT_GE(run.state.position[1][i], 0.0) << "mass " << i;
  EXPECT_FALSE(check_stability(run.model, run.state).unstable);
}

TEST(RobustSelfCollision, SameStateOnOneThreadAndOnTwo) {
  // the stage runs on the master thread between barriers: threads change nothing.
  // From the folded cloth at 1/3 s, three more frames each way.
  Scene scene = test::shipped_scene("selfCollision.json");
  scene.params.self_collision = SelfCollisionMode::robust;
  test::Run one(scene), two(scene);
  one.options.threads = 1;
  one.frames(30);
  two.state = one.state;
  two.options.threads = 2;
  Scene point_scene = scene;
  point_scene.params.self_collision = SelfCollisionMode::point;
  test::Run point(point_scene);
  point.state = one.state;
  for (int f = 0; f < 3; ++f) {
    simulate_steps(one.model, one.scene.colliders, one.scene.params, one.state, one.ws,
                   scene.params.simulation_steps, one.options);
    simulate_steps(two.model, two.scene.colliders, two.scene.params, two.state, two.ws,
                   scene.params.simulation_steps, two.options);
  }
  point.frames(3);
  EXPECT_EQ(state_hash(one.state), state_hash(two.state));
  EXPECT_NE(state_hash(point.state), state_hash(one.state));  // the robust stage did act
}

}  // namespace
}  // namespace clothsim
