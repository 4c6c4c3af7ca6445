#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "clothsim/step.h"

namespace clothsim {
namespace {

TEST(SelfCollisionPush, HandComputedPair) {
  // 2 * thickness = 0.019; the masses are 0.01 apart along x: push 0.009 along +x
  const Vec3 push = self_collision_push({0.01, 0, 0}, {0, 0, 0}, 0.0095);
  EXPECT_NEAR(push.x(), 0.009, 1e-15);
  EXPECT_EQ(push.y(), 0.0);
  EXPECT_EQ(self_collision_push({0.02, 0, 0}, {0, 0, 0}, 0.0095), Vec3::Zero());  // far enough
  EXPECT_EQ(self_collision_push({0, 0, 0}, {0, 0, 0}, 0.0095), Vec3::Zero());     // no direction
}

// A 3 x 1 cloth laid out by hand: all three masses in one hash box.
struct ThreeMasses {
  ThreeMasses() {
    ClothSpec spec;
    spec.num_width_points = 3;
    spec.num_height_points = 1;
    spec.width = 1.0;  // box w = 1, h = 3, t = 3: everything below is in box (0, 0, 0)
    spec.thickness = 0.0095;
    model = build_cloth_model(spec);
    state = model.initial_state();
    params.simulation_steps = 30;
  }
  void place(int i, const Vec3& p) { state.set(i, p); }
  ClothModel model;
  ClothState state;
  SimParams params;
};

TEST(SelfCollide, AveragesThePushesAndDividesBySimulationSteps) {
  ThreeMasses t;
  t.place(0, {0.10, 0.5, 0.5});
  t.place(1, {0.11, 0.5, 0.5});   // 0.01 from mass 0
  t.place(2, {0.10, 0.5, 0.515}); // 0.015 from mass 0, 0.0180 from mass 1
  StepWorkspace ws(t.model);
  self_collide(t.model, t.params, t.state, ws);
  // mass 0: pushes (-0.009, 0, 0) and (0, 0, -0.004); average / 30
  EXPECT_NEAR(t.state.position[0][0], 0.10 - 0.009 / 2 / 30, 1e-15);
  EXPECT_NEAR(t.state.position[2][0], 0.5 - 0.004 / 2 / 30, 1e-15);
  // mass 1: from mass 0 (+0.009 on x), from mass 2 (0.019 - 0.018027...) along (1,0,-1.5)/|.|
  const Vec3 d12 = Vec3(0.11, 0.5, 0.5) - Vec3(0.10, 0.5, 0.515);
  const Vec3 push12 = d12.normalized() * (0.019 - d12.norm());
  const Vec3 expect1 = Vec3(0.11, 0.5, 0.5) + (Vec3(0.009, 0, 0) + push12) / 2 / 30;
  EXPECT_NEAR((t.state.get(1) - expect1).norm(), 0.0, 1e-15);
}

TEST(SelfCollide, PinnedMassesAndSwitchedOffModeDoNotMove) {
  ThreeMasses t;
  t.place(0, {0.10, 0.5, 0.5});
  t.place(1, {0.11, 0.5, 0.5});
  t.place(2, {0.9, 0.5, 0.5});
  const ClothState before = t.state;
  t.params.self_collision = SelfCollisionMode::off;
  StepWorkspace ws(t.model);
  self_collide(t.model, t.params, t.state, ws);
  EXPECT_EQ(t.state, before);
  t.params.self_collision = SelfCollisionMode::point;
  t.model.pinned[0] = 1;
  self_collide(t.model, t.params, t.state, ws);
  EXPECT_EQ(t.state.get(0), before.get(0));
  EXPECT_NEAR(t.state.position[0][1], 0.11 + 0.009 / 30, 1e-15);
  EXPECT_EQ(t.state.get(2), before.get(2));  // nobody near it
}

TEST(SelfCollide, ABucketThatTouchedLastStepAndNoLongerDoesMovesNobody) {
  // the workspace remembers which buckets had a contact (a hint to skip a
  // scan); the same bucket without one must leave its masses where they are
  ThreeMasses t;
  t.place(0, {0.10, 0.5, 0.5});
  t.place(1, {0.11, 0.5, 0.5});
  t.place(2, {0.30, 0.5, 0.5});
  StepWorkspace ws(t.model);
  self_collide(t.model, t.params, t.state, ws);
  ASSERT_NE(t.state.position[0][0], 0.10);  // pushed apart: the bucket touched
  t.place(0, {0.10, 0.5, 0.5});
  t.place(1, {0.20, 0.5, 0.5});  // same box, 0.1 apart
  const ClothState before = t.state;
  self_collide(t.model, t.params, t.state, ws);
  EXPECT_EQ(t.state, before);
}

TEST(SelfCollide, MassesInNeighbouringBoxesDoNotInteract) {
  // The assignment's rule: only the same box counts, even when closer than 2 * thickness.
  ThreeMasses t;
  t.place(0, {0.999, 0.5, 0.5});
  t.place(1, {1.001, 0.5, 0.5});  // next box along x (w = 1)
  t.place(2, {0.5, 0.5, 0.5});
  const ClothState before = t.state;
  StepWorkspace ws(t.model);
  self_collide(t.model, t.params, t.state, ws);
  EXPECT_EQ(t.state, before);
}

// 42 masses in one box, 0.04 m across, with 2 * thickness = 0.019: most
// vectors of 8 neighbours hold several contacts, some straddle the vectors'
// ends. Each mass's summed pushes and count are the plain pair loop's to the
// bit (the same additions in the same order: neighbours by increasing
// index), and so is where it moves. (The sums are checked themselves: a
// rounding of a sum vanishes once it is averaged and added to the position.)
TEST(SelfCollide, CrowdedBoxSumsLikeAPlainPairLoopExactly) {
  ClothSpec spec;
  spec.num_width_points = 7;
  spec.num_height_points = 6;
  spec.width = spec.height = 1.0;  // box w = 3 / 7, h = t = 0.5: the 0.04 m cube below is inside (0, 0, 0)
  spec.thickness = 0.0095;
  ClothModel model = build_cloth_model(spec);
  model.pinned.assign(model.particle_count, 0);
  model.pinned[5] = 1;
  ClothState state = model.initial_state();
  std::uint64_t seed = 12345;
  auto next = [&] {  // deterministic, in [0, 1)
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < model.particle_count; ++i)
    state.set(i, {0.1 + 0.04 * next(), 0.2 + 0.04 * next(), 0.3 + 0.04 * next()});
  state.set(9, state.get(8));  // coinciding masses: no direction, no push between them
  SimParams params;
  params.simulation_steps = 30;

  const int n = model.particle_count;
  std::vector<Vec3> sum(n, Vec3::Zero());
  std::vector<int> touching(n, 0);
  const double min_dist = 2 * spec.thickness;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 d = state.get(i) - state.get(j);
      const double dist = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
      if (j == i || dist >= min_dist || dist == 0.0) continue;
      sum[i] += d * ((min_dist - dist) / dist);
      ++touching[i];
    }
  ASSERT_GT(std::accumulate(touching.begin(), touching.end(), 0), 8 * n);  // many contacts per vector
  ASSERT_EQ(touching[9], touching[8]);

  const ClothState before = state;
  StepWorkspace ws(model);
  self_collide(model, params, state, ws);
  for (int e = 0; e < n; ++e) {  // the sums are per hash entry slot
    const int i = ws.hash.entries()[e];
    EXPECT_EQ(Vec3(ws.push_sum[0][e], ws.push_sum[1][e], ws.push_sum[2][e]), sum[i]) << "mass " << i;
    EXPECT_EQ(ws.push_count[e], touching[i]) << "mass " << i;
  }
  for (int i = 0; i < n; ++i) {
    const Vec3 moved = i == 5 ? before.get(i) : before.get(i) + sum[i] / touching[i] / params.simulation_steps;
    EXPECT_EQ(state.get(i), moved) << "mass " << i;
  }
}

}  // namespace
}  // namespace clothsim
